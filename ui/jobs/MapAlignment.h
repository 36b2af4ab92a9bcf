// MapAlignment: "Align to first map..." of the Dated maps dock (issue 6, aligning flights): point-to-plane ICP
// (register.h, the routine of `cropcloud-cli align`) of one dated map onto the first as a cancellable job. A result
// that converged with enough pairs is stored as the map's transform (one undo step), which growth then applies; a
// diverged or barely overlapping one is refused with a message and changes nothing.
#pragma once
#include <QObject>
#include <QString>
#include <string>
#include <vector>

#include "cropcloud/register.h"

class QWidget;

namespace cc::ui {
class JobRunner;
class ProjectModel;

struct AlignOptions {
  std::vector<int> classes;                          // ICP on these classes only (2 = ground); empty = every point
  std::string groundMethod;  // non-empty: ICP on the points this ground model finds in each map (classes unused)
  double maxDistanceM = IcpParams{}.maxCorrespondenceM;  // pairs farther apart are never matched (align's 0.5 m)
  CoarseAlignment coarse = CoarseAlignment::None;   // the start before ICP, as align --coarse
};

// An ICP result is accepted when it converged and at least this share of the samples found a partner: fewer means
// the maps overlap too little for the transform to be trusted.
constexpr double kMinAlignInlierFraction = 0.3;

class MapAligner : public QObject {
  Q_OBJECT
 public:
  MapAligner(ProjectModel* model, JobRunner* jobs, QWidget* dialogParent);
  // Asks for the options (classes, pairing distance, coarse start), then runs align().
  void requestAlign(int index);
  // Aligns map index (>= 1) onto map 0 as a job; the outcome arrives as aligned or failed.
  void align(int index, const AlignOptions& options);
  // "2" or "2, 6" -> {2, 6}; "" -> {} (every point). Throws Usage on anything that is not a class number 0-255.
  static std::vector<int> parseClasses(const QString& text);
  // What the dock shows of a result: RMS, iterations, pairs, the shift at pivot and the rotation's angles.
  static QString describe(const IcpResult& r, const Eigen::Vector3d& pivot);
  // The 3 x 4 [R | t] rows (the dock's tooltips).
  static QString matrixText(const Eigen::Matrix4d& transform);

 signals:
  void aligned(int index, const QString& summary);
  void failed(const QString& title, const QString& message);

 private:
  ProjectModel* model_;
  JobRunner* jobs_;
  QWidget* dialogParent_;
};

}  // namespace cc::ui
