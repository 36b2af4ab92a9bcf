#include "view/AnnotationLayer.h"

#include "ProjectModel.h"
#include "cropcloud/geo.h"

namespace cc::ui {

void drawAnnotations(const ProjectModel& model, Overlay& o, double z) {
  o.clear();
  if (!model.hasMap()) return o.commit();
  const Eigen::Vector2d off = model.map()->offset.head<2>();
  auto at = [&](const Eigen::Vector2d& original) {
    const Eigen::Vector2d l = original - off;
    return Eigen::Vector3d(l.x(), l.y(), z);
  };
  const Rgb magenta{255, 70, 210};
  const auto& all = model.project().annotations;
  for (size_t k = 0; k < all.size(); ++k) {
    const Annotation& a = all[k];
    if (a.vertices.empty()) continue;
    const bool selected = static_cast<int>(k) == model.selectedAnnotation();
    const Rgb c = selected ? colours::cyan : magenta;
    const QString text = QString::fromStdString(a.label.empty() ? "(no label)" : a.label) + (a.note.empty() ? "" : " *");
    if (a.kind == "marker") {
      o.marker(at(a.vertices[0]), c);
      o.cross(at(a.vertices[0]), 0.35, c);
      o.label(at(a.vertices[0]) + Eigen::Vector3d(0.4, 0.3, 0), text);
      continue;
    }
    std::vector<Eigen::Vector3d> ring;
    for (const auto& v : a.vertices) ring.push_back(at(v));
    // Raised a little so the outline stays above plot outlines it shares edges with.
    for (auto& p : ring) p.z() += 0.03;
    o.polyline(ring, true, c);
    if (selected)
      for (const auto& p : ring) o.marker(p, c);
    o.label(at(ringCentroid(a.vertices)), text);
  }
  o.commit();
}

}  // namespace cc::ui
