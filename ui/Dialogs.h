// Dialogs: the questions and messages the application puts to the user, behind std::functions so tests and the
// headless --screenshot mode can answer them without a modal dialog blocking the event loop.
#pragma once
#include <QString>
#include <QStringList>
#include <functional>

class QWidget;

namespace cc::ui {

struct Dialogs {
  enum class Answer { Yes, No, Cancel };
  std::function<void(const QString& title, const QString& text)> error;
  std::function<Answer(const QString& title, const QString& text, bool withCancel)> ask;
  std::function<void(const QString& text)> status;  // transient status bar messages
  // One of choices (current preselected); "" when the user cancels. The map unit question (issue 14).
  std::function<QString(const QString& title, const QString& text, const QStringList& choices, int current)> choose;
  // Message boxes parented to window.
  static Dialogs interactive(QWidget* window);
};

}  // namespace cc::ui
