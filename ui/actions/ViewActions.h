// View menu and toolbar reactions: 3D / top view, reset view, point size, colour by.
#pragma once
#include <QObject>

class QMainWindow;
class QAction;
class QComboBox;

namespace cc::ui {
class CloudView;
class ScenePresenter;

class ViewActions : public QObject {
  Q_OBJECT
 public:
  ViewActions(QMainWindow* window, CloudView* view, ScenePresenter* scene);
  QAction* topView() const { return top_; }
  QComboBox* colourBy() const { return colour_; }

 private:
  QAction* top_;
  QComboBox* colour_;
};

}  // namespace cc::ui
