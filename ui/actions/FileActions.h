// File menu reactions (ParaView style): open map / project, recent files, save, save as, screenshot, quit.
#pragma once
#include <QObject>

class QMainWindow;
class QAction;
class QMenu;

namespace cc::ui {
class DocumentController;
class CloudView;
struct Dialogs;

class FileActions : public QObject {
  Q_OBJECT
 public:
  FileActions(QMainWindow* window, DocumentController* docs, CloudView* view, Dialogs* dialogs);
  void openAny(const QString& path);  // .cropcloud -> project, anything else -> map
  // Puts a panel's export action (annotations, tables) into the File menu, next to the screenshot.
  void addExportAction(QAction* action);

 private:
  void rebuildRecent();
  QMainWindow* window_;
  DocumentController* docs_;
  CloudView* view_;
  Dialogs* dialogs_;
  QMenu* recent_;
  QMenu* file_ = nullptr;
  QAction* screenshot_ = nullptr;
};

}  // namespace cc::ui
