#include "actions/HelpActions.h"

#include <Eigen/Core>
#include <QAction>
#include <QApplication>
#include <QDesktopServices>
#include <QDir>
#include <QFileInfo>
#include <QMainWindow>
#include <QMenuBar>
#include <QMessageBox>
#include <QUrl>
#include <vtkVersion.h>

#include "Dialogs.h"
#include "cropcloud/threads.h"

// Set for this file only by ui/CMakeLists.txt, so a version bump recompiles one file.
#ifndef CROPCLOUD_VERSION
#error "CROPCLOUD_VERSION must be defined by the build"
#endif

namespace cc::ui {

HelpActions::HelpActions(QMainWindow* w, Dialogs* dialogs) : QObject(w), window_(w), dialogs_(dialogs) {
  QMenu* help = w->menuBar()->addMenu(tr("&Help"));
  guide_ = help->addAction(tr("&User guide"), this, &HelpActions::openUserGuide, QKeySequence::HelpContents);
  guide_->setObjectName("actionUserGuide");
  guide_->setToolTip(tr("Open the cropcloud user guide in the web browser (F1)"));
  help->addSeparator();
  about_ = help->addAction(tr("&About cropcloud"), this, [this] {
    // Window-modal and not blocking, so tests and scripted sessions keep their event loop.
    auto* box = new QMessageBox(QMessageBox::NoIcon, tr("About cropcloud"), aboutText(), QMessageBox::Ok, window_);
    box->setTextFormat(Qt::RichText);
    box->setAttribute(Qt::WA_DeleteOnClose);
    box->setObjectName("aboutBox");
    box->open();
  });
  about_->setObjectName("actionAbout");
  about_->setMenuRole(QAction::AboutRole);
  help->addAction(tr("About &Qt"), qApp, &QApplication::aboutQt)->setMenuRole(QAction::AboutQtRole);
}

QString HelpActions::aboutText() {
  const QString eigen = QString("%1.%2.%3").arg(EIGEN_WORLD_VERSION).arg(EIGEN_MAJOR_VERSION).arg(EIGEN_MINOR_VERSION);
  return tr("<h3>cropcloud %1</h3>"
            "<p>LiDAR maps of fields for agronomists and breeders: ground, plot grids, orchard trees, single plants "
            "and percentile heights. <tt>cropcloud-cli</tt> runs the same analysis headless.</p>"
            "<p>Built with:</p><table cellspacing='0' cellpadding='2'>"
            "<tr><td>Qt %2 (running %3)</td><td>LGPL-3.0 / GPL-2.0+</td></tr>"
            "<tr><td>VTK %4</td><td>BSD-3-Clause</td></tr>"
            "<tr><td>PCL %5</td><td>BSD-3-Clause</td></tr>"
            "<tr><td>Eigen %6</td><td>MPL-2.0</td></tr>"
            "<tr><td>nlohmann-json, CLI11, oneTBB, Qhull</td><td>MIT, BSD-3-Clause, Apache-2.0, Qhull</td></tr>"
            "</table>"
            "<p>Each library is used under its own licence; see /usr/share/doc/&lt;package&gt;/copyright. "
            "cropcloud's own licence has not been declared yet.</p>"
            "<p>Parallel work uses up to %7 threads (<tt>--threads N</tt> or <tt>CROPCLOUD_THREADS</tt>).</p>")
      .arg(QStringLiteral(CROPCLOUD_VERSION), QStringLiteral(QT_VERSION_STR), QString::fromLatin1(qVersion()),
           QString::fromLatin1(vtkVersion::GetVTKVersion()), QStringLiteral(CROPCLOUD_PCL_VERSION), eigen,
           QString::number(cc::maxThreads()));
}

QString HelpActions::userGuidePath() {
  const QString installed =
      QDir(QCoreApplication::applicationDirPath()).filePath("../share/doc/cropcloud/index.html");
  for (const QString& p : {installed, QStringLiteral(CROPCLOUD_DOCS_HTML_DIR "/index.html"),
                           QStringLiteral(CROPCLOUD_DOCS_SOURCE_DIR "/index.md")})
    if (QFileInfo(p).isFile()) return QFileInfo(p).canonicalFilePath();
  return {};
}

void HelpActions::openUserGuide() {
  const QString path = userGuidePath();
  if (path.isEmpty())
    return dialogs_->error(tr("User guide"), tr("The user guide is not installed. It is in the docs/ folder of the "
                                                "cropcloud sources and in /usr/share/doc/cropcloud of the package."));
  if (!QDesktopServices::openUrl(QUrl::fromLocalFile(path)))
    dialogs_->error(tr("User guide"), tr("No program could open %1; open it in a web browser.").arg(path));
}

}  // namespace cc::ui
