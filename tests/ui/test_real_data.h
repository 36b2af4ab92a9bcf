// The desktop application on the real third-party maps of ../shared/data/real (forest and terrain ALS, a field
// maize TLS scan): opening another map starts a new project, and each map opens framed, with a legend and a scale
// bar in the file's own unit. Every test skips with a message when the folder is absent.
#pragma once
#include <QObject>

namespace cc::test {

class RealDataTest : public QObject {
  Q_OBJECT
 private slots:
  void anotherMapStartsANewProject();
  void feetMapsAreLabelledInFeet();
};

}  // namespace cc::test
