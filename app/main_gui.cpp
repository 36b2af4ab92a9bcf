// cropcloud: the desktop application. `cropcloud [MAP|PROJECT]`, or `cropcloud --screenshot PATH MAP [PROJECT]`
// to render and exit (errors go to stderr with a non-zero exit code; no dialog ever blocks).
#include <QApplication>
#include <QCommandLineParser>
#include <QSurfaceFormat>
#include <QTimer>
#include <QVTKOpenGLNativeWidget.h>
#include <cstdio>

#include "DocumentController.h"
#include "MainWindow.h"
#include "actions/FileActions.h"
#include "view/CloudView.h"
#include "view/ScenePresenter.h"

namespace {

int screenshot(cc::ui::MainWindow& w, const QString& out, const QStringList& args) {
  cc::ui::Dialogs d;
  bool failed = false;
  d.error = [&failed](const QString& title, const QString& text) {
    std::fprintf(stderr, "cropcloud: %s: %s\n", qPrintable(title), qPrintable(text));
    failed = true;
  };
  d.ask = [](const QString&, const QString&, bool) { return cc::ui::Dialogs::Answer::No; };
  w.setDialogs(d);
  auto finish = [&w, out, &failed] {
    if (failed) return QApplication::exit(2);
    w.scene()->flush();
    // Give the window one event-loop turn to lay out and paint before grabbing the frame.
    QTimer::singleShot(200, &w, [&w, out] {
      if (w.view()->saveScreenshot(out)) return QApplication::exit(0);
      std::fprintf(stderr, "cropcloud: could not write %s\n", qPrintable(out));
      QApplication::exit(3);
    });
  };
  w.documents()->openMap(args.at(0), [&w, args, finish](bool ok) {
    if (!ok) return QApplication::exit(2);
    if (args.size() < 2) return finish();
    w.documents()->openProject(args.at(1), true, [finish](bool ok2) {
      if (!ok2) return QApplication::exit(2);
      finish();
    });
  });
  return QApplication::exec();
}

}  // namespace

int main(int argc, char** argv) {
  QSurfaceFormat::setDefaultFormat(QVTKOpenGLNativeWidget::defaultFormat());
  QApplication app(argc, argv);
  QApplication::setApplicationName("cropcloud");
  QApplication::setOrganizationName("cropcloud");
  QCommandLineParser parser;
  parser.setApplicationDescription("cropcloud: LiDAR maps of fields for agronomists");
  parser.addHelpOption();
  parser.addPositionalArgument("file", "Map (.las .pcd .ply .xyz ...) or project (.cropcloud) to open");
  QCommandLineOption shot("screenshot", "Render MAP [PROJECT] to PATH (PNG) and exit", "PATH");
  parser.addOption(shot);
  parser.process(app);
  const QStringList args = parser.positionalArguments();

  cc::ui::MainWindow window;
  window.show();
  if (parser.isSet(shot)) {
    if (args.isEmpty()) {
      std::fprintf(stderr, "cropcloud: --screenshot needs a map: cropcloud --screenshot PATH MAP [PROJECT]\n");
      return 1;
    }
    return screenshot(window, parser.value(shot), args);
  }
  if (!args.isEmpty())
    window.fileActions()->openAny(args.first());
  else
    window.documents()->offerRecovery();
  return QApplication::exec();
}
