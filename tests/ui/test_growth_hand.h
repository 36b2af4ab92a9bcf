// Hand measurements against growth through the real window (seed 000 table 4.5): hand-measured mean heights typed
// into the Dated maps table (undoable, refused when not a height), the Growth vs hand table and the chart's hand
// line, the CSV export byte-identical to `cropcloud-cli run` on the saved project, and its p99 rows against the
// synthetic pasture's truth.
#pragma once
#include <QObject>

namespace cc::test {

class GrowthHandTest : public QObject {
  Q_OBJECT
 private slots:
  void handComparisonMatchesRunAndTruth();
};

}  // namespace cc::test
