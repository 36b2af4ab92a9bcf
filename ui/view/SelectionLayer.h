// SelectionLayer: the "selections" and "clusters" layers of the view. Outlines of every selection with its name
// (the current one cyan), its points tinted; after clustering, each plant's points in its own colour and its
// centroid marked with a cross and its number. Points are painted through ScenePresenter's paint passes.
#pragma once
#include <QObject>
#include <map>
#include <string>

#include "cropcloud/map.h"
#include "view/Overlay.h"

namespace cc::ui {
class CloudView;
class ProjectModel;
class ScenePresenter;
class SelectionResults;

class SelectionLayer : public QObject {
  Q_OBJECT
 public:
  SelectionLayer(ProjectModel* model, SelectionResults* results, CloudView* view, ScenePresenter* scene,
                 QObject* parent = nullptr);
  // Layer ids "selections" (outlines, names, tint) and "clusters" (plant colours and centroids); others ignored.
  void setLayerVisible(const QString& id, bool on);
  bool shown(const QString& id) const { return id == "clusters" ? clustersShown_ : selectionsShown_; }

 private:
  void redraw();
  void paint(const Map& map, unsigned char* rgb);
  const Indices& pointsOf(int index);
  ProjectModel* model_;
  SelectionResults* results_;
  CloudView* view_;
  ScenePresenter* scene_;
  Overlay outlines_, plants_;
  bool selectionsShown_ = true, clustersShown_ = true;
  std::map<std::string, Indices> inside_;  // points of selections without a result, by polygon text
};

}  // namespace cc::ui
