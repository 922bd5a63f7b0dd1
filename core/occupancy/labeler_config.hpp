#pragma once
// Every parameter of the occupancy labeler, with the paper's values as defaults. The config is
// loadable from YAML or JSON and recorded (as JSON) with every label set it produces.
#include <string>

#include <nlohmann/json_fwd.hpp>

#include "core/segmentation/ground_removal.hpp"

namespace dynalabel::occupancy {

struct LabelerConfig {
  // --- The paper's method and parameters -------------------------------------------------
  // Voxel integration
  double voxel_size_m = 0.3;          ///< paper: 0.3 m
  bool deskew = true;                 ///< undistort by per-point time and interpolated poses
  bool two_passes = true;             ///< free-space pass over the whole sequence first
  bool block_discontinuities = true;  ///< range-image discontinuities block voxels behind r1
  bool block_neighbours = true;       ///< voxels next to currently occupied ones are blocked
  int candidate_window_scans = 5;     ///< candidates of t-5..t count for scan t
  // Ground and ceiling removal
  double ground_candidate_max_angle_deg = 30.0;  ///< RANSAC input: elevation angle below this
  double ground_ransac_threshold_m = 0.25;
  double ground_max_slope_deg = 10.0;  ///< Bogoslavskyi growth: walkable slopes stay below ~10 deg
  // Two-stage clustering and validation
  double candidate_cluster_radius_m = 0.6;  ///< 2 x voxel size
  double min_seed_cluster_diameter_m = 0.2;
  double segmentation_angle_deg = 10.0;  ///< Bogoslavskyi's beta threshold
  double min_candidate_ratio = 0.6;
  int min_cluster_points = 5;

  // --- Beyond the paper ---------------------------------------------------------------------
  double min_range_m = 0.5;  ///< closer returns (the person carrying the sensor) are ignored
  /// Rays are integrated and points labelled up to this range; points beyond get label 0
  /// (unlabeled). 0: chosen from the sensor and platform when labelling starts (chooseMaxRange):
  /// 50 m for a car-mounted sensor, the paper's hand-held 30 m otherwise.
  double max_range_m = 0.0;
  /// "auto": check a few scan pairs with ICP and refine the poses when they disagree with the
  /// scans (> 5 cm); "always"; "never" (use the given poses as they are).
  std::string refine_poses = "auto";
  int ground_ransac_iterations = 100;
  // Rules added beyond the paper stay on by default only where they improve both real
  // SemanticKITTI clips and a simulated configuration they were not tuned on (README).
  /// A voxel that turns occupied after being seen free for `candidate_window_scans` scans stays
  /// a candidate while it holds points in every scan: the side of an object sliding along itself
  /// fills the same voxels for longer than the window. Foliage that a ray passed once was free
  /// for a scan, not for the window, and is not held. Off: no change on the real clips, and
  /// tracks follow such objects.
  bool hold_continuously_occupied = false;
  /// > 0: a ceiling is at least this far above the ground (2 m: door height); a lower "ceiling"
  /// is the heads and shoulders of a crowd around the sensor. Off (0): no change on the real
  /// clips, which have no ceiling.
  double ceiling_min_height_m = 0.0;
  /// > 0: ...and spans the view above the sensor: its RANSAC inliers cover at least this azimuth
  /// range (90 deg; the flat underside of one object lifted overhead covers a few). Off (0).
  double ceiling_min_azimuth_deg = 0.0;
  /// Ground and ceiling points join a cluster's border only where their voxel is a candidate:
  /// the feet of a walker stand in voxels that were free before, the ground around them not.
  /// On: better on both real clips and the simulated hall crowds.
  bool surface_border_needs_candidate = true;
  /// The ground's growth keeps within the slope over the distance from the sensor of the RANSAC
  /// plane (the platform stands on it): between two rings, ground 20 m off and the shoulders of
  /// a person a metre from the sensor pass the slope test, and the person became ground. On:
  /// drive 0.950 -> 0.966, the clips unchanged (README).
  bool ground_growth_keeps_to_plane = true;
  /// Validation counts candidates among the points that could be candidates: a voxel within
  /// one voxel of the ground is blocked whenever the ground beside it is seen (block_neighbours),
  /// so it is never seen free, and a walker's lowest half metre is never a candidate while the
  /// ground's own noise may be. Such points still belong to the object. A cluster with fewer
  /// than min_cluster_points others has no evidence (ground noise); where they are fewer than
  /// half of it (a low object), the paper's ratio over all points decides. On: clip 04 0.939 ->
  /// 0.959, clip 07 0.934 -> 0.955, the simulated configurations better or within 0.005 (README).
  bool validation_skips_ground_blocked = true;
  /// > 0: a voxel that held points in more than this many scans of the free-space pass for
  /// each scan it was seen free is a static surface, never a candidate. A surface's voxel is
  /// mostly empty space: rays cross that part unblocked where no point of the surface lands near
  /// (rays passing a box's silhouette a few centimetres off, or a table's edge on their way to
  /// the floor), and its next sight made it a candidate. A moving object holds a voxel for the
  /// few scans it takes to pass it. 0: off (the paper). 8: README.
  int free_space_hits_per_free = 8;
  /// Object tracks: validated clusters are associated from scan to scan, and a track is
  /// followed forwards and backwards into scans where the evidence missed it; there it is
  /// labelled moving when it travels `track_min_displacement_m` within
  /// `track_motion_window_scans` either side and was validated in `track_min_validated_scans`.
  /// On: clip 07 0.30 -> 0.92, clip 04 0.83 -> 0.87, and better on every simulated sequence.
  bool tracks = true;
  int track_window_scans = 10;  ///< how far back a track is followed
  int track_motion_window_scans = 5;
  double track_min_displacement_m = 0.3;  ///< one voxel: less is not a measured motion
  int track_min_validated_scans = 2;
  /// Where a track is at rest (its centroid's median step over `track_motion_window_scans`
  /// either side, and over the scans next to it, goes less than `track_min_displacement_m` in
  /// that window's time), its validated points are static: occupancy calls a person who walks up
  /// and stops, or stands and then walks off, moving while standing, because the voxels are seen
  /// free before or after; ground truth calls them standing.
  bool track_rest_is_static = true;

  // --- Execution ------------------------------------------------------------------------------
  int threads = 0;  ///< 0: all cores; 1: single-threaded (benchmarks)

  /// The naive ray-tracing baseline: one pass, no blocked voxels.
  static LabelerConfig naiveBaseline();

  /// Grouped as {"paper": ..., "beyond_paper": ..., "execution": ...}.
  nlohmann::json toJson() const;
  /// One level: name -> value (the settings table).
  nlohmann::json toFlatJson() const;
  /// Reads a YAML or JSON file; unknown keys are an error (a typo must not go unnoticed).
  static LabelerConfig fromFile(const std::string& path);
  /// Reads the grouped form or a flat map of parameters.
  static LabelerConfig fromJson(const nlohmann::json& j, const std::string& source);
  /// Throws Error when a value is out of its meaningful range.
  void validate(const std::string& source) const;
  /// The ground and ceiling part, with the RANSAC seed of one scan.
  segmentation::GroundParams groundParams(std::uint64_t scan_seed) const;
};

}  // namespace dynalabel::occupancy
