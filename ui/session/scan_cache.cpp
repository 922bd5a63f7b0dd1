#include "ui/session/scan_cache.hpp"

#include <QThreadPool>
#include <QtConcurrent>

#include "core/common/error.hpp"
#include "core/scan/scan_in_world.hpp"

namespace dynalabel::ui {

ScanCache::ScanCache(std::shared_ptr<const Sequence> sequence, std::size_t capacity,
                     QObject* parent)
    : QObject(parent), sequence_(std::move(sequence)), capacity_(capacity) {
  if (!sequence_->trajectory().empty())
    origin_ = sequence_->trajectory().at(sequence_->stamp(0))->translation();
  pool_.setMaxThreadCount(1);
}

ScanCache::~ScanCache() {
  *alive_ = false;
  pool_.waitForDone();
}

std::shared_ptr<ScanData> ScanCache::load(std::size_t index) const {
  auto d = std::make_shared<ScanData>();
  d->index = index;
  const bool has_poses = !sequence_->trajectory().empty();
  ScanInWorld in_world;
  try {
    in_world = readScanInWorld(*sequence_, index, origin_, has_poses);
  } catch (const Error& e) {
    // Shown as recorded, and said so, when the poses do not cover the sweep.
    d->deskew_problem = e.what();
    in_world = readScanInWorld(*sequence_, index, origin_, false);
  }
  d->scan = std::move(in_world.scan);
  d->image = std::move(in_world.image);
  d->sensor = in_world.origin;
  d->world = std::move(in_world.points);
  return d;
}

void ScanCache::insert(std::size_t index, std::shared_ptr<ScanData> data) {
  scans_[index] = std::move(data);
  recent_.remove(index);
  recent_.push_front(index);
  while (recent_.size() > capacity_) {
    scans_.erase(recent_.back());
    recent_.pop_back();
  }
}

std::shared_ptr<const ScanData> ScanCache::get(std::size_t index) {
  {
    std::lock_guard<std::mutex> lock(mutex_);
    const auto it = scans_.find(index);
    if (it != scans_.end()) {
      recent_.remove(index);
      recent_.push_front(index);
      return it->second;
    }
  }
  auto data = load(index);
  std::lock_guard<std::mutex> lock(mutex_);
  insert(index, data);
  return data;
}

void ScanCache::prefetch(std::size_t index, int radius) {
  for (int d = 1; d <= radius; ++d) {
    for (int sign : {1, -1}) {
      const long k = static_cast<long>(index) + sign * d;
      if (k < 0 || static_cast<std::size_t>(k) >= sequence_->size()) continue;
      const auto i = static_cast<std::size_t>(k);
      {
        std::lock_guard<std::mutex> lock(mutex_);
        if (scans_.count(i) || loading_.count(i)) continue;
        loading_.insert(i);
      }
      auto alive = alive_;
      (void)QtConcurrent::run(&pool_, [this, i, alive] {
        std::shared_ptr<ScanData> data;
        try {
          if (*alive) data = load(i);
        } catch (const std::exception&) {
          // A broken scan shows its error when it is opened, not during prefetch.
        }
        if (!*alive) return;
        std::lock_guard<std::mutex> lock(mutex_);
        loading_.erase(i);
        if (data && !scans_.count(i)) insert(i, data);
      });
    }
  }
}

}  // namespace dynalabel::ui
