// Tool: the tiny interface every interactive tool implements (QGIS map-tool style). The view hands it events
// with the world position already picked; the tool changes the project only by pushing undo commands and asks
// jobs/ to run core routines. One tool is active per view, tied to a checkable action.
#pragma once
#include <Eigen/Core>
#include <QObject>
#include <QPoint>
#include <QString>
#include <cstdint>

namespace cc::ui {
class Overlay;

struct ViewEvent {
  QPoint pixel;
  Qt::MouseButton button = Qt::NoButton;
  Qt::KeyboardModifiers modifiers;
  bool valid = false;        // world.x/y are meaningful (always in the top view)
  bool onPoint = false;      // a map point was hit; world.z and pointIndex are then meaningful
  int64_t pointIndex = -1;
  Eigen::Vector3d world{0, 0, 0};  // LOCAL frame of the map
  bool topView = false;
  double worldPerPixel = 0;  // metres per screen pixel near the cursor
};

class Tool : public QObject {
  Q_OBJECT
 public:
  enum class State { Idle, Placing, Dragging };
  using QObject::QObject;
  virtual QString name() const = 0;
  virtual bool wantsTopView() const { return false; }
  virtual void activate() {}
  virtual void deactivate() { state_ = State::Idle; }
  // Return true when the event was used (the camera then ignores it).
  virtual bool press(const ViewEvent&) { return false; }
  virtual bool move(const ViewEvent&) { return false; }
  virtual bool release(const ViewEvent&) { return false; }
  // The second press of a double click arrives here instead of press() (a press, release and this, then a release).
  virtual bool doubleClick(const ViewEvent&) { return false; }
  virtual bool key(int qtKey) { (void)qtKey; return false; }
  // Draws the tool's transient state (rubber bands, the circle being dragged).
  virtual void drawPreview(Overlay& overlay, double overlayZ) const { (void)overlay, (void)overlayZ; }
  State state() const { return state_; }

 signals:
  void previewChanged();
  void message(const QString& text);

 protected:
  State state_ = State::Idle;
};

}  // namespace cc::ui
