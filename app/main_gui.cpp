// cropcloud: the desktop application. `cropcloud [MAP]`, or `cropcloud --screenshot PATH MAP` to render and exit.
#include <QApplication>
#include <QCommandLineParser>
#include <QSurfaceFormat>
#include <QTimer>
#include <QVTKOpenGLNativeWidget.h>

#include "MainWindow.h"
#include "view/CloudView.h"

int main(int argc, char** argv) {
  QSurfaceFormat::setDefaultFormat(QVTKOpenGLNativeWidget::defaultFormat());
  QApplication app(argc, argv);
  QApplication::setApplicationName("cropcloud");
  QCommandLineParser parser;
  parser.addHelpOption();
  parser.addPositionalArgument("map", "Map to open");
  QCommandLineOption shot("screenshot", "Render the map to PATH (PNG) and exit", "PATH");
  parser.addOption(shot);
  parser.process(app);

  cc::ui::MainWindow window;
  window.show();
  const QStringList args = parser.positionalArguments();
  const bool opened = args.isEmpty() || window.openMap(args.first());
  if (parser.isSet(shot)) {
    if (!opened) return 2;
    const QString out = parser.value(shot);
    QTimer::singleShot(300, [&] { QApplication::exit(window.view()->saveScreenshot(out) ? 0 : 3); });
  }
  return app.exec();
}
