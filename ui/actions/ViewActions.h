// View menu and toolbar reactions: 3D / top view, reset view, point size, colour by.
#pragma once
#include <QObject>

class QMainWindow;
class QAction;
class QComboBox;

namespace cc {
struct Map;
}

namespace cc::ui {
class CloudView;
class ScenePresenter;

class ViewActions : public QObject {
  Q_OBJECT
 public:
  ViewActions(QMainWindow* window, CloudView* view, ScenePresenter* scene);
  QAction* topView() const { return top_; }
  QComboBox* colourBy() const { return colour_; }
  // A map just opened: coloured by RGB when it has real colours, unless the colour mode was chosen (by the user
  // in the combo box, or fixColour()) - then it stays.
  void chooseColourFor(const Map& map);
  void fixColour() { fixed_ = true; }

 private:
  QAction* top_;
  QComboBox* colour_;
  bool fixed_ = false;
};

}  // namespace cc::ui
