#include "panels/LayersPanel.h"

namespace cc::ui {

LayersPanel::LayersPanel(QWidget* parent) : QListWidget(parent) {
  connect(this, &QListWidget::itemChanged, this, [this](QListWidgetItem* item) {
    emit layerToggled(item->data(Qt::UserRole).toString(), item->checkState() == Qt::Checked);
  });
}

void LayersPanel::addLayer(const QString& id, const QString& title, bool visible) {
  auto* item = new QListWidgetItem(title, this);
  item->setData(Qt::UserRole, id);
  item->setFlags(Qt::ItemIsEnabled | Qt::ItemIsUserCheckable | Qt::ItemIsSelectable);
  item->setCheckState(visible ? Qt::Checked : Qt::Unchecked);
}

bool LayersPanel::isShown(const QString& id) const {
  for (int i = 0; i < count(); ++i)
    if (item(i)->data(Qt::UserRole).toString() == id) return item(i)->checkState() == Qt::Checked;
  return false;
}

void LayersPanel::setShown(const QString& id, bool on) {
  for (int i = 0; i < count(); ++i)
    if (item(i)->data(Qt::UserRole).toString() == id) item(i)->setCheckState(on ? Qt::Checked : Qt::Unchecked);
}

}  // namespace cc::ui
