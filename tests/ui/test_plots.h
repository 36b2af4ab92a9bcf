// The plot grid through the real window: a generated 4 x 5 wheat-plots trial, "Detect plots" in the Plots panel,
// the table's p99 heights against the generator's truth, undo / redo of the grid.
#pragma once
#include <QObject>

namespace cc::test {

class PlotsTest : public QObject {
  Q_OBJECT
 private slots:
  void detectFillsTableWithTrueHeights();
  void layGridByHandCentredAndExportGeoJson();
};

}  // namespace cc::test
