// The Annotate tool (issue 5 tool 5) through the real window, on a generated wheat trial with a known grid: a
// marker and polygons placed inside known plots, their labels in the plot table's annotation columns, a note and a
// flag set from a plot's and a tree's table row, moving and deleting with undo/redo, the GeoJSON export, save and
// reopen, and `cropcloud-cli run` writing the same annotation columns as the GUI's CSV.
#pragma once
#include <QObject>

namespace cc::test {

class AnnotateTest : public QObject {
  Q_OBJECT
 private slots:
  void placeLabelEditSaveAndRun();
};

}  // namespace cc::test
