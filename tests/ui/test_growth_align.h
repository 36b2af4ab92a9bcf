// Aligning a dated map onto the first through the real window: an orchard sampled twice, the second sampling moved
// by a known motion at UTM coordinates; "Align to first map" (ICP as a job) undoes it, stores the transform
// (undoable, saved), the trees' growth then follows the generator's truth and the exported table equals
// `cropcloud-cli run` on the saved project byte for byte; a map that does not overlap, classes a map lacks and a
// cancelled job change nothing.
#pragma once
#include <QObject>

namespace cc::test {

class GrowthAlignTest : public QObject {
  Q_OBJECT
 private slots:
  void alignedFlightGivesTruthAndRunsTable();
};

}  // namespace cc::test
