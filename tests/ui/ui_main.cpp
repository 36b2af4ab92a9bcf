// ui_tests: runs every GUI test class; exits 77 (CTest: skipped) when there is no display to open windows on.
// `ui_tests PlotsTest SelectionTest [QTest options]` runs only the named classes (leading arguments ending in Test).
#include <QApplication>
#include <QDir>
#include <QStandardPaths>
#include <QTemporaryDir>
#include <QSurfaceFormat>
#include <QTest>
#include <QVTKOpenGLNativeWidget.h>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <set>
#include <string>

#include "test_documents.h"
#include "test_help.h"
#include "test_growth.h"
#include "test_growth_hand.h"
#include "test_growth_align.h"
#include "test_orchard_workflow.h"
#include "test_annotate.h"
#include "test_plot_edit.h"
#include "test_plots.h"
#include "test_real_data.h"
#include "test_selection.h"
#include "test_soil_free.h"
#include "test_one_set.h"
#include "test_units.h"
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
  std::set<std::string> only;
  while (argc > 1 && argv[1][0] != '-' && std::strlen(argv[1]) > 4 &&
         !std::strcmp(argv[1] + std::strlen(argv[1]) - 4, "Test")) {
    only.insert(argv[1]);
    for (int i = 1; i + 1 < argc; ++i) argv[i] = argv[i + 1];
    --argc;
  }
  // Each class runs in its own scope (a fresh window per class, destroyed before the next starts).
  int failed = 0, ran = 0;
  auto run = [&](auto&& test) {
    std::string name = test.metaObject()->className();
    name = name.substr(name.rfind(':') == std::string::npos ? 0 : name.rfind(':') + 1);
    if (!only.empty() && !only.count(name)) return;
    ++ran;
    failed += QTest::qExec(&test, argc, argv);
  };
  run(cc::test::OrchardWorkflowTest());
  run(cc::test::DocumentsTest());
  run(cc::test::PlotsTest());
  run(cc::test::SelectionTest());
  run(cc::test::PlotEditTest());
  run(cc::test::AnnotateTest());
  run(cc::test::HelpTest());
  run(cc::test::GrowthTest());
  run(cc::test::GrowthHandTest());
  run(cc::test::GrowthAlignTest());
  run(cc::test::ViewerDetailTest());
  run(cc::test::RealDataTest());
  run(cc::test::SoilFreeTest());
  run(cc::test::UnitsTest());
  run(cc::test::OneSetOfNumbersTest());
  if (ran == 0) {
    std::fprintf(stderr, "ui_tests: no test class of that name\n");
    return 1;
  }
  return failed == 0 ? 0 : 1;
}
