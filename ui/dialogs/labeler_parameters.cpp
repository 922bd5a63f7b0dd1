#include "ui/dialogs/labeler_parameters.hpp"

#include <QCoreApplication>
#include <map>

namespace dynalabel::ui {
namespace {

// Units that are words, translated like the descriptions.
[[maybe_unused]] constexpr const char* kWordUnits[] = {
    QT_TRANSLATE_NOOP("LabelerParameter", "scans"),
    QT_TRANSLATE_NOOP("LabelerParameter", "points")};

struct Entry {
  const char* description;
  const char* unit;
};

// Every field of occupancy::LabelerConfig (labeler_config.cpp lists them); the descriptions are
// marked for translation here and translated when shown.
const std::map<std::string, Entry>& entries() {
  static const std::map<std::string, Entry> table = {
      {"voxel_size_m", {QT_TRANSLATE_NOOP("LabelerParameter", "Voxel edge"), "m"}},
      {"deskew", {QT_TRANSLATE_NOOP("LabelerParameter", "Undistort each sweep by its motion"), ""}},
      {"two_passes",
       {QT_TRANSLATE_NOOP("LabelerParameter",
                          "Free space from the whole sequence first (two passes)"),
        ""}},
      {"block_discontinuities",
       {QT_TRANSLATE_NOOP("LabelerParameter", "Block voxels behind range discontinuities"), ""}},
      {"block_neighbours",
       {QT_TRANSLATE_NOOP("LabelerParameter", "Block the neighbours of occupied voxels"), ""}},
      {"candidate_window_scans",
       {QT_TRANSLATE_NOOP("LabelerParameter", "Scans whose candidates count for a scan"), "scans"}},
      {"ground_candidate_max_angle_deg",
       {QT_TRANSLATE_NOOP("LabelerParameter", "Ground plane input: elevation below"), "°"}},
      {"ground_ransac_threshold_m",
       {QT_TRANSLATE_NOOP("LabelerParameter", "Ground plane: inlier distance"), "m"}},
      {"ground_max_slope_deg",
       {QT_TRANSLATE_NOOP("LabelerParameter", "Ground growth: steepest slope"), "°"}},
      {"candidate_cluster_radius_m",
       {QT_TRANSLATE_NOOP("LabelerParameter", "Candidate clustering radius"), "m"}},
      {"min_seed_cluster_diameter_m",
       {QT_TRANSLATE_NOOP("LabelerParameter", "Smallest seed cluster diameter"), "m"}},
      {"segmentation_angle_deg",
       {QT_TRANSLATE_NOOP("LabelerParameter", "Range image segmentation angle"), "°"}},
      {"min_candidate_ratio",
       {QT_TRANSLATE_NOOP("LabelerParameter", "Share of candidate points a moving cluster needs"),
        "0–1"}},
      {"min_cluster_points",
       {QT_TRANSLATE_NOOP("LabelerParameter", "Fewest points of a cluster"), "points"}},
      {"min_range_m", {QT_TRANSLATE_NOOP("LabelerParameter", "Closest range labelled"), "m"}},
      {"max_range_m",
       {QT_TRANSLATE_NOOP("LabelerParameter", "Farthest range labelled (0: from sensor and speed)"),
        "m"}},
      {"refine_poses",
       {QT_TRANSLATE_NOOP("LabelerParameter", "Refine the poses by registration"), ""}},
      {"ground_ransac_iterations",
       {QT_TRANSLATE_NOOP("LabelerParameter", "Ground plane: RANSAC iterations"), ""}},
      {"hold_continuously_occupied",
       {QT_TRANSLATE_NOOP("LabelerParameter", "Keep voxels occupied in every scan as candidates"),
        ""}},
      {"ceiling_min_height_m",
       {QT_TRANSLATE_NOOP("LabelerParameter", "Ceiling: lowest height above the sensor (0: off)"),
        "m"}},
      {"ceiling_min_azimuth_deg",
       {QT_TRANSLATE_NOOP("LabelerParameter", "Ceiling: smallest elevation (0: off)"), "°"}},
      {"surface_border_needs_candidate",
       {QT_TRANSLATE_NOOP("LabelerParameter", "Surface borders need candidate evidence"), ""}},
      {"ground_growth_keeps_to_plane",
       {QT_TRANSLATE_NOOP("LabelerParameter", "Ground growth keeps near the fitted plane"), ""}},
      {"validation_skips_ground_blocked",
       {QT_TRANSLATE_NOOP("LabelerParameter", "Validation leaves out points next to the ground"),
        ""}},
      {"free_space_hits_per_free",
       {QT_TRANSLATE_NOOP("LabelerParameter",
                          "Free space: scans holding points one free scan outweighs (0: off)"),
        "scans"}},
      {"tracks", {QT_TRANSLATE_NOOP("LabelerParameter", "Follow objects over time (tracks)"), ""}},
      {"track_window_scans",
       {QT_TRANSLATE_NOOP("LabelerParameter", "Tracks: how far back they are followed"), "scans"}},
      {"track_motion_window_scans",
       {QT_TRANSLATE_NOOP("LabelerParameter", "Tracks: scans the speed is taken over"), "scans"}},
      {"track_min_displacement_m",
       {QT_TRANSLATE_NOOP("LabelerParameter", "Tracks: smallest displacement that is motion"),
        "m"}},
      {"track_min_validated_scans",
       {QT_TRANSLATE_NOOP("LabelerParameter", "Tracks: validated scans a track needs"), "scans"}},
      {"track_rest_is_static",
       {QT_TRANSLATE_NOOP("LabelerParameter",
                          "Tracks: standing still is static, even if validated"),
        ""}},
      {"threads", {QT_TRANSLATE_NOOP("LabelerParameter", "Threads (0: all cores)"), ""}},
  };
  return table;
}

}  // namespace

ParameterText parameterText(const std::string& identifier) {
  const auto found = entries().find(identifier);
  if (found == entries().end()) return {QString::fromStdString(identifier), {}};
  const QString unit = QString::fromUtf8(found->second.unit);
  return {QCoreApplication::translate("LabelerParameter", found->second.description),
          unit == "scans" || unit == "points"
              ? QCoreApplication::translate("LabelerParameter", found->second.unit)
              : unit};
}

QString parameterGroupName(const std::string& group) {
  if (group == "paper") return QCoreApplication::translate("LabelerParameter", "from the paper");
  if (group == "beyond_paper")
    return QCoreApplication::translate("LabelerParameter", "beyond the paper");
  return QCoreApplication::translate("LabelerParameter", "execution");
}

}  // namespace dynalabel::ui
