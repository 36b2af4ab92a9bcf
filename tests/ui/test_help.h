// Help menu through the real window: About names the CMake project version and the libraries' versions and
// licences, and the thread limit in force (what --threads and CROPCLOUD_THREADS set); User guide asks the desktop to open an existing local guide page (a file: URL handler stands in for
// the browser).
#pragma once
#include <QObject>
#include <QUrl>

namespace cc::test {

class HelpTest : public QObject {
  Q_OBJECT
 public slots:
  void receiveUrl(const QUrl& url) { opened_ = url; }

 private slots:
  void aboutShowsVersionsAndLicences();
  void aboutShowsTheThreadLimitInForce();
  void userGuideOpensTheLocalGuide();

 private:
  QUrl opened_;
};

}  // namespace cc::test
