#include "core/pipeline/track_edit.hpp"

#include <map>

#include <nlohmann/json.hpp>

#include "core/tracking/track_json.hpp"

namespace dynalabel::pipeline {

std::optional<std::int64_t> trackSource(store::Project& project, std::int64_t set) {
  for (std::optional<std::int64_t> s = set; s; s = project.labelSet(*s).parent_id)
    if (project.loadTracks(*s)) return s;
  return std::nullopt;
}

std::vector<tracking::Track> loadTracks(store::Project& project, std::int64_t set) {
  const auto text = project.loadTracks(set);
  if (!text) return {};
  return tracking::tracksFromJson(nlohmann::json::parse(*text),
                                  project.path() + ": tracks of set " + std::to_string(set));
}

std::optional<std::uint32_t> trackOfPoints(store::Project& project, std::int64_t tracks_set,
                                           std::size_t scan,
                                           const std::vector<std::uint32_t>& points) {
  const auto ids = project.loadTrackPoints(tracks_set, scan);
  if (!ids) return std::nullopt;
  std::map<std::int32_t, std::size_t> votes;
  for (const std::uint32_t i : points)
    if (i < ids->size() && (*ids)[i] >= 0) ++votes[(*ids)[i]];
  std::optional<std::uint32_t> best;
  std::size_t most = 0;
  for (const auto& [track, n] : votes)
    if (n > most) {
      most = n;
      best = static_cast<std::uint32_t>(track);
    }
  return best;
}

std::vector<store::ScanEdit> editAlongTrack(store::Project& project, std::int64_t tracks_set,
                                            std::int64_t labels_set, std::uint32_t track,
                                            const std::vector<std::size_t>& steps_scans,
                                            Label label) {
  std::vector<store::ScanEdit> edits;
  for (const std::size_t scan : steps_scans) {
    const auto ids = project.loadTrackPoints(tracks_set, scan);
    const auto labels = project.loadLabels(labels_set, scan);
    if (!ids || !labels) continue;
    store::ScanEdit edit{scan, {}, {label}};
    for (std::size_t i = 0; i < ids->size() && i < labels->size(); ++i)
      if ((*ids)[i] == static_cast<std::int32_t>(track) && (*labels)[i] != label)
        edit.indices.push_back(static_cast<std::uint32_t>(i));
    if (!edit.indices.empty()) edits.push_back(std::move(edit));
  }
  return edits;
}

}  // namespace dynalabel::pipeline
