// The selection tool through the real window (issue 5, tool 4) on a generated lettuce-pots scene (seed 001) whose
// generator gives the truth: drag a box over one strip of pots and click a lasso round another, undo/redo, run
// percentile heights and Euclidean / k-means clustering from the Selection dock and check the tables against the
// pots and a hand computation, a k too large gives a dialog, the histogram shows the table's percentiles, and the
// saved project reopens and gives the same numbers as `cropcloud-cli run`.
#pragma once
#include <QObject>
#include <memory>

namespace cc::test {
struct Window;

class SelectionTest : public QObject {
  Q_OBJECT
 public:
  SelectionTest();
  ~SelectionTest() override;

 private slots:
  void initTestCase();
  void boxDragCreatesASelectionWithUndoRedo();
  void lassoClicksAndDoubleClickCloseAPolygon();
  void percentilesMatchHandComputation();
  void euclideanPlantsMatchThePots();
  void kMeansOnTheLassoAndTooLargeK();
  void histogramShowsTheTablePercentiles();
  void savedProjectReopensAndMatchesCli();
  void cleanupTestCase();

 private:
  std::unique_ptr<Window> w_;
};

}  // namespace cc::test
