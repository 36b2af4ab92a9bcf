// ZRefPanel: the z-ref of seed 002 — what is set (picked points / level / fitted ground, residual), a typed
// level, automatic ground fitting with any core ground model (run as a job), clearing, and "hide points below
// z-ref" with a margin so the top view shows only the canopy.
#pragma once
#include <QWidget>

class QCheckBox;
class QComboBox;
class QDoubleSpinBox;
class QLabel;

namespace cc::ui {
class ProjectModel;

class ZRefPanel : public QWidget {
  Q_OBJECT
 public:
  explicit ZRefPanel(ProjectModel* model, QWidget* parent = nullptr);
  bool hideBelow() const;
  double hideMarginM() const;
  void setHideBelow(bool on);

 signals:
  void fitRequested(const QString& method);
  void hideBelowChanged();

 private:
  void refresh();
  ProjectModel* model_;
  QLabel* status_;
  QDoubleSpinBox *level_, *margin_, *canopyMin_;
  QComboBox *method_, *field_;
  QCheckBox* hide_;
};

}  // namespace cc::ui
