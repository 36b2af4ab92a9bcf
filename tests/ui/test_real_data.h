// The desktop application on the real third-party maps of ../shared/data/real (forest and terrain ALS, a field
// maize TLS scan, a lettuce): opening another map starts a new project, and each map opens framed, with a legend
// and a scale bar in the file's own unit that cover no points, and says why a colour mode cannot be shown. Every test skips with a message when the folder is absent.
#pragma once
#include <QObject>

namespace cc::test {

class RealDataTest : public QObject {
  Q_OBJECT
 private slots:
  void anotherMapStartsANewProject();
  void feetMapsAreLabelledInFeet();
  void allZeroRgbFallsBackWithANote();
  void legendNumbersSuitTheRange();
  void planViewLeavesTheScaleBarFree();
  void classNamesDoNotCoverTheMap();
  void histogramLabelsFitTheDock();
  void scaleBarReadsAtAnySize();
};

}  // namespace cc::test
