#include "Dialogs.h"

#include <QInputDialog>
#include <QMessageBox>

namespace cc::ui {

Dialogs Dialogs::interactive(QWidget* w) {
  Dialogs d;
  d.error = [w](const QString& title, const QString& text) { QMessageBox::critical(w, title, text); };
  d.ask = [w](const QString& title, const QString& text, bool withCancel) {
    auto buttons = QMessageBox::Yes | QMessageBox::No;
    if (withCancel) buttons |= QMessageBox::Cancel;
    const auto r = QMessageBox::question(w, title, text, buttons, QMessageBox::Yes);
    return r == QMessageBox::Yes ? Answer::Yes : r == QMessageBox::No ? Answer::No : Answer::Cancel;
  };
  d.status = [](const QString&) {};
  d.choose = [w](const QString& title, const QString& text, const QStringList& choices, int current) {
    bool ok = false;
    const QString item = QInputDialog::getItem(w, title, text, choices, current, false, &ok);
    return ok ? item : QString();
  };
  return d;
}

}  // namespace cc::ui
