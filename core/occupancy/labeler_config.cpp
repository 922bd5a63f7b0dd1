#include "core/occupancy/labeler_config.hpp"

#include <functional>
#include <map>

#include <yaml-cpp/yaml.h>
#include <nlohmann/json.hpp>

#include "core/common/error.hpp"
#include "core/registration/trajectory_refinement.hpp"

namespace dynalabel::occupancy {
namespace {

constexpr const char* kPaper = "paper";
constexpr const char* kBeyondPaper = "beyond_paper";
constexpr const char* kExecution = "execution";

/// One table of (group, name, member) drives reading, writing and the unknown-key check.
template <typename F>
void forEachField(LabelerConfig& c, F&& f) {
  f(kPaper, "voxel_size_m", c.voxel_size_m);
  f(kPaper, "deskew", c.deskew);
  f(kPaper, "two_passes", c.two_passes);
  f(kPaper, "block_discontinuities", c.block_discontinuities);
  f(kPaper, "block_neighbours", c.block_neighbours);
  f(kPaper, "candidate_window_scans", c.candidate_window_scans);
  f(kPaper, "ground_candidate_max_angle_deg", c.ground_candidate_max_angle_deg);
  f(kPaper, "ground_ransac_threshold_m", c.ground_ransac_threshold_m);
  f(kPaper, "ground_max_slope_deg", c.ground_max_slope_deg);
  f(kPaper, "candidate_cluster_radius_m", c.candidate_cluster_radius_m);
  f(kPaper, "min_seed_cluster_diameter_m", c.min_seed_cluster_diameter_m);
  f(kPaper, "segmentation_angle_deg", c.segmentation_angle_deg);
  f(kPaper, "min_candidate_ratio", c.min_candidate_ratio);
  f(kPaper, "min_cluster_points", c.min_cluster_points);
  f(kBeyondPaper, "min_range_m", c.min_range_m);
  f(kBeyondPaper, "max_range_m", c.max_range_m);
  f(kBeyondPaper, "refine_poses", c.refine_poses);
  f(kBeyondPaper, "ground_ransac_iterations", c.ground_ransac_iterations);
  f(kBeyondPaper, "hold_continuously_occupied", c.hold_continuously_occupied);
  f(kBeyondPaper, "ceiling_min_height_m", c.ceiling_min_height_m);
  f(kBeyondPaper, "ceiling_min_azimuth_deg", c.ceiling_min_azimuth_deg);
  f(kBeyondPaper, "surface_border_needs_candidate", c.surface_border_needs_candidate);
  f(kBeyondPaper, "ground_growth_keeps_to_plane", c.ground_growth_keeps_to_plane);
  f(kBeyondPaper, "validation_skips_ground_blocked", c.validation_skips_ground_blocked);
  f(kBeyondPaper, "free_space_hits_per_free", c.free_space_hits_per_free);
  f(kBeyondPaper, "tracks", c.tracks);
  f(kBeyondPaper, "track_window_scans", c.track_window_scans);
  f(kBeyondPaper, "track_motion_window_scans", c.track_motion_window_scans);
  f(kBeyondPaper, "track_min_displacement_m", c.track_min_displacement_m);
  f(kBeyondPaper, "track_min_validated_scans", c.track_min_validated_scans);
  f(kBeyondPaper, "track_rest_is_static", c.track_rest_is_static);
  f(kExecution, "threads", c.threads);
}

nlohmann::json yamlToJson(const YAML::Node& node) {
  if (node.IsMap()) {
    nlohmann::json j = nlohmann::json::object();
    for (const auto& kv : node) j[kv.first.as<std::string>()] = yamlToJson(kv.second);
    return j;
  }
  if (node.IsScalar()) {
    const std::string s = node.as<std::string>();
    if (s == "true" || s == "false") return s == "true";
    try {
      std::size_t used = 0;
      const double d = std::stod(s, &used);
      if (used == s.size()) {
        if (s.find_first_of(".eE") == std::string::npos) return static_cast<long long>(d);
        return d;
      }
    } catch (...) {
    }
    return s;
  }
  return nullptr;
}

}  // namespace

LabelerConfig LabelerConfig::naiveBaseline() {
  LabelerConfig c;
  c.two_passes = false;
  c.block_discontinuities = false;
  c.block_neighbours = false;
  return c;
}

nlohmann::json LabelerConfig::toJson() const {
  nlohmann::json j;
  LabelerConfig copy = *this;
  forEachField(copy,
               [&](const char* group, const char* name, auto& value) { j[group][name] = value; });
  return j;
}

nlohmann::json LabelerConfig::toFlatJson() const {
  nlohmann::json j;
  LabelerConfig copy = *this;
  forEachField(copy, [&](const char*, const char* name, auto& value) { j[name] = value; });
  return j;
}

LabelerConfig LabelerConfig::fromJson(const nlohmann::json& grouped_or_flat,
                                      const std::string& source) {
  if (!grouped_or_flat.is_object())
    failInFile(source, "labeler config must be a map of parameters");
  nlohmann::json j = nlohmann::json::object();
  for (const auto& [key, value] : grouped_or_flat.items()) {
    const bool group = key == kPaper || key == kBeyondPaper || key == kExecution;
    if (group && !value.is_object())
      failInFile(source, "'" + key + "' must be a map of parameters");
    if (!group) {
      j[key] = value;
      continue;
    }
    for (const auto& [name, v] : value.items()) j[name] = v;
  }
  LabelerConfig c;
  std::map<std::string, bool> known;
  forEachField(c, [&](const char*, const char* name, auto& value) {
    known[name] = true;
    if (!j.contains(name)) return;
    try {
      value = j.at(name).get<std::decay_t<decltype(value)>>();
    } catch (const nlohmann::json::exception&) {
      failInFile(source, std::string("parameter '") + name + "' has the wrong type");
    }
  });
  for (const auto& [key, unused] : j.items())
    if (!known.count(key)) failInFile(source, "unknown parameter '" + key + "'");
  c.validate(source);
  return c;
}

LabelerConfig LabelerConfig::fromFile(const std::string& path) {
  YAML::Node root;
  try {
    root = YAML::LoadFile(path);
  } catch (const YAML::BadFile&) {
    failInFile(path, "cannot open labeler config");
  } catch (const YAML::Exception& e) {
    failInFile(path, std::string("invalid YAML/JSON: ") + e.what());
  }
  // A config saved with a result holds the parameters under "labeler".
  if (root.IsMap() && root["labeler"]) root = root["labeler"];
  return fromJson(yamlToJson(root), path);
}

void LabelerConfig::validate(const std::string& source) const {
  auto require = [&](bool ok, const char* what) {
    if (!ok) failInFile(source, what);
  };
  require(voxel_size_m >= 0.05 && voxel_size_m <= 2.0, "voxel_size_m must be in [0.05, 2]");
  require(min_range_m >= 0.0 && (max_range_m == 0.0 || max_range_m > min_range_m),
          "need 0 <= min_range_m < max_range_m (or max_range_m 0: chosen for the sensor)");
  require(max_range_m <= 300.0, "max_range_m must be <= 300");
  require(candidate_window_scans >= 0 && candidate_window_scans <= 100,
          "candidate_window_scans in [0, 100]");
  require(ground_candidate_max_angle_deg > 0 && ground_candidate_max_angle_deg < 90,
          "ground angle in (0, 90)");
  require(ground_ransac_threshold_m > 0, "ground_ransac_threshold_m must be positive");
  require(ground_ransac_iterations >= 1 && ground_ransac_iterations <= 100000,
          "ground_ransac_iterations in [1, 1e5]");
  require(ground_max_slope_deg > 0 && ground_max_slope_deg < 90, "ground_max_slope_deg in (0, 90)");
  require(ceiling_min_height_m >= 0 && ceiling_min_height_m <= 100,
          "ceiling_min_height_m in [0, 100]");
  require(ceiling_min_azimuth_deg >= 0 && ceiling_min_azimuth_deg <= 360,
          "ceiling_min_azimuth_deg in [0, 360]");
  require(candidate_cluster_radius_m > 0, "candidate_cluster_radius_m must be positive");
  require(min_seed_cluster_diameter_m >= 0, "min_seed_cluster_diameter_m must be >= 0");
  require(segmentation_angle_deg > 0 && segmentation_angle_deg < 90,
          "segmentation_angle_deg in (0, 90)");
  require(min_candidate_ratio >= 0 && min_candidate_ratio <= 1, "min_candidate_ratio in [0, 1]");
  require(min_cluster_points >= 1, "min_cluster_points must be >= 1");
  require(threads >= 0 && threads <= 256, "threads in [0, 256]");
  require(free_space_hits_per_free >= 0 && free_space_hits_per_free <= 100,
          "free_space_hits_per_free in [0, 100] (0: off)");
  require(track_window_scans >= 1 && track_window_scans <= 100, "track_window_scans in [1, 100]");
  require(track_motion_window_scans >= 0 && track_motion_window_scans <= track_window_scans,
          "track_motion_window_scans in [0, track_window_scans]");
  require(track_min_displacement_m >= 0, "track_min_displacement_m must be >= 0");
  require(track_min_validated_scans >= 1, "track_min_validated_scans must be >= 1");
  require(registration::isRefinementMode(refine_poses),
          "refine_poses must be auto, always or never");
}

segmentation::GroundParams LabelerConfig::groundParams(std::uint64_t scan_seed) const {
  segmentation::GroundParams p;
  p.candidate_max_angle_deg = ground_candidate_max_angle_deg;
  p.ransac_threshold_m = ground_ransac_threshold_m;
  p.ransac_iterations = ground_ransac_iterations;
  p.max_slope_deg = ground_max_slope_deg;
  p.ceiling_min_height_m = ceiling_min_height_m;
  p.ceiling_min_azimuth_deg = ceiling_min_azimuth_deg;
  p.seed = scan_seed;
  p.growth_keeps_to_plane = ground_growth_keeps_to_plane;
  return p;
}

}  // namespace dynalabel::occupancy
