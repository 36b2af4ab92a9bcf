// Documents through the real window: save a project, reopen it in a fresh window with the same table; a
// corrupted map or project file gives an error dialog (recorded) and leaves the window working; closing with
// unsaved changes asks; the autosaved recovery file is offered at the next start.
#pragma once
#include <QObject>

namespace cc::test {

class DocumentsTest : public QObject {
  Q_OBJECT
 private slots:
  void saveAndReopenProjectKeepsTreesAndTable();
  void corruptedMapGivesDialogNotCrash();
  void corruptedProjectGivesDialogNotCrash();
  void closingWithUnsavedChangesAsks();
  void recoveryFileIsOffered();
};

}  // namespace cc::test
