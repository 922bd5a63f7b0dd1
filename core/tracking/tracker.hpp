#pragma once
// Object tracks over time: the objects the occupancy evidence validated in single scans are
// associated from scan to scan, and each track is followed forwards and backwards into scans
// where the evidence alone missed it (an object walking away along the beams never frees the
// voxels ahead of it; a slow one turns few voxels per scan). The labeller runs offline, so a
// scan is final only once the scans after it, up to `window_scans`, have been seen.
//
// A track moves in a scan when its centroid travels at least `min_displacement_m` within
// `motion_window_scans` before and after it, and the occupancy evidence validated it in at least
// `min_validated_scans` scans; optionally, it is at rest where it goes less than that distance
// even if validated. Used by the labeller and by the GUI's track tools.
#include <cstdint>
#include <deque>
#include <memory>
#include <optional>
#include <vector>

#include <Eigen/Core>

#include "core/scan/range_image.hpp"

namespace dynalabel::tracking {

struct TrackerConfig {
  float voxel_size_m = 0.3f;    ///< association resolution (the labeller's voxel)
  int window_scans = 10;        ///< how far back a track is followed, and how late scans are final
  int motion_window_scans = 5;  ///< +- scans over which a track's displacement is measured
  float min_displacement_m = 0.3f;  ///< ... and must reach this to count as moving
  int min_validated_scans = 2;      ///< scans the occupancy evidence must have validated it in
  /// A track at rest in a scan (its centroid's median step, over the motion window and over the
  /// scans either side, goes less than `min_displacement_m` in the window's time) is not moving
  /// there even where the evidence validated it: a person who stands and later walks off, or
  /// walks up and stops, stands in voxels seen free before or after, so occupancy calls the
  /// standing phase moving.
  bool rest_overrides_validation = false;
  float segmentation_angle_deg = 10.0f;  ///< range-image growth into unvalidated scans
  int min_points = 5;                    ///< smallest object followed
  /// Angle between neighbouring beams (radians): far objects are sampled sparsely, so the same
  /// surface a scan later lies up to range x spacing away from its previous points.
  float beam_spacing_rad = 0.0074f;
};

/// One scan as the tracker sees it. The arrays stay alive and unchanged until the scan is
/// taken back final (takeFinal).
struct ScanView {
  std::size_t scan = 0;
  double time_s = 0.0;
  const std::vector<Eigen::Vector3f>* world = nullptr;   ///< per point, one fixed world frame
  const std::vector<Eigen::Vector3f>* sensor = nullptr;  ///< per point, sensor frame
  const std::vector<float>* range = nullptr;
  const std::vector<std::uint16_t>* ring = nullptr;
  const std::vector<std::uint16_t>* column = nullptr;
  const RangeImage* image = nullptr;
  /// Points that may belong to an object (in range; ground only where a candidate).
  const std::vector<std::uint8_t>* usable = nullptr;
  /// Ground and ceiling: they join an object's border but do not extend it.
  const std::vector<std::uint8_t>* no_growth = nullptr;
  /// Per point: its voxel held points of earlier scans that were not the tracked object's.
  /// Optional (nullptr: no such knowledge).
  const std::vector<std::uint8_t>* occupied_before = nullptr;
  /// Objects the occupancy evidence validated in this scan (point indices).
  std::vector<std::vector<std::int32_t>> validated;
};

/// A scan whose tracks are settled.
struct TrackedScan {
  std::size_t scan = 0;
  std::vector<std::int32_t> track;   ///< per point: track id or -1
  std::vector<std::uint8_t> moving;  ///< per point: 1 when its track moves in this scan
  std::vector<std::uint8_t> added;   ///< per point: the track found it, no validation did
  /// per point: validated, but its track is at rest here (rest_overrides_validation)
  std::vector<std::uint8_t> at_rest;
};

/// One track in one scan.
struct TrackStep {
  std::size_t scan = 0;
  double time_s = 0.0;
  Eigen::Vector3f centroid = Eigen::Vector3f::Zero();  ///< world frame of the ScanView
  /// Where the track is: the first centroid moved by each registered step since.
  Eigen::Vector3f position = Eigen::Vector3f::Zero();
  std::size_t points = 0;
  float diagonal = 0.0f;   ///< of its bounding box
  float range = 0.0f;      ///< mean distance from the sensor
  bool validated = false;  ///< the occupancy evidence validated it here
  /// Most of its points entered voxels that held other points before: a static surface seen
  /// anew (the line a beam ring draws across a table top slides along with the sensor).
  bool on_old_surface = false;
  bool moving = false;  ///< settled once the scan is final
  /// Validated here, but the track is at rest (rest_overrides_validation): not moving.
  bool at_rest = false;
};

struct Track {
  std::uint32_t id = 0;
  std::vector<TrackStep> steps;  ///< in scan order, one per scan, no gaps
  int validated_scans = 0;
};

class Tracker {
 public:
  explicit Tracker(TrackerConfig config);
  ~Tracker();
  Tracker(const Tracker&) = delete;
  Tracker& operator=(const Tracker&) = delete;

  /// Adds the next scan (scan numbers increase by one).
  void add(ScanView scan);
  /// The oldest scan once no later scan can change it (or after finish()), else nothing.
  std::optional<TrackedScan> takeFinal();
  /// No more scans: every scan held becomes final.
  void finish();

  /// Every track so far; steps of scans not yet final may still change.
  const std::vector<Track>& tracks() const { return tracks_; }

 private:
  struct Slot;
  struct Observation;
  void associate(Slot& slot);
  void extendForward(Slot& slot);
  void extendBackward(std::uint32_t track);
  /// Points of `points` (this scan's observation of a track) not near its last one moved by
  /// `shift`.
  std::vector<std::int32_t> unexplainedPart(const Observation& last, const Eigen::Vector3f& shift,
                                            const std::vector<std::int32_t>& points) const;
  /// Size and extent of the validated observation nearest the end a track is extended at.
  struct Reference {
    std::size_t points = 0;
    float diagonal = 0.0f;
    float range = 0.0f;
  };
  Reference reference(std::uint32_t track, bool at_end) const;
  /// Track `track`'s observation `from` (in the held slot `from_at`) followed into `into`, the
  /// slot next to it, expected moved by `shift`.
  std::optional<Observation> extend(std::uint32_t track, const Observation& from,
                                    std::size_t from_at, const Eigen::Vector3f& shift,
                                    bool known_velocity, const Reference& reference, Slot& into);
  /// The points of held slot `from_at` in the box [lo, hi] that stand apart from the track's body:
  /// beyond `near` of `from`, in no validated object, and, where a held scan saw the track
  /// elsewhere, standing there too.
  std::vector<std::int32_t> standingApart(std::uint32_t track, const Observation& from,
                                          std::size_t from_at, const Slot& into,
                                          const Eigen::Vector3f& lo, const Eigen::Vector3f& hi,
                                          float near);
  Eigen::Vector3f velocity(std::uint32_t track, bool at_end) const;
  bool onOldSurface(const Observation& obs, const Observation& from,
                    const std::vector<Eigen::Vector3f>& world) const;
  void settle(Slot& slot);
  /// Whether a step the evidence did not validate moves (settle's rule for followed steps).
  bool movesWhereFollowed(const Track& track, const TrackStep& step) const;
  /// Whether the track stands still around a step (rest_overrides_validation).
  bool atRest(const Track& track, const TrackStep& step) const;
  Observation observe(const Slot& slot, std::vector<std::int32_t> points, bool validated) const;
  /// Adds `obs` to `track` in `slot`; `own` gives its points to the track (a part that splits
  /// off leaves them with the track it was validated with).
  void record(std::uint32_t track, Slot& slot, Observation obs, bool own = true);

  TrackerConfig config_;
  std::deque<std::unique_ptr<Slot>> slots_;
  std::vector<Track> tracks_;
  bool finished_ = false;
};

}  // namespace dynalabel::tracking
