#pragma once
// Scans of the open sequence, loaded on demand (deskewed, with their range image and world
// coordinates) and kept in a small LRU; neighbours of the shown scan are prefetched in the
// background, so stepping through a long sequence never waits for the disk.
#include <list>
#include <map>
#include <memory>
#include <mutex>
#include <set>
#include <string>

#include <QObject>
#include <QThreadPool>

#include "core/scan/range_image.hpp"
#include "core/scan/sequence.hpp"

namespace dynalabel::ui {

struct ScanData {
  std::size_t index = 0;
  Scan scan;  ///< deskewed, sensor frame at its stamp
  RangeImage image;
  std::vector<Eigen::Vector3f> world;  ///< world frame (relative to the sequence's first pose)
  Eigen::Vector3f sensor = Eigen::Vector3f::Zero();  ///< sensor position in that frame
  /// Why the scan is shown as recorded, not deskewed (empty when it is deskewed or has no poses).
  std::string deskew_problem;
};

class ScanCache : public QObject {
  Q_OBJECT
 public:
  explicit ScanCache(std::shared_ptr<const Sequence> sequence, std::size_t capacity = 12,
                     QObject* parent = nullptr);
  ~ScanCache() override;

  std::shared_ptr<const ScanData> get(std::size_t index);
  /// Loads scans around `index` in the background.
  void prefetch(std::size_t index, int radius = 2);
  const Sequence& sequence() const { return *sequence_; }
  Eigen::Vector3d origin() const { return origin_; }

 private:
  std::shared_ptr<ScanData> load(std::size_t index) const;
  void insert(std::size_t index, std::shared_ptr<ScanData> data);

  std::shared_ptr<const Sequence> sequence_;
  std::size_t capacity_;
  Eigen::Vector3d origin_ = Eigen::Vector3d::Zero();
  std::mutex mutex_;
  std::map<std::size_t, std::shared_ptr<ScanData>> scans_;
  std::list<std::size_t> recent_;  ///< most recent first
  std::set<std::size_t> loading_;
  std::shared_ptr<bool> alive_ = std::make_shared<bool>(true);
  QThreadPool pool_;  ///< its own threads: waiting for them never waits for other work
};

}  // namespace dynalabel::ui
