#include "test_help.h"

#include <QAction>
#include <QDesktopServices>
#include <QFileInfo>
#include <QMessageBox>
#include <QTest>

#include "actions/HelpActions.h"
#include "cropcloud/threads.h"
#include "ui_fixture.h"

namespace cc::test {

void HelpTest::aboutShowsVersionsAndLicences() {
  auto w = makeWindow();
  auto* about = w->window->findChild<QAction*>("actionAbout");
  QVERIFY(about);
  about->trigger();
  auto* box = w->window->findChild<QMessageBox*>("aboutBox");
  QVERIFY(box);
  const QString text = box->text();
  // The expected strings come from the build system and the libraries' own headers, not from HelpActions.
  QVERIFY2(text.contains("cropcloud " CROPCLOUD_TEST_PROJECT_VERSION), qPrintable(text));
  QVERIFY2(text.contains("Qt " QT_VERSION_STR), qPrintable(text));
  QVERIFY2(text.contains("PCL " CROPCLOUD_TEST_PCL_VERSION), qPrintable(text));
  QVERIFY(text.contains("VTK 9."));
  for (const char* licence : {"LGPL-3.0", "BSD-3-Clause", "MPL-2.0"}) QVERIFY2(text.contains(licence), licence);
  box->accept();
}

void HelpTest::aboutShowsTheThreadLimitInForce() {
  auto w = makeWindow();
  auto* about = w->window->findChild<QAction*>("actionAbout");
  QVERIFY(about);
  for (unsigned n : {3u, 1u}) {
    setMaxThreads(n);  // what main_gui does with --threads N
    about->trigger();
    auto* box = w->window->findChild<QMessageBox*>("aboutBox");
    QVERIFY(box);
    const QString text = box->text();
    box->setObjectName("seen");  // the next trigger's box is the one found next
    box->accept();
    QVERIFY2(text.contains(QString("up to %1 threads").arg(n)), qPrintable(text));
  }
  setMaxThreads(0);
}

void HelpTest::userGuideOpensTheLocalGuide() {
  auto w = makeWindow();
  auto* guide = w->window->findChild<QAction*>("actionUserGuide");
  QVERIFY(guide);
  QDesktopServices::setUrlHandler("file", this, "receiveUrl");
  opened_ = QUrl();
  guide->trigger();
  QDesktopServices::unsetUrlHandler("file");
  QVERIFY2(w->errors.isEmpty(), qPrintable(w->errors.join("; ")));
  QVERIFY(opened_.isLocalFile());
  const QFileInfo page(opened_.toLocalFile());
  QVERIFY2(page.isFile(), qPrintable(page.filePath()));
  QVERIFY(page.fileName() == "index.html" || page.fileName() == "index.md");
}

}  // namespace cc::test
