#pragma once
// Tracks as JSON, as the labeller writes them beside its labels (tracks.json) and the project
// stores them: one entry per track, one step per scan, centroids in the world frame.
#include <vector>

#include <Eigen/Core>
#include <nlohmann/json_fwd.hpp>

#include "core/tracking/tracker.hpp"

namespace dynalabel::tracking {

/// `offset` is added to the centroids (the labeller's grid frame is the world minus an offset).
nlohmann::json toJson(const std::vector<Track>& tracks, const Eigen::Vector3d& offset);
/// Throws Error naming `source` when the JSON is not a list of tracks.
std::vector<Track> tracksFromJson(const nlohmann::json& j, const std::string& source);

}  // namespace dynalabel::tracking
