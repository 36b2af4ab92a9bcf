// MainWindow: the layout shell of the desktop application.
#pragma once
#include <QMainWindow>

#include "cropcloud/map.h"

namespace cc::ui {
class CloudView;

class MainWindow : public QMainWindow {
  Q_OBJECT
 public:
  explicit MainWindow(QWidget* parent = nullptr);
  bool openMap(const QString& path);  // shows a dialog and returns false on error
  CloudView* view() const { return view_; }

 private:
  CloudView* view_;
  Map map_;
};

}  // namespace cc::ui
