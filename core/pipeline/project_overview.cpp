#include "core/pipeline/project_overview.hpp"

#include <algorithm>
#include <cstdio>
#include <map>
#include <sstream>

#include "core/store/project.hpp"

namespace dynalabel::pipeline {
namespace {

std::string number(const std::optional<double>& v) {
  if (!v) return "";
  char buffer[32];
  std::snprintf(buffer, sizeof buffer, "%.3f", *v);
  return buffer;
}

std::string scanList(const std::vector<std::size_t>& scans, std::size_t most, const char* sep) {
  std::string out;
  for (std::size_t k = 0; k < scans.size() && k < most; ++k)
    out += (k ? sep : "") + std::to_string(scans[k]);
  if (scans.size() > most) out += std::string(sep) + "...";
  return out;
}

/// CSV needs quotes around fields with commas or quotes.
std::string csvField(const std::string& s) {
  if (s.find_first_of(",\"\n") == std::string::npos) return s;
  std::string out = "\"";
  for (const char c : s) out += c == '"' ? std::string("\"\"") : std::string(1, c);
  return out + "\"";
}

/// Markdown tables break on '|'.
std::string markdownCell(const std::string& s) {
  std::string out;
  for (const char c : s) out += c == '|' ? std::string("\\|") : std::string(1, c);
  return out;
}

std::string metres(double m) {
  char buffer[32];
  std::snprintf(buffer, sizeof buffer, "%g", m);
  return buffer;
}

}  // namespace

std::string recallByRange(const std::vector<evaluation::RangeBandConfusion>& bands,
                          const char* sep) {
  std::string out;
  for (const auto& [band, counts] : bands) {
    if (!out.empty()) out += sep;
    out += metres(band.from_m) + "-" + metres(band.to_m) + " m " + number(counts.recall());
  }
  return out;
}

std::vector<OverviewRow> projectOverview(store::Project& project) {
  std::vector<OverviewRow> rows;
  for (const auto& sequence : project.sequences()) {
    const auto sets = project.labelSets(sequence.id);
    std::map<std::size_t, store::ReviewStatus> reviews;
    for (const auto& r : project.reviews(sequence.id)) reviews[r.scan] = r.status;
    for (const auto& set : sets) {
      if (set.kind == store::LabelSetKind::GroundTruth) continue;
      OverviewRow row;
      row.sequence_id = sequence.id;
      row.sequence = sequence.location.empty() ? sequence.path : sequence.location;
      row.scans = sequence.scans;
      row.set_id = set.id;
      row.set_name = set.name;
      row.set_kind = store::toString(set.kind);
      // Against the sequence's first ground truth the set has metrics for.
      for (const auto& truth : sets) {
        if (truth.kind != store::LabelSetKind::GroundTruth) continue;
        const auto metrics = project.metrics(set.id, truth.id);
        if (metrics.empty()) continue;
        row.truth_set_id = truth.id;
        double sum = 0.0;
        for (const auto& m : metrics) {
          if (!m.scan) {
            row.pooled_iou = m.iou;
            row.pooled_precision = m.precision;
            row.pooled_recall = m.recall;
            continue;
          }
          row.iou_per_scan.emplace_back(*m.scan, m.iou);
          sum += m.iou;
        }
        if (!row.iou_per_scan.empty())
          row.mean_iou = sum / static_cast<double>(row.iou_per_scan.size());
        row.pooled_by_range = project.pooledByRange(set.id, truth.id);
        break;
      }
      for (std::size_t i = 0; i < sequence.scans; ++i) {
        const auto r = reviews.find(i);
        const auto status = r == reviews.end() ? store::ReviewStatus::Todo : r->second;
        row.accepted += status == store::ReviewStatus::Accepted ? 1 : 0;
        row.rejected += status == store::ReviewStatus::Rejected ? 1 : 0;
        row.in_review += status == store::ReviewStatus::InReview ? 1 : 0;
        row.to_do += status == store::ReviewStatus::Todo ? 1 : 0;
      }
      // Still to look at: not accepted, the worst first.
      std::vector<std::pair<double, std::size_t>> open;
      std::map<std::size_t, double> iou(row.iou_per_scan.begin(), row.iou_per_scan.end());
      for (std::size_t i = 0; i < sequence.scans; ++i) {
        const auto r = reviews.find(i);
        if (r != reviews.end() && r->second == store::ReviewStatus::Accepted) continue;
        const auto score = iou.find(i);
        if (!iou.empty() && score == iou.end()) continue;  // not evaluated: nothing to compare
        open.emplace_back(score == iou.end() ? 0.0 : score->second, i);
      }
      std::stable_sort(open.begin(), open.end(),
                       [](const auto& a, const auto& b) { return a.first < b.first; });
      for (const auto& [score, scan] : open) row.to_look_at.push_back(scan);
      rows.push_back(std::move(row));
    }
  }
  return rows;
}

std::string overviewMarkdown(const std::vector<OverviewRow>& rows, std::size_t scans_listed) {
  std::ostringstream out;
  out << "| sequence | scans | label set | kind | mean IoU | pooled IoU | precision | recall | "
         "recall by distance | accepted | rejected | in review | to do | to look at (worst "
         "first) |\n"
      << "|---|---:|---|---|---:|---:|---:|---:|---|---:|---:|---:|---:|---|\n";
  for (const auto& r : rows)
    out << "| " << markdownCell(r.sequence) << " | " << r.scans << " | "
        << markdownCell(std::to_string(r.set_id) + ": " + r.set_name) << " | " << r.set_kind
        << " | " << number(r.mean_iou) << " | " << number(r.pooled_iou) << " | "
        << number(r.pooled_precision) << " | " << number(r.pooled_recall) << " | "
        << recallByRange(r.pooled_by_range, ", ") << " | " << r.accepted << " | " << r.rejected
        << " | " << r.in_review << " | " << r.to_do << " | "
        << scanList(r.to_look_at, scans_listed, ", ") << " |\n";
  return out.str();
}

std::string overviewCsv(const std::vector<OverviewRow>& rows) {
  std::ostringstream out;
  out << "sequence_id,sequence,scans,set_id,set_name,kind,truth_set_id,mean_iou,pooled_iou,"
         "pooled_precision,pooled_recall,accepted,rejected,in_review,to_do,to_look_at,"
         "recall_by_range\n";
  for (const auto& r : rows)
    out << r.sequence_id << ',' << csvField(r.sequence) << ',' << r.scans << ',' << r.set_id << ','
        << csvField(r.set_name) << ',' << r.set_kind << ',' << r.truth_set_id << ','
        << number(r.mean_iou) << ',' << number(r.pooled_iou) << ',' << number(r.pooled_precision)
        << ',' << number(r.pooled_recall) << ',' << r.accepted << ',' << r.rejected << ','
        << r.in_review << ',' << r.to_do << ','
        << csvField(scanList(r.to_look_at, r.to_look_at.size(), " ")) << ','
        << csvField(recallByRange(r.pooled_by_range, "; ")) << '\n';
  return out.str();
}

}  // namespace dynalabel::pipeline
