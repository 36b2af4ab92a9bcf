// The orchard workflow of seed 002 end to end through the real window: open the generated orchard, set the z-ref
// by clicking ground points, mark every tree by click-and-drag in the top view with Space between furrows,
// undo/redo, move a tree by dragging, and check the trees table against the scene's truth.
#pragma once
#include <QObject>
#include <memory>

namespace cc::test {
struct Window;

class OrchardWorkflowTest : public QObject {
  Q_OBJECT
 public:
  OrchardWorkflowTest();
  ~OrchardWorkflowTest() override;

 private slots:
  void initTestCase();
  void opensOrchardMap();
  void zrefByThreeGroundClicks();
  void treesByClickAndDragWithSpaceBetweenFurrows();
  void treesTableMatchesTruth();
  void treesTableIsCoreMeasureOrchard();
  void undoRedoRestoresTheTable();
  void dragMovesATreeAsOneUndoStep();
  void screenshotIsWritten();
  void cleanupTestCase();

 private:
  std::unique_ptr<Window> w_;
};

}  // namespace cc::test
