#include "core/store/project.hpp"

#include "core/common/error.hpp"

namespace dynalabel::store {
namespace {

constexpr const char* kInsertMetric =
    "INSERT INTO metrics(pred_set, truth_set, scan, iou, precision, recall, tp, fp, fn, protocol) "
    "VALUES (?,?,?,?,?,?,?,?,?,?)";

/// One row of `metrics` through a prepared kInsertMetric (scan nullopt: the pooled summary).
void insertMetric(Statement& q, std::int64_t pred_set, std::int64_t truth_set,
                  std::optional<std::int64_t> scan, const evaluation::Confusion& c,
                  const std::string& protocol_json) {
  q.bind(1, pred_set).bind(2, truth_set).bind(3, scan).bind(4, c.iou());
  q.bind(5, c.precision()).bind(6, c.recall());
  q.bind(7, static_cast<std::int64_t>(c.tp))
      .bind(8, static_cast<std::int64_t>(c.fp))
      .bind(9, static_cast<std::int64_t>(c.fn));
  q.bind(10, protocol_json).run();
  q.reset();
}

constexpr const char* kInsertBand =
    "INSERT INTO metric_bands(pred_set, truth_set, scan, from_m, to_m, tp, fp, fn, tn) "
    "VALUES (?,?,?,?,?,?,?,?,?)";

/// The rows of `metric_bands` of one scan through a prepared kInsertBand.
void insertBands(Statement& q, std::int64_t pred_set, std::int64_t truth_set,
                 const evaluation::ScanMetrics& s) {
  for (const auto& [band, c] : s.by_range) {
    q.bind(1, pred_set).bind(2, truth_set).bind(3, static_cast<std::int64_t>(s.scan));
    q.bind(4, band.from_m).bind(5, band.to_m);
    q.bind(6, static_cast<std::int64_t>(c.tp))
        .bind(7, static_cast<std::int64_t>(c.fp))
        .bind(8, static_cast<std::int64_t>(c.fn))
        .bind(9, static_cast<std::int64_t>(c.tn))
        .run();
    q.reset();
  }
}

}  // namespace

void Project::setReview(std::int64_t sequence_id, std::size_t scan, ReviewStatus status,
                        const std::string& reviewer, const std::string& comment) {
  Transaction t(db_);
  Statement q(
      db_,
      "INSERT INTO reviews(sequence_id, scan, status, reviewer, comment) VALUES (?1, ?2, ?3, ?4, "
      "?5) "
      "ON CONFLICT(sequence_id, scan) DO UPDATE SET status = ?3, reviewer = ?4, comment = ?5, "
      "time = strftime('%Y-%m-%dT%H:%M:%fZ', 'now')");
  q.bind(1, sequence_id)
      .bind(2, scan)
      .bind(3, toString(status))
      .bind(4, reviewer)
      .bind(5, comment)
      .run();
  t.commit();
}

ReviewRecord Project::review(std::int64_t sequence_id, std::size_t scan) {
  Statement q(db_,
              "SELECT scan, status, reviewer, comment, time FROM reviews WHERE sequence_id = ? AND "
              "scan = ?");
  q.bind(1, sequence_id).bind(2, scan);
  if (!q.step()) return {scan, ReviewStatus::Todo, "", "", ""};
  return {static_cast<std::size_t>(q.int64(0)), parseReviewStatus(q.text(1)), q.text(2), q.text(3),
          q.text(4)};
}

std::vector<ReviewRecord> Project::reviews(std::int64_t sequence_id) {
  std::vector<ReviewRecord> out;
  Statement q(db_,
              "SELECT scan, status, reviewer, comment, time FROM reviews WHERE sequence_id = ? "
              "ORDER BY scan");
  q.bind(1, sequence_id);
  while (q.step())
    out.push_back({static_cast<std::size_t>(q.int64(0)), parseReviewStatus(q.text(1)), q.text(2),
                   q.text(3), q.text(4)});
  return out;
}

void Project::storeMetrics(std::int64_t pred_set, std::int64_t truth_set,
                           const evaluation::SequenceMetrics& m, const std::string& protocol_json) {
  requireSet(pred_set);
  requireSet(truth_set);
  Transaction t(db_);
  for (const char* table : {"metrics", "metric_bands"}) {
    Statement clear(db_,
                    std::string("DELETE FROM ") + table + " WHERE pred_set = ? AND truth_set = ?");
    clear.bind(1, pred_set).bind(2, truth_set).run();
  }
  Statement q(db_, kInsertMetric);
  Statement bands(db_, kInsertBand);
  for (const auto& s : m.scans) {
    insertMetric(q, pred_set, truth_set, static_cast<std::int64_t>(s.scan), s.confusion,
                 protocol_json);
    insertBands(bands, pred_set, truth_set, s);
  }
  insertMetric(q, pred_set, truth_set, std::nullopt, m.pooled, protocol_json);
  t.commit();
}

std::vector<evaluation::RangeBandConfusion> Project::pooledByRange(std::int64_t pred_set,
                                                                   std::int64_t truth_set) {
  std::vector<evaluation::RangeBandConfusion> out;
  // Metrics stored before schema 4 have none; once a few of their scans are recounted after an
  // edit, those scans alone would not stand for the set.
  Statement covered(db_,
                    "SELECT (SELECT COUNT(*) FROM metrics WHERE pred_set = ?1 AND truth_set = ?2 "
                    "AND scan IS NOT NULL), (SELECT COUNT(DISTINCT scan) FROM metric_bands WHERE "
                    "pred_set = ?1 AND truth_set = ?2)");
  covered.bind(1, pred_set).bind(2, truth_set);
  if (!covered.step() || covered.int64(0) != covered.int64(1)) return out;
  Statement q(db_,
              "SELECT from_m, MAX(to_m), SUM(tp), SUM(fp), SUM(fn), SUM(tn) FROM metric_bands "
              "WHERE pred_set = ? AND truth_set = ? GROUP BY from_m ORDER BY from_m");
  q.bind(1, pred_set).bind(2, truth_set);
  while (q.step()) {
    evaluation::RangeBandConfusion b;
    b.band = {q.real(0), q.real(1)};
    b.confusion.tp = static_cast<std::uint64_t>(q.int64(2));
    b.confusion.fp = static_cast<std::uint64_t>(q.int64(3));
    b.confusion.fn = static_cast<std::uint64_t>(q.int64(4));
    b.confusion.tn = static_cast<std::uint64_t>(q.int64(5));
    out.push_back(b);
  }
  return out;
}

std::vector<MetricRecord> Project::metrics(std::int64_t pred_set, std::int64_t truth_set) {
  std::vector<MetricRecord> out;
  Statement q(db_,
              "SELECT scan, iou, precision, recall, tp, fp, fn, protocol, time FROM metrics "
              "WHERE pred_set = ? AND truth_set = ? ORDER BY scan IS NULL, scan");
  q.bind(1, pred_set).bind(2, truth_set);
  while (q.step()) {
    MetricRecord r;
    if (!q.isNull(0)) r.scan = static_cast<std::size_t>(q.int64(0));
    r.iou = q.real(1);
    r.precision = q.real(2);
    r.recall = q.real(3);
    r.tp = static_cast<std::uint64_t>(q.int64(4));
    r.fp = static_cast<std::uint64_t>(q.int64(5));
    r.fn = static_cast<std::uint64_t>(q.int64(6));
    r.protocol = q.text(7);
    r.time = q.text(8);
    out.push_back(r);
  }
  return out;
}

std::vector<std::int64_t> Project::metricTruthSets(std::int64_t pred_set) {
  std::vector<std::int64_t> out;
  Statement q(db_, "SELECT DISTINCT truth_set FROM metrics WHERE pred_set = ? ORDER BY truth_set");
  q.bind(1, pred_set);
  while (q.step()) out.push_back(q.int64(0));
  return out;
}

std::optional<std::string> Project::metricProtocol(std::int64_t pred_set, std::int64_t truth_set) {
  Statement q(db_, "SELECT protocol FROM metrics WHERE pred_set = ? AND truth_set = ? LIMIT 1");
  q.bind(1, pred_set).bind(2, truth_set);
  if (!q.step()) return std::nullopt;
  return q.text(0);
}

void Project::updateScanMetrics(std::int64_t pred_set, std::int64_t truth_set,
                                const std::vector<evaluation::ScanMetrics>& scans) {
  const std::string protocol = metricProtocol(pred_set, truth_set).value_or("{}");
  Transaction t(db_);
  Statement clear(db_, "DELETE FROM metrics WHERE pred_set = ? AND truth_set = ? AND scan = ?");
  Statement clear_bands(
      db_, "DELETE FROM metric_bands WHERE pred_set = ? AND truth_set = ? AND scan = ?");
  Statement insert(db_, kInsertMetric);
  Statement insert_bands(db_, kInsertBand);
  for (const auto& s : scans) {
    for (Statement* c : {&clear, &clear_bands}) {
      c->bind(1, pred_set).bind(2, truth_set).bind(3, s.scan).run();
      c->reset();
    }
    insertMetric(insert, pred_set, truth_set, static_cast<std::int64_t>(s.scan), s.confusion,
                 protocol);
    insertBands(insert_bands, pred_set, truth_set, s);
  }
  // The pooled summary is the sum of every scan's counts.
  Statement sum(db_,
                "SELECT COALESCE(SUM(tp), 0), COALESCE(SUM(fp), 0), COALESCE(SUM(fn), 0) FROM "
                "metrics WHERE pred_set = ? AND truth_set = ? AND scan IS NOT NULL");
  sum.bind(1, pred_set).bind(2, truth_set);
  evaluation::Confusion pooled;
  if (sum.step()) {
    pooled.tp = static_cast<std::uint64_t>(sum.int64(0));
    pooled.fp = static_cast<std::uint64_t>(sum.int64(1));
    pooled.fn = static_cast<std::uint64_t>(sum.int64(2));
  }
  Statement clear_pooled(
      db_, "DELETE FROM metrics WHERE pred_set = ? AND truth_set = ? AND scan IS NULL");
  clear_pooled.bind(1, pred_set).bind(2, truth_set).run();
  insertMetric(insert, pred_set, truth_set, std::nullopt, pooled, protocol);
  t.commit();
}

}  // namespace dynalabel::store
