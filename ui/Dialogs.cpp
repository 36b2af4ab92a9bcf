#include "Dialogs.h"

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
  return d;
}

}  // namespace cc::ui
