// ui_tests: runs every GUI test class; exits 77 (CTest: skipped) when there is no display to open windows on.
#include <QApplication>
#include <QStandardPaths>
#include <QSurfaceFormat>
#include <QTest>
#include <QVTKOpenGLNativeWidget.h>
#include <cstdio>
#include <cstdlib>

#include "test_documents.h"
#include "test_help.h"
#include "test_orchard_workflow.h"
#include "test_annotate.h"
#include "test_plot_edit.h"
#include "test_plots.h"
#include "test_selection.h"

int main(int argc, char** argv) {
  if (!std::getenv("DISPLAY") && !std::getenv("WAYLAND_DISPLAY") && !std::getenv("QT_QPA_PLATFORM")) {
    std::fprintf(stderr, "ui_tests: no display (run under xvfb-run, as ./test.sh does); skipping\n");
    return 77;
  }
  QSurfaceFormat::setDefaultFormat(QVTKOpenGLNativeWidget::defaultFormat());
  QApplication app(argc, argv);
  QApplication::setApplicationName("cropcloud-ui-tests");
  QApplication::setOrganizationName("cropcloud");
  // Settings, recent files and recovery files go to a test location, not the user's.
  QStandardPaths::setTestModeEnabled(true);
  int failed = 0;
  {
    cc::test::OrchardWorkflowTest t;
    failed += QTest::qExec(&t, argc, argv);
  }
  {
    cc::test::DocumentsTest t;
    failed += QTest::qExec(&t, argc, argv);
  }
  {
    cc::test::PlotsTest t;
    failed += QTest::qExec(&t, argc, argv);
  }
  {
    cc::test::SelectionTest t;
    failed += QTest::qExec(&t, argc, argv);
  }
  {
    cc::test::PlotEditTest t;
    failed += QTest::qExec(&t, argc, argv);
  }
  {
    cc::test::AnnotateTest t;
    failed += QTest::qExec(&t, argc, argv);
  }
  {
    cc::test::HelpTest t;
    failed += QTest::qExec(&t, argc, argv);
  }
  return failed == 0 ? 0 : 1;
}
