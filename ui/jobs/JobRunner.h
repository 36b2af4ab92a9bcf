// JobRunner: runs core routines off the UI thread (QtConcurrent + QFutureWatcher, QGIS-task style). Progress is
// a cc::Progress whose fraction and cancel flag are atomics, polled by the UI; the result (or the error) is
// delivered back on the UI thread. No processEvents() loops anywhere.
#pragma once
#include <QFutureWatcher>
#include <QObject>
#include <QString>
#include <QtConcurrent>
#include <atomic>
#include <exception>
#include <functional>
#include <memory>
#include <mutex>
#include <optional>
#include <string>

#include "cropcloud/error.h"
#include "cropcloud/progress.h"

namespace cc::ui {

class JobProgress : public Progress {
 public:
  void report(double fraction, std::string_view stage) override;
  bool cancelled() const override { return cancel_.load(); }
  void cancel() { cancel_ = true; }
  double fraction() const { return fraction_.load(); }
  QString stage() const;

 private:
  std::atomic<double> fraction_{0};
  std::atomic<bool> cancel_{false};
  mutable std::mutex mutex_;
  std::string stage_;
};

class JobRunner : public QObject {
  Q_OBJECT
 public:
  using QObject::QObject;
  // work runs on a worker thread; done / failed run on the UI thread. A cancelled job calls neither.
  template <class R>
  void run(const QString& title, std::function<R(Progress&)> work, std::function<void(R&)> done,
           std::function<void(const QString&)> failed);
  bool busy() const { return running_ > 0; }
  void cancelAll();
  // Fraction and stage of the most recent job still running (for the status bar).
  double fraction() const;
  QString stage() const;

 signals:
  void busyChanged(bool busy, const QString& title);
  void jobFinished(const QString& title, bool ok);

 private:
  void begin(const QString& title, std::shared_ptr<JobProgress> p);
  void end(const QString& title, const std::shared_ptr<JobProgress>& p, bool ok);
  int running_ = 0;
  std::vector<std::shared_ptr<JobProgress>> active_;
  QString title_;
};

template <class R>
void JobRunner::run(const QString& title, std::function<R(Progress&)> work, std::function<void(R&)> done,
                    std::function<void(const QString&)> failed) {
  auto progress = std::make_shared<JobProgress>();
  auto result = std::make_shared<std::optional<R>>();
  auto error = std::make_shared<std::exception_ptr>();
  auto* watcher = new QFutureWatcher<void>(this);
  connect(watcher, &QFutureWatcher<void>::finished, this, [=] {
    watcher->deleteLater();
    bool cancelled = false;
    QString message;
    if (*error) {
      try {
        std::rethrow_exception(*error);
      } catch (const Error& e) {
        cancelled = e.kind() == ErrorKind::Cancelled;
        message = QString::fromStdString(e.what());
      } catch (const std::bad_alloc&) {
        message = "not enough memory for " + title;
      } catch (const std::exception& e) {
        message = QString::fromStdString(e.what());
      }
    }
    end(title, progress, !*error);
    if (!*error) {
      done(**result);
    } else if (!cancelled && failed) {
      failed(message);
    }
  });
  begin(title, progress);
  watcher->setFuture(QtConcurrent::run([=] {
    try {
      result->emplace(work(*progress));
    } catch (...) {
      *error = std::current_exception();
    }
  }));
}

}  // namespace cc::ui
