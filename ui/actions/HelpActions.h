// Help menu reactions (ParaView style): About cropcloud (version, the libraries it was built with and their
// licences), About Qt, and User guide, which opens the local guide (issue 8) in the desktop's browser.
#pragma once
#include <QObject>
#include <QString>

class QAction;
class QMainWindow;

namespace cc::ui {
struct Dialogs;

class HelpActions : public QObject {
  Q_OBJECT
 public:
  HelpActions(QMainWindow* window, Dialogs* dialogs);
  QAction* userGuide() const { return guide_; }
  QAction* about() const { return about_; }

  // Rich text of the About box: cropcloud's version (the CMake project version) and the Qt, VTK, PCL and Eigen
  // versions with their licences.
  static QString aboutText();
  // The guide's start page, first found of: the installed HTML next to the binary (<prefix>/share/doc/cropcloud/
  // index.html), the build tree's HTML (packaging/doc-html), the source tree's docs/index.md. Empty if none exists.
  static QString userGuidePath();

 private:
  void openUserGuide();
  QMainWindow* window_;
  Dialogs* dialogs_;
  QAction* guide_;
  QAction* about_;
};

}  // namespace cc::ui
