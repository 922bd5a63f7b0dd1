#include "core/pipeline/dataset_export.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <map>
#include <set>

#include <unistd.h>
#include <nlohmann/json.hpp>

#include "core/common/error.hpp"
#include "core/common/file_util.hpp"
#include "core/io/doals_indices.hpp"
#include "core/io/kitti_files.hpp"
#include "core/io/pcd.hpp"
#include "core/io/semantic_kitti.hpp"
#include "core/io/trajectory_io.hpp"
#include "core/scan/sequence.hpp"
#include "core/store/project.hpp"

namespace dynalabel::pipeline {
namespace fs = std::filesystem;
using nlohmann::json;

namespace {

std::int64_t chooseSet(store::Project& project, std::int64_t sequence_id,
                       const ExportOptions& options) {
  if (options.label_set) return *options.label_set;
  std::optional<std::int64_t> manual, automatic;
  for (const auto& s : project.labelSets(sequence_id)) {
    if (s.kind == store::LabelSetKind::Manual) manual = s.id;
    if (s.kind == store::LabelSetKind::Auto) automatic = s.id;
  }
  if (manual) return *manual;
  if (automatic) return *automatic;
  fail("sequence " + std::to_string(sequence_id) +
       " has no manual or auto label set; choose one with --set");
}

json provenance(store::Project& project, std::int64_t set) {
  json chain = json::array();
  std::optional<std::int64_t> current = set;
  while (current) {
    const auto s = project.labelSet(*current);
    json params = json::parse(s.params, nullptr, false);
    chain.push_back({{"id", s.id},
                     {"kind", store::toString(s.kind)},
                     {"name", s.name},
                     {"author", s.author},
                     {"created_at", s.created_at},
                     {"params", params.is_discarded() ? json(s.params) : params}});
    current = s.parent_id;
  }
  return chain;
}

/// Labels to export: cleared outside the range interval.
Labels curated(const Scan& scan, Labels labels, const ExportOptions& o) {
  const double lo2 = o.min_range_m * o.min_range_m;
  for (std::size_t i = 0; i < labels.size(); ++i) {
    const double r2 = scan.xyz[i].squaredNorm();
    if (r2 < lo2 || std::sqrt(r2) > o.max_range_m) labels[i] = label::make(label::kUnlabeled);
  }
  return labels;
}

/// Only points with a return: the SemanticKITTI and PCD layouts have no empty slots.
void keepReturns(Scan& scan, Labels& labels) {
  std::size_t k = 0;
  for (std::size_t i = 0; i < scan.size(); ++i) {
    if (!scan.hasReturn(i)) continue;
    scan.xyz[k] = scan.xyz[i];
    scan.intensity[k] = scan.intensity[i];
    scan.time[k] = scan.time[i];
    scan.ring[k] = scan.ring[i];
    scan.column[k] = scan.column[i];
    labels[k] = labels[i];
    ++k;
  }
  scan.resize(k);
  labels.resize(k);
}

json splitsFor(Split split,
               const std::vector<std::pair<std::string, std::string>>& outputs_and_locations) {
  json folds = json::array();
  if (split == Split::LeaveOneLocationOut) {
    std::set<std::string> locations;
    for (const auto& [out, loc] : outputs_and_locations) locations.insert(loc);
    for (const auto& test_location : locations) {
      json train = json::array(), test = json::array();
      for (const auto& [out, loc] : outputs_and_locations)
        (loc == test_location ? test : train).push_back(out);
      folds.push_back(
          {{"name", "test-" + (test_location.empty() ? std::string("unnamed") : test_location)},
           {"test_location", test_location},
           {"train", train},
           {"test", test}});
    }
  } else if (split == Split::Sequence) {
    for (const auto& [test_out, unused] : outputs_and_locations) {
      json train = json::array();
      for (const auto& [out, loc] : outputs_and_locations)
        if (out != test_out) train.push_back(out);
      folds.push_back({{"name", "test-" + fs::path(test_out).filename().string()},
                       {"train", train},
                       {"test", {test_out}}});
    }
  }
  return folds;
}

}  // namespace

Format parseFormat(const std::string& name) {
  if (name == "semantickitti" || name == "semantic-kitti") return Format::SemanticKitti;
  if (name == "doals") return Format::Doals;
  if (name == "pcd") return Format::Pcd;
  fail("unknown export format '" + name + "' (expected semantickitti, doals or pcd)");
}

Split parseSplit(const std::string& name) {
  if (name == "none" || name.empty()) return Split::None;
  if (name == "leave-one-location-out") return Split::LeaveOneLocationOut;
  if (name == "sequence") return Split::Sequence;
  fail("unknown split '" + name + "' (expected leave-one-location-out or sequence)");
}

std::string toString(Format f) {
  return f == Format::SemanticKitti ? "semantickitti" : f == Format::Doals ? "doals" : "pcd";
}

std::string toString(Split s) {
  return s == Split::None                  ? "none"
         : s == Split::LeaveOneLocationOut ? "leave-one-location-out"
                                           : "sequence";
}

ExportSummary exportDataset(store::Project& project, const ExportOptions& o,
                            const jobs::JobContext& context) {
  const fs::path out(o.out_dir);
  if (fs::exists(out) && !fs::is_directory(out))
    failInFile(o.out_dir, "exists and is not a folder");
  if (fs::exists(out) && !fs::is_empty(out) && !o.force)
    failInFile(o.out_dir, "folder is not empty (use --force to replace it)");
  const fs::path partial = out.string() + ".partial-" + std::to_string(::getpid());
  fs::remove_all(partial);
  fs::create_directories(partial);
  struct Cleanup {
    fs::path p;
    bool keep = false;
    ~Cleanup() {
      std::error_code ec;
      if (!keep) fs::remove_all(p, ec);
    }
  } cleanup{partial};

  ExportSummary summary;
  json manifest = {
      {"format", toString(o.format)},
      {"writer", "dynalabel"},
      {"options",
       {{"only_accepted", o.only_accepted},
        {"split", toString(o.split)},
        {"min_range_m", o.min_range_m},
        {"max_range_m", std::isfinite(o.max_range_m) ? json(o.max_range_m) : json(nullptr)}}},
      {"unlabeled",
       "label 0 marks points nobody labelled: no return, or outside the automatic labeller's "
       "range (min_range_m and max_range_m in each label set's params). They are neither "
       "static nor moving; leave them out of training and evaluation."},
      {"sequences", json::array()}};
  std::vector<std::pair<std::string, std::string>> outputs;
  const auto sequences = project.sequences();
  std::size_t ordinal = 0;
  for (const auto& record : sequences) {
    if (o.label_set && project.labelSet(*o.label_set).sequence_id != record.id) continue;
    const std::int64_t set = chooseSet(project, record.id, o);
    const auto source = openSequence(record.path);
    if (source->size() != record.scans)
      failInFile(record.path, "has " + std::to_string(source->size()) +
                                  " scans, the project recorded " + std::to_string(record.scans) +
                                  ": the data changed since import");
    char name[16];
    std::snprintf(name, sizeof(name), "%02zu", ordinal++);
    const std::string rel =
        o.format == Format::SemanticKitti ? std::string("sequences/") + name : std::string(name);
    const fs::path dir = partial / rel;
    fs::create_directories(dir);
    std::unique_ptr<io::SemanticKittiWriter> kitti;
    if (o.format == Format::SemanticKitti)
      kitti = std::make_unique<io::SemanticKittiWriter>(
          dir, record.sensor, io::SemanticKittiWriter::Options{true, true});
    io::DoalsIndices indices;
    std::vector<StampedPose> poses;
    json scans = json::array();
    std::size_t k = 0;
    for (std::size_t i = 0; i < source->size(); ++i) {
      context.throwIfCancelled();
      const auto review = project.review(record.id, i);
      if (o.only_accepted && review.status != store::ReviewStatus::Accepted) continue;
      auto labels = project.loadLabels(set, i);
      if (!labels) continue;  // scans the set does not cover
      Scan scan = source->readScan(i);
      if (labels->size() != scan.size())
        failInFile(record.path, "scan " + std::to_string(i) + " has " +
                                    std::to_string(scan.size()) + " points, its stored labels " +
                                    std::to_string(labels->size()));
      Labels out_labels = curated(scan, std::move(*labels), o);
      std::size_t unlabeled = 0;  // returns only: points without one are dropped or empty
      for (std::size_t p = 0; p < scan.size(); ++p)
        unlabeled += scan.hasReturn(p) && label::classOf(out_labels[p]) == label::kUnlabeled;
      if (o.format == Format::Doals) {
        indices[scan.stamp_ns] = io::indicesFromLabels(out_labels);
      } else {
        keepReturns(scan, out_labels);
        if (kitti) {
          kitti->writeScan(k, scan, &out_labels);
        } else {
          const auto pcd = io::encodePcd(scan, &out_labels, io::PcdEncoding::Binary);
          writeFileAtomically(dir / (io::SemanticKittiWriter::scanName(k) + ".pcd"), pcd.data(),
                              pcd.size());
        }
      }
      poses.push_back({scan.stamp_ns, scan.pose});
      scans.push_back({{"output", k},
                       {"source", i},
                       {"stamp_ns", scan.stamp_ns},
                       {"points", scan.size()},
                       {"unlabeled_points", unlabeled},
                       {"review", store::toString(review.status)},
                       {"reviewer", review.reviewer},
                       {"comment", review.comment}});
      ++k;
    }
    if (kitti) kitti->finish();
    if (o.format == Format::Doals) {
      writeFileAtomically(dir / "indices.csv", io::formatDoalsIndices(indices));
      io::writeTrajectory((dir / "poses.tum").string(), Trajectory(poses),
                          io::TrajectoryFormat::Tum);
    } else if (o.format == Format::Pcd) {
      io::writeTrajectory((dir / "poses.txt").string(), Trajectory(poses),
                          io::TrajectoryFormat::Kitti);
      std::vector<double> times;
      for (const auto& p : poses) times.push_back(static_cast<double>(p.stamp_ns) * 1e-9);
      writeFileAtomically(dir / "times.txt", io::formatTimes(times));
      writeFileAtomically(dir / "dynalabel.json", json({{"sensor", record.sensor}}).dump(2) + "\n");
    }
    manifest["sequences"].push_back({{"output", rel},
                                     {"source", record.path},
                                     {"source_format", record.format},
                                     {"source_checksum", record.checksum},
                                     {"location", record.location},
                                     {"sensor", record.sensor},
                                     {"label_set", provenance(project, set)},
                                     {"scans", scans}});
    outputs.push_back({rel, record.location});
    summary.scans += k;
    ++summary.sequences;
    context.report("export", summary.sequences, sequences.size());
  }
  if (summary.sequences == 0) fail("nothing to export: the project has no matching sequences");
  manifest["splits"] = splitsFor(o.split, outputs);
  writeFileAtomically(partial / "manifest.json", manifest.dump(2) + "\n");
  // Into place: the old folder goes only once the new one is complete.
  if (fs::exists(out)) fs::remove_all(out);
  fs::rename(partial, out);
  cleanup.keep = true;
  summary.manifest = (out / "manifest.json").string();
  return summary;
}

}  // namespace dynalabel::pipeline
