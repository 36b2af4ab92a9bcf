#include "jobs/JobRunner.h"

#include <algorithm>

namespace cc::ui {

void JobProgress::report(double fraction, std::string_view stage) {
  fraction_ = fraction;
  std::lock_guard<std::mutex> lock(mutex_);
  stage_.assign(stage);
}

QString JobProgress::stage() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return QString::fromStdString(stage_);
}

void JobRunner::begin(const QString& title, std::shared_ptr<JobProgress> p) {
  ++running_;
  title_ = title;
  active_.push_back(std::move(p));
  emit busyChanged(true, title);
}

void JobRunner::end(const QString& title, const std::shared_ptr<JobProgress>& p, bool ok) {
  --running_;
  active_.erase(std::remove(active_.begin(), active_.end(), p), active_.end());
  emit jobFinished(title, ok);
  emit busyChanged(running_ > 0, running_ > 0 ? title_ : QString());
}

void JobRunner::cancelAll() {
  for (auto& p : active_) p->cancel();
}

double JobRunner::fraction() const { return active_.empty() ? 0 : active_.back()->fraction(); }
QString JobRunner::stage() const { return active_.empty() ? QString() : active_.back()->stage(); }

}  // namespace cc::ui
