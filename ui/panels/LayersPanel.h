// LayersPanel: one checkable row per layer (map, z-ref, trees, ...); toggling shows or hides it.
#pragma once
#include <QListWidget>

namespace cc::ui {

class LayersPanel : public QListWidget {
  Q_OBJECT
 public:
  explicit LayersPanel(QWidget* parent = nullptr);
  void addLayer(const QString& id, const QString& title, bool visible = true);
  bool isShown(const QString& id) const;
  void setShown(const QString& id, bool on);

 signals:
  void layerToggled(const QString& id, bool visible);
};

}  // namespace cc::ui
