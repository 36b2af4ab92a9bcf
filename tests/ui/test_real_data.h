// The desktop application on the real third-party maps of ../shared/data/real (forest and terrain ALS, a field
// maize TLS scan, a lettuce): opening another map starts a new project; each map opens framed, with a legend and a
// scale bar in the file's own unit that cover no points; a colour mode that cannot be shown says why; histogram
// ticks fit their dock. Tests of real files skip with a message when the folder is absent.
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
