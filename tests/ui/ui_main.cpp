// ui_tests: runs every GUI test class; exits 77 (CTest: skipped) when there is no display to open windows on.
#include <QApplication>
#include <QDir>
#include <QStandardPaths>
#include <QTemporaryDir>
#include <QSurfaceFormat>
#include <QTest>
#include <QVTKOpenGLNativeWidget.h>
#include <cstdio>
#include <cstdlib>

#include "test_documents.h"
#include "test_help.h"
#include "test_growth.h"
#include "test_orchard_workflow.h"
#include "test_annotate.h"
#include "test_plot_edit.h"
#include "test_plots.h"
#include "test_real_data.h"
#include "test_selection.h"
#include "test_viewer_detail.h"

int main(int argc, char** argv) {
  if (!std::getenv("DISPLAY") && !std::getenv("WAYLAND_DISPLAY") && !std::getenv("QT_QPA_PLATFORM")) {
    std::fprintf(stderr, "ui_tests: no display (run under xvfb-run, as ./test.sh does); skipping\n");
    return 77;
  }
  // Test mode keeps settings and recovery files under $HOME/.qttest; a HOME of its own per run stops parallel runs
  // (other build folders, CI next to a developer) from deleting each other's recovery files mid-test.
  QTemporaryDir home(QDir::tempPath() + "/cropcloud-ui-tests-XXXXXX");
  if (home.isValid()) qputenv("HOME", home.path().toLocal8Bit());
  QSurfaceFormat::setDefaultFormat(QVTKOpenGLNativeWidget::defaultFormat());
  QApplication app(argc, argv);
  QApplication::setApplicationName("cropcloud-ui-tests");
  QApplication::setOrganizationName("cropcloud");
  // Settings, recent files and recovery files go to a test location, not the user's.
  QStandardPaths::setTestModeEnabled(true);
  // Each class runs in its own scope (a fresh window per class, destroyed before the next starts).
  int failed = 0;
  // `ui_tests SomeTest [qtest options]` runs only that class (the first argument names a class, not an option).
  const QString only = argc > 1 && argv[1][0] != '-' ? QString(argv[1]) : QString();
  if (!only.isEmpty()) argv[1] = argv[0], ++argv, --argc;
  auto run = [&](auto&& test) {
    const QString name = QString(test.metaObject()->className()).section("::", -1);
    if (only.isEmpty() || only == name) failed += QTest::qExec(&test, argc, argv);
  };
  run(cc::test::OrchardWorkflowTest());
  run(cc::test::DocumentsTest());
  run(cc::test::PlotsTest());
  run(cc::test::SelectionTest());
  run(cc::test::PlotEditTest());
  run(cc::test::AnnotateTest());
  run(cc::test::HelpTest());
  run(cc::test::GrowthTest());
  run(cc::test::ViewerDetailTest());
  run(cc::test::RealDataTest());
  return failed == 0 ? 0 : 1;
}
