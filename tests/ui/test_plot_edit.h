// Plot grid editing in the view (issue 5 tool 3) through the real window: the Plot grid tool drags the grid by a
// known distance and rotates it by a known angle (the core grid must follow), Ctrl+click disables and re-enables a
// plot, Shift+drag and the arrow keys nudge one plot; every edit is one undo step; the table and the view are linked.
// A plot nudged further than a pitch keeps its points in the plot colouring (the labels job's result).
#pragma once
#include <QObject>

namespace cc::test {

class PlotEditTest : public QObject {
  Q_OBJECT
 private slots:
  void moveRotateToggleNudge();
  void nudgeBeyondAPitchColoursTheMovedBox();
};

}  // namespace cc::test
