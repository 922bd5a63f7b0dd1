#include "core/pipeline/labeller_doubt.hpp"

#include <cmath>
#include <map>

#include <nlohmann/json.hpp>

#include "core/occupancy/labeler_config.hpp"
#include "core/pipeline/track_edit.hpp"
#include "core/segmentation/point_flags.hpp"
#include "core/store/project.hpp"

namespace dynalabel::pipeline {
namespace {

/// The validation threshold the set was labelled with (its stored parameters), else the default.
double candidateThreshold(store::Project& project, std::int64_t set) {
  const auto params = nlohmann::json::parse(project.labelSet(set).params, nullptr, false);
  if (params.is_object() && params.contains("labeler")) {
    try {
      return occupancy::LabelerConfig::fromJson(params["labeler"], "label set parameters")
          .min_candidate_ratio;
    } catch (const std::exception&) {
      // Parameters of another version: the default threshold.
    }
  }
  return occupancy::LabelerConfig{}.min_candidate_ratio;
}

}  // namespace

std::vector<ScanDoubt> labellerDoubt(store::Project& project, std::int64_t auto_set,
                                     std::optional<std::int64_t> model_set) {
  const double threshold = candidateThreshold(project, auto_set);
  const auto tracks = loadTracks(project, auto_set);
  // Each track's moving call by scan.
  std::map<std::pair<std::uint32_t, std::size_t>, bool> moving;
  for (const auto& t : tracks)
    for (const auto& s : t.steps) moving[{t.id, s.scan}] = s.moving;
  const std::size_t scans = project.sequence(project.labelSet(auto_set).sequence_id).scans;
  std::vector<ScanDoubt> out;
  for (std::size_t scan = 0; scan < scans; ++scan) {
    const auto flags = project.loadFlags(auto_set, scan);
    if (!flags) continue;
    ScanDoubt d;
    d.scan = scan;
    if (const auto ids = project.loadTrackPoints(auto_set, scan)) {
      std::map<std::int32_t, std::pair<std::size_t, std::size_t>> share;  // candidates, points
      for (std::size_t i = 0; i < ids->size() && i < flags->size(); ++i) {
        if ((*ids)[i] < 0) continue;
        auto& [candidates, points] = share[(*ids)[i]];
        candidates += ((*flags)[i] & segmentation::flag::kCandidate) ? 1 : 0;
        ++points;
      }
      for (const auto& [track, counts] : share) {
        const double ratio = static_cast<double>(counts.first) / static_cast<double>(counts.second);
        if (std::abs(ratio - threshold) < kNearThreshold) ++d.near_threshold;
        const auto id = static_cast<std::uint32_t>(track);
        const auto here = moving.find({id, scan});
        const auto before = scan > 0 ? moving.find({id, scan - 1}) : moving.end();
        if (here != moving.end() && before != moving.end() && here->second != before->second)
          ++d.flipping;
      }
    }
    if (model_set) {
      const auto a = project.loadLabels(auto_set, scan), m = project.loadLabels(*model_set, scan);
      if (a && m && a->size() == m->size()) {
        std::size_t both = 0, differ = 0;
        for (std::size_t i = 0; i < a->size(); ++i) {
          if (label::classOf((*a)[i]) == label::kUnlabeled ||
              label::classOf((*m)[i]) == label::kUnlabeled)
            continue;
          ++both;
          differ += label::isMoving((*a)[i]) != label::isMoving((*m)[i]) ? 1 : 0;
        }
        if (both > 0)
          d.model_disagreement = static_cast<double>(differ) / static_cast<double>(both);
      }
    }
    out.push_back(d);
  }
  return out;
}

}  // namespace dynalabel::pipeline
