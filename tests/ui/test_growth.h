// Growth over time through the real window: the synthetic pasture's weeks 1-4 added as dated maps, the growth
// region from GeoJSON, the chart's percentile lines against the generator's truth, undoable date edits, CSV export
// and the dated maps saved with the project; the same plot grid on two dates, one chart line per selected plot.
#pragma once
#include <QObject>

namespace cc::test {

class GrowthTest : public QObject {
  Q_OBJECT
 private slots:
  void weeklyPastureChartFollowsTruth();
  void selectedPlotsGetOneLineEach();
};

}  // namespace cc::test
