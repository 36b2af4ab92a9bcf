// cropcloud: the desktop application. `cropcloud [--threads N] [MAP|PROJECT]`, or `cropcloud --screenshot PATH
// [--top] [--colour MODE] MAP [PROJECT]` to render and exit (errors go to stderr with a non-zero exit code; no
// dialog ever blocks). scripts/make_screenshots.sh makes the user guide's pictures this way.
#include <QAction>
#include <QApplication>
#include <QComboBox>
#include <QCoreApplication>
#include <QCommandLineParser>
#include <QSurfaceFormat>
#include <QTimer>
#include <QVTKOpenGLNativeWidget.h>
#include <cstdio>
#include <cstring>
#include <memory>

#include "DocumentController.h"
#include "MainWindow.h"
#include "actions/FileActions.h"
#include "actions/ViewActions.h"
#include "cropcloud/threads.h"
#include "jobs/JobRunner.h"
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
  // A map's unit cannot be asked: it is read as the project (or nothing) declares.
  d.choose = [](const QString&, const QString&, const QStringList&, int) { return QString(); };
  w.setDialogs(d);
  auto grab = [&w, out] {
    w.scene()->flush();
    // Give the window one event-loop turn to lay out and paint before grabbing the frame.
    QTimer::singleShot(200, &w, [&w, out] {
      if (w.view()->saveScreenshot(out)) return QApplication::exit(0);
      std::fprintf(stderr, "cropcloud: could not write %s\n", qPrintable(out));
      QApplication::exit(3);
    });
  };
  // A project starts jobs of its own (refitting its ground, measuring its plots) whose results change the picture:
  // grab once no job has run for a few polls, since one job's result may start the next.
  auto finish = [&w, &failed, grab] {
    auto* poll = new QTimer(&w);
    auto idleTicks = std::make_shared<int>(0);
    QObject::connect(poll, &QTimer::timeout, &w, [&w, &failed, grab, poll, idleTicks] {
      if (failed) return poll->stop(), QApplication::exit(2);
      *idleTicks = w.jobs()->busy() ? 0 : *idleTicks + 1;
      if (*idleTicks < 3) return;
      poll->stop();
      grab();
    });
    poll->start(100);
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

// --colour takes the View toolbar's modes by a short name; -1 when the name is unknown.
int colourIndex(const cc::ui::ViewActions& v, const QString& name) {
  const QStringList names{"elevation", "height", "intensity", "classification", "rgb", "cluster", "plot"};
  const int mode = names.indexOf(name.toLower());
  return mode < 0 ? -1 : v.colourBy()->findData(mode);
}

// The command line, described once for the GUI application and for --help without a display.
struct CommandLine {
  QCommandLineOption shot{"screenshot", "Render MAP [PROJECT] to PATH (PNG) and exit", "PATH"};
  QCommandLineOption top{"top", "With --screenshot: the top (plan) view instead of the 3D view"};
  QCommandLineOption colour{"colour", "With --screenshot: colour by elevation, height, intensity, classification, "
                                      "rgb or plot", "MODE"};
  // The CLI's option, in the same words: the view's own loops and the core routines the jobs run share the limit.
  QCommandLineOption threads{"threads", "Threads for the parallel routines (default: CROPCLOUD_THREADS or every "
                                        "hardware thread); results are identical for any count", "N"};
  void describe(QCommandLineParser& parser) const {
    parser.setApplicationDescription("cropcloud: LiDAR maps of fields for agronomists");
    parser.addHelpOption();
    parser.addPositionalArgument("file", "Map (.las .pcd .ply .xyz ...) or project (.cropcloud) to open");
    parser.addOption(shot);
    parser.addOption(top);
    parser.addOption(colour);
    parser.addOption(threads);
  }
};

bool asksForHelp(int argc, char** argv) {
  for (int i = 1; i < argc; ++i)
    for (const char* h : {"-h", "--help", "-?", "--help-all"})
      if (!std::strcmp(argv[i], h)) return true;
  return false;
}

}  // namespace

int main(int argc, char** argv) {
  const CommandLine cl;
  // A QApplication needs a display and aborts without one (exit 134): help is printed from a core application.
  if (asksForHelp(argc, argv)) {
    QCoreApplication core(argc, argv);
    QCoreApplication::setApplicationName("cropcloud");
    QCommandLineParser parser;
    cl.describe(parser);
    parser.process(core);  // prints the help and exits 0
    return 0;
  }
  QSurfaceFormat::setDefaultFormat(QVTKOpenGLNativeWidget::defaultFormat());
  QApplication app(argc, argv);
  QApplication::setApplicationName("cropcloud");
  QApplication::setOrganizationName("cropcloud");
  QCommandLineParser parser;
  cl.describe(parser);
  parser.process(app);
  const QStringList args = parser.positionalArguments();
  const QCommandLineOption &shot = cl.shot, &top = cl.top, &colour = cl.colour;
  if (parser.isSet(cl.threads)) {
    bool ok = false;
    const unsigned n = parser.value(cl.threads).toUInt(&ok);
    if (!ok || n < 1 || n > 1024) {
      std::fprintf(stderr, "cropcloud: --threads %s: not a thread count; give a whole number from 1 to 1024\n",
                   qPrintable(parser.value(cl.threads)));
      return 1;
    }
    cc::setMaxThreads(n);
  }

  cc::ui::MainWindow window;
  window.show();
  if (parser.isSet(shot)) {
    if (args.isEmpty()) {
      std::fprintf(stderr, "cropcloud: --screenshot needs a map: cropcloud --screenshot PATH MAP [PROJECT]\n");
      return 1;
    }
    if (parser.isSet(top)) window.viewActions()->topView()->setChecked(true);
    if (parser.isSet(colour)) {
      const int index = colourIndex(*window.viewActions(), parser.value(colour));
      if (index < 0) {
        std::fprintf(stderr, "cropcloud: --colour %s: not a colour mode (elevation, height, intensity, "
                             "classification, rgb, plot)\n", qPrintable(parser.value(colour)));
        return 1;
      }
      window.viewActions()->colourBy()->setCurrentIndex(index);
      window.viewActions()->fixColour();  // asked for: an RGB map does not switch it
    }
    return screenshot(window, parser.value(shot), args);
  }
  if (!args.isEmpty())
    window.fileActions()->openAny(args.first());
  else
    window.documents()->offerRecovery();
  return QApplication::exec();
}
