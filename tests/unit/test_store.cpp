// The project store on real SQLite files: label sets, copy-on-write, the journal, reviews,
// metrics, migration, bad files, concurrency.
#include <thread>

#include <gtest/gtest.h>
#include <sqlite3.h>

#include "core/common/error.hpp"
#include "core/scan/sequence.hpp"
#include "core/store/label_codec.hpp"
#include "core/store/project.hpp"
#include "core/store/schema.hpp"
#include "tests/support/test_support.hpp"

namespace dynalabel::store {
namespace {

/// A registered 3-scan sequence in a fresh project.
struct Fixture {
  test::TempDir tmp;
  std::unique_ptr<InMemorySequence> sequence;
  std::string project_path;
  Fixture() {
    std::vector<Scan> scans;
    for (std::size_t i = 0; i < 3; ++i) scans.push_back(test::makeTestScan(1000, i));
    sequence = std::make_unique<InMemorySequence>(SensorModel::os1_64(), std::move(scans));
    sequence->setPath((tmp / "seq").string());
    project_path = (tmp / "p.dlproj").string();
  }
  Labels labels(std::size_t scan) const {
    Labels l(1000, label::make(label::kStatic));
    for (std::size_t k = 0; k < 50; ++k) l[100 + k + scan] = label::make(label::kMoving, 3);
    return l;
  }
};

TEST(LabelCodec, RoundTripsAndCompressesTypicalScans) {
  Labels l(131072, label::make(9));
  for (std::size_t k = 0; k < 131072; k += 97)
    l[k] = label::make(251, static_cast<std::uint16_t>(k % 7));
  const auto blob = encodeLabels(l);
  EXPECT_EQ(decodeLabels(blob, "test"), l);
  EXPECT_LT(blob.size(), 131072u * 4u / 20u);
  std::vector<PointChange> changes{{1, 9, 251}, {5, 251, 9}};
  EXPECT_EQ(decodeChanges(encodeChanges(changes), "test"), changes);
  EXPECT_THROW(decodeLabels({1, 2, 3}, "x"), Error);
  auto damaged = blob;
  damaged[damaged.size() / 2] ^= 0xFF;
  EXPECT_THROW(decodeLabels(damaged, "x"), Error);
}

TEST(Project, StoresSequencesLabelSetsAndLabels) {
  Fixture f;
  Project p(f.project_path, Project::Mode::CreateOrOpen);
  EXPECT_EQ(p.schemaVersion(), kSchemaVersion);
  const auto seq = p.addSequence(*f.sequence, "hall");
  EXPECT_EQ(p.addSequence(*f.sequence, "hall"), seq);  // registered once
  const SequenceRecord r = p.sequence(seq);
  EXPECT_EQ(r.scans, 3u);
  EXPECT_EQ(r.location, "hall");
  EXPECT_EQ(r.checksum, fingerprint(*f.sequence));
  EXPECT_EQ(p.scanStamps(seq).size(), 3u);
  const auto gt = p.createLabelSet(seq, LabelSetKind::GroundTruth, "truth", "sim", R"({"seed":1})");
  for (std::size_t i = 0; i < 3; ++i) p.storeLabels(gt, i, f.labels(i));
  EXPECT_EQ(*p.loadLabels(gt, 1), f.labels(1));
  p.storeLabels(gt, 1, f.labels(2));
  EXPECT_EQ(p.labelRevision(gt, 1), 2u);
  EXPECT_EQ(p.labelSet(gt).params, R"({"seed":1})");
  const std::vector<std::uint8_t> flags{1, 0, 3, 32};
  p.storeFlags(gt, 0, flags);
  EXPECT_EQ(*p.loadFlags(gt, 0), flags);
  EXPECT_FALSE(p.loadFlags(gt, 1).has_value());
  EXPECT_EQ(p.labelSets(seq).size(), 1u);
}

TEST(Project, ManualSetsAreCopyOnWriteChildren) {
  Fixture f;
  Project p(f.project_path, Project::Mode::CreateOrOpen);
  const auto seq = p.addSequence(*f.sequence, "");
  const auto automatic = p.createLabelSet(seq, LabelSetKind::Auto, "auto", "labeler", "{}");
  for (std::size_t i = 0; i < 3; ++i) p.storeLabels(automatic, i, f.labels(i));
  const auto manual = p.createManualSet(automatic, "ann");
  EXPECT_EQ(*p.loadLabels(manual, 2), f.labels(2));  // read through to the parent
  EXPECT_TRUE(p.scansWithOwnLabels(manual).empty());
  EXPECT_THROW(p.applyEdit(automatic, 0, {1}, {label::make(251)}, "ann", "x"),
               Error);  // auto sets are not edited
  p.applyEdit(manual, 1, {0, 1, 2}, {label::make(251, 9)}, "ann", "brush");
  EXPECT_EQ(p.scansWithOwnLabels(manual), std::vector<std::size_t>{1});
  EXPECT_EQ((*p.loadLabels(manual, 1))[2], label::make(251, 9));
  EXPECT_EQ((*p.loadLabels(automatic, 1))[2], label::make(9));  // the parent is untouched
  EXPECT_THROW(p.deleteLabelSet(automatic), Error);
}

TEST(Project, UndoAndRedoSurviveAReopen) {
  Fixture f;
  std::int64_t manual = 0;
  {
    Project p(f.project_path, Project::Mode::CreateOrOpen);
    const auto seq = p.addSequence(*f.sequence, "");
    const auto automatic = p.createLabelSet(seq, LabelSetKind::Auto, "auto", "labeler", "{}");
    p.storeLabels(automatic, 0, f.labels(0));
    manual = p.createManualSet(automatic, "ann");
    EXPECT_GT(p.applyEdit(manual, 0, {10, 11}, {label::make(251)}, "ann", "paint"), 0);
    EXPECT_GT(p.applyEdit(manual, 0, {120}, {label::make(9)}, "bob", "erase"), 0);
    EXPECT_EQ(p.applyEdit(manual, 0, {120}, {label::make(9)}, "bob", "again"),
              0);  // nothing changed
  }
  {
    Project p(f.project_path, Project::Mode::Open);
    ASSERT_EQ(p.history(manual).size(), 2u);
    const auto undone = p.undo(manual);
    ASSERT_TRUE(undone);
    EXPECT_EQ(undone->description, "erase");
    EXPECT_EQ((*p.loadLabels(manual, 0))[120], label::make(251, 3));
  }
  {
    Project p(f.project_path, Project::Mode::Open);
    EXPECT_TRUE(p.history(manual)[1].undone);
    ASSERT_TRUE(p.undo(manual));
    EXPECT_FALSE(p.undo(manual));
    EXPECT_EQ(*p.loadLabels(manual, 0), f.labels(0));
    ASSERT_TRUE(p.redo(manual));
    EXPECT_EQ((*p.loadLabels(manual, 0))[10], label::make(251));
    // A new edit drops the redo branch ("erase" is gone).
    p.applyEdit(manual, 0, {500}, {label::make(251)}, "ann", "lasso");
    EXPECT_FALSE(p.redo(manual));
    const auto h = p.history(manual);
    ASSERT_EQ(h.size(), 2u);
    EXPECT_EQ(h[1].description, "lasso");
    const auto point = p.pointHistory(manual, 0, 10);
    ASSERT_EQ(point.size(), 1u);
    EXPECT_EQ(point[0].before, label::make(9));
    EXPECT_EQ(point[0].after, label::make(251));
    EXPECT_EQ(point[0].author, "ann");
  }
}

TEST(Project, ReviewsMetricsTrajectoriesAndJobs) {
  Fixture f;
  Project p(f.project_path, Project::Mode::CreateOrOpen);
  const auto seq = p.addSequence(*f.sequence, "");
  EXPECT_EQ(p.review(seq, 2).status, ReviewStatus::Todo);
  p.setReview(seq, 2, ReviewStatus::Rejected, "rev", "legs missing");
  p.setReview(seq, 2, ReviewStatus::Accepted, "rev", "fixed");
  EXPECT_EQ(p.review(seq, 2).status, ReviewStatus::Accepted);
  EXPECT_EQ(p.review(seq, 2).comment, "fixed");
  EXPECT_EQ(p.reviews(seq).size(), 1u);
  const auto a = p.createLabelSet(seq, LabelSetKind::Auto, "a", "", "{}");
  const auto b = p.createLabelSet(seq, LabelSetKind::GroundTruth, "b", "", "{}");
  evaluation::ScanMetrics s0;
  s0.scan = 0;
  s0.confusion = {3, 1, 0, 10};
  p.storeMetrics(a, b, evaluation::summarize({s0}), R"({"max_range_m":20})");
  const auto m = p.metrics(a, b);
  ASSERT_EQ(m.size(), 2u);
  EXPECT_DOUBLE_EQ(m[0].iou, 0.75);
  EXPECT_FALSE(m[1].scan.has_value());
  Trajectory t(
      {{0, poseFromXyzRpy(1, 2, 3, 0, 0, 0.5)}, {100'000'000, poseFromXyzRpy(2, 2, 3, 0, 0, 0.6)}});
  const auto tid = p.storeTrajectory(seq, "loam", "odometry", a, t, "{}");
  EXPECT_TRUE(p.loadTrajectory(tid)[1].pose.isApprox(t[1].pose, 1e-6));
  EXPECT_EQ(p.trajectories(seq).front().label_set_id, a);
  const auto job = p.createJob("label", "{}");
  p.updateJob(job, "running", 0.5, "pass 1");
  EXPECT_EQ(p.job(job).state, "running");
  EXPECT_THROW(p.updateJob(job, "exploded", 0, ""), Error);  // the schema checks states
}

TEST(Project, AManualCopyStartsWithItsParentsMetricsAndEditedScansAreRecounted) {
  Fixture f;
  Project p(f.project_path, Project::Mode::CreateOrOpen);
  const auto seq = p.addSequence(*f.sequence, "");
  const auto a = p.createLabelSet(seq, LabelSetKind::Auto, "auto", "", "{}");
  const auto truth = p.createLabelSet(seq, LabelSetKind::GroundTruth, "truth", "", "{}");
  evaluation::ScanMetrics s0, s1;
  s0.scan = 0;
  s0.confusion = {3, 1, 0, 10};
  s1.scan = 1;
  s1.confusion = {1, 0, 3, 10};
  p.storeMetrics(a, truth, evaluation::summarize({s0, s1}), R"({"max_range_m":20})");
  const auto manual = p.createManualSet(a, "ann");
  EXPECT_EQ(p.labelSet(manual).name, "manual edits of auto");
  EXPECT_EQ(p.labelSet(p.createManualSet(a, "bob")).name, "manual edits of auto 2");  // unique
  const auto copied = p.metrics(manual, truth);
  ASSERT_EQ(copied.size(), 3u);  // two scans and the pooled summary, as the parent's
  EXPECT_DOUBLE_EQ(copied[0].iou, 0.75);
  EXPECT_EQ(copied[2].tp, 4u);
  EXPECT_EQ(p.metricTruthSets(manual), std::vector<std::int64_t>{truth});
  // An edit fixed scan 1: its row and the pooled counts change, scan 0 and the protocol stay.
  s1.confusion = {4, 0, 0, 10};
  p.updateScanMetrics(manual, truth, {s1});
  const auto after = p.metrics(manual, truth);
  ASSERT_EQ(after.size(), 3u);
  EXPECT_DOUBLE_EQ(after[0].iou, 0.75);
  EXPECT_DOUBLE_EQ(after[1].iou, 1.0);
  EXPECT_EQ(after[2].tp, 7u);
  EXPECT_EQ(after[2].fp, 1u);
  EXPECT_EQ(after[2].fn, 0u);
  EXPECT_DOUBLE_EQ(after[2].iou, 7.0 / 8.0);
  EXPECT_EQ(after[1].protocol, R"({"max_range_m":20})");
  EXPECT_DOUBLE_EQ(p.metrics(a, truth)[1].iou, 0.25);  // the parent keeps its own
}

TEST(Project, MetricsKeepTheirCountsByDistanceThroughCopiesAndEdits) {
  Fixture f;
  Project p(f.project_path, Project::Mode::CreateOrOpen);
  const auto seq = p.addSequence(*f.sequence, "");
  const auto a = p.createLabelSet(seq, LabelSetKind::Auto, "auto", "", "{}");
  const auto truth = p.createLabelSet(seq, LabelSetKind::GroundTruth, "truth", "", "{}");
  const evaluation::RangeBand near{0.5, 5.0}, far{5.0, 10.0};
  evaluation::ScanMetrics s0, s1;
  s0.scan = 0;
  s0.by_range = {{near, {3, 0, 1, 5}}, {far, {0, 1, 2, 5}}};
  s1.scan = 1;
  s1.by_range = {{near, {2, 0, 0, 5}}, {far, {1, 0, 3, 5}}};
  p.storeMetrics(a, truth, evaluation::summarize({s0, s1}), "{}");
  auto bands = p.pooledByRange(a, truth);
  ASSERT_EQ(bands.size(), 2u);
  EXPECT_DOUBLE_EQ(bands[0].band.from_m, 0.5);
  EXPECT_DOUBLE_EQ(bands[0].band.to_m, 5.0);
  EXPECT_EQ(bands[0].confusion.tp, 5u);
  EXPECT_EQ(bands[0].confusion.fn, 1u);
  EXPECT_DOUBLE_EQ(bands[1].confusion.recall(), 1.0 / 6.0);
  EXPECT_TRUE(p.pooledByRange(a, a).empty());  // no metrics against itself
  // A manual copy starts with them; an edit of scan 1 recounts its bands only.
  const auto manual = p.createManualSet(a, "ann");
  EXPECT_EQ(p.pooledByRange(manual, truth)[1].confusion.fn, 5u);
  s1.by_range = {{near, {2, 0, 0, 5}}, {far, {4, 0, 0, 5}}};
  p.updateScanMetrics(manual, truth, {s1});
  bands = p.pooledByRange(manual, truth);
  ASSERT_EQ(bands.size(), 2u);
  EXPECT_EQ(bands[1].confusion.tp, 4u);
  EXPECT_EQ(bands[1].confusion.fn, 2u);
  EXPECT_EQ(bands[0].confusion.tp, 5u);
  EXPECT_EQ(p.pooledByRange(a, truth)[1].confusion.tp, 1u);  // the parent keeps its own
  // Evaluated again, the pair's bands are those of the new evaluation only.
  p.storeMetrics(manual, truth, evaluation::summarize({s0}), "{}");
  EXPECT_EQ(p.pooledByRange(manual, truth)[1].confusion.fn, 2u);
  p.deleteLabelSet(manual);  // they go with their set
  EXPECT_TRUE(p.pooledByRange(manual, truth).empty());
  // Metrics without bands (as stored before schema 4): a recount of one edited scan does not
  // stand for the others.
  evaluation::ScanMetrics old0 = s0, old1 = s1;
  old0.by_range.clear();
  old1.by_range.clear();
  const auto b = p.createLabelSet(seq, LabelSetKind::Auto, "older", "", "{}");
  p.storeMetrics(b, truth, evaluation::summarize({old0, old1}), "{}");
  EXPECT_TRUE(p.pooledByRange(b, truth).empty());
  p.updateScanMetrics(b, truth, {s1});
  EXPECT_TRUE(p.pooledByRange(b, truth).empty());
  p.updateScanMetrics(b, truth, {s0});
  EXPECT_EQ(p.pooledByRange(b, truth).size(), 2u);  // every scan recounted
}

TEST(Project, AnEditOfSeveralScansIsOneStep) {
  Fixture f;
  Project p(f.project_path, Project::Mode::CreateOrOpen);
  const auto seq = p.addSequence(*f.sequence, "");
  const auto a = p.createLabelSet(seq, LabelSetKind::Auto, "auto", "", "{}");
  for (std::size_t scan = 0; scan < 3; ++scan)
    p.storeLabels(a, scan, Labels(f.sequence->readScan(scan).size(), label::make(9)));
  const auto manual = p.createManualSet(a, "ann");
  EXPECT_GT(p.applyEdit(manual, 1, {7}, {label::make(251)}, "ann", "before"), 0);
  const auto step = p.applyEdits(manual,
                                 {{0, {1, 2}, {label::make(251, 4)}},
                                  {2, {5}, {label::make(251, 4)}},
                                  {1, {9}, {label::make(251, 4)}}},
                                 "ann", "track 4");
  ASSERT_GT(step, 0);
  const auto history = p.history(manual);
  ASSERT_EQ(history.size(), 4u);
  for (std::size_t k = 1; k < 4; ++k) EXPECT_EQ(history[k].group_id, step);
  EXPECT_EQ(history[0].group_id, history[0].id);  // alone
  const auto undone = p.undo(manual);             // all three scans at once
  ASSERT_TRUE(undone);
  EXPECT_EQ(undone->group_scans, (std::vector<std::size_t>{0, 2, 1}));
  EXPECT_EQ((*p.loadLabels(manual, 0))[1], label::make(9));
  EXPECT_EQ((*p.loadLabels(manual, 2))[5], label::make(9));
  EXPECT_EQ((*p.loadLabels(manual, 1))[9], label::make(9));
  EXPECT_EQ((*p.loadLabels(manual, 1))[7], label::make(251));  // the edit before stays
  ASSERT_TRUE(p.redo(manual));
  EXPECT_EQ((*p.loadLabels(manual, 2))[5], label::make(251, 4));
  EXPECT_EQ((*p.loadLabels(manual, 1))[9], label::make(251, 4));
  // Nothing to change in any scan: no step.
  EXPECT_EQ(p.applyEdits(manual, {{0, {1}, {label::make(251, 4)}}}, "ann", "again"), 0);
}

TEST(Project, TracksAndEachPointsTrackRoundTrip) {
  Fixture f;
  Project p(f.project_path, Project::Mode::CreateOrOpen);
  const auto seq = p.addSequence(*f.sequence, "");
  const auto a = p.createLabelSet(seq, LabelSetKind::Auto, "auto", "", "{}");
  EXPECT_FALSE(p.loadTracks(a).has_value());
  EXPECT_FALSE(p.loadTrackPoints(a, 0).has_value());
  p.storeTracks(a, R"([{"id":3}])");
  const std::vector<std::int32_t> ids = {-1, -1, 3, 3, 70000, -1};
  p.storeTrackPoints(a, 0, ids);
  EXPECT_EQ(*p.loadTracks(a), R"([{"id":3}])");
  EXPECT_EQ(*p.loadTrackPoints(a, 0), ids);
  p.deleteLabelSet(a);  // they go with their set
  const auto b = p.createLabelSet(seq, LabelSetKind::Auto, "auto 2", "", "{}");
  EXPECT_FALSE(p.loadTracks(b).has_value());
}

TEST(Project, MigratesAVersionOneProject) {
  test::TempDir tmp;
  const std::string path = (tmp / "old.dlproj").string();
  {
    Database db(path, Database::Access::ReadWriteCreate);
    db.exec(schemaVersion1());
    db.exec("PRAGMA user_version = 1");
    db.exec(
        "INSERT INTO sequences(path, checksum, format, sensor, scan_count) VALUES ('/data/a', 'x', "
        "'pcd', 'os1-64', 2)");
    db.exec("INSERT INTO label_sets(sequence_id, kind, name) VALUES (1, 'auto', 'old auto')");
  }
  Project p(path, Project::Mode::Open);
  EXPECT_EQ(p.schemaVersion(), kSchemaVersion);
  EXPECT_EQ(p.sequences().at(0).path, "/data/a");
  EXPECT_EQ(p.labelSet(1).name, "old auto");
  EXPECT_FALSE(p.labelSet(1).model_id.has_value());
  EXPECT_NO_THROW(p.createJob("label", "{}"));  // a table version 1 did not have
  EXPECT_NO_THROW(p.storeTracks(1, "[]"));      // ... nor version 2
  EXPECT_EQ(p.loadTracks(1), std::optional<std::string>("[]"));
  EXPECT_TRUE(p.pooledByRange(1, 1).empty());  // ... nor version 3
  EXPECT_TRUE(p.integrityOk());
}

std::string openError(const std::string& path, Project::Mode mode = Project::Mode::Open) {
  try {
    Project p(path, mode);
    p.sequences();
  } catch (const Error& e) {
    return e.what();
  }
  return "";
}

TEST(Project, BadFilesGiveClearErrors) {
  test::TempDir tmp;
  EXPECT_NE(openError((tmp / "missing.dlproj").string()).find("no such project file"),
            std::string::npos);
  test::writeText(tmp / "garbage.dlproj", std::string(4096, 'x'));
  const std::string garbage = openError((tmp / "garbage.dlproj").string());
  EXPECT_NE(garbage.find("damaged or not a dynalabel project"), std::string::npos) << garbage;
  // The user hears what is wrong with the file, not which statement met it.
  EXPECT_EQ(garbage.find("query"), std::string::npos) << garbage;
  EXPECT_EQ(garbage.find("SQL"), std::string::npos) << garbage;
  {
    Database db((tmp / "newer.dlproj").string(), Database::Access::ReadWriteCreate);
    db.exec("PRAGMA user_version = 99");
  }
  EXPECT_NE(openError((tmp / "newer.dlproj").string()).find("newer dynalabel"), std::string::npos);
  {
    Database db((tmp / "other.dlproj").string(), Database::Access::ReadWriteCreate);
    db.exec("CREATE TABLE something(x)");
  }
  EXPECT_NE(openError((tmp / "other.dlproj").string()).find("not a dynalabel project"),
            std::string::npos);
  // A valid project cut in half.
  Fixture f;
  {
    Project p(f.project_path, Project::Mode::CreateOrOpen);
    const auto seq = p.addSequence(*f.sequence, "");
    const auto s = p.createLabelSet(seq, LabelSetKind::Auto, "a", "", "{}");
    for (std::size_t i = 0; i < 3; ++i) p.storeLabels(s, i, f.labels(i));
    p.database().exec("PRAGMA wal_checkpoint(TRUNCATE)");
  }
  std::filesystem::resize_file(f.project_path, std::filesystem::file_size(f.project_path) / 2);
  const std::string cut = openError(f.project_path);
  EXPECT_FALSE(cut.empty());
}

TEST(Project, ReadOnlyAndLockedProjectsSayWhy) {
  Fixture f;
  {
    Project p(f.project_path, Project::Mode::CreateOrOpen);
    p.addSequence(*f.sequence, "");
  }
  Project reader(f.project_path, Project::Mode::ReadOnly);
  EXPECT_EQ(reader.sequences().size(), 1u);
  try {
    reader.createLabelSet(1, LabelSetKind::Auto, "x", "", "{}");
    FAIL();
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("read-only"), std::string::npos) << e.what();
  }
  Project holder(f.project_path, Project::Mode::Open);
  holder.database().exec("BEGIN EXCLUSIVE");
  Project writer(f.project_path, Project::Mode::Open);
  writer.database().setBusyTimeout(200);
  try {
    writer.createLabelSet(1, LabelSetKind::Auto, "x", "", "{}");
    FAIL();
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("locked by another program"), std::string::npos)
        << e.what();
  }
  holder.database().exec("ROLLBACK");
  EXPECT_NO_THROW(writer.createLabelSet(1, LabelSetKind::Auto, "x", "", "{}"));
}

TEST(Project, AJobAndTheUiWriteAtTheSameTime) {
  Fixture f;
  std::int64_t automatic = 0, manual = 0;
  {
    Project p(f.project_path, Project::Mode::CreateOrOpen);
    const auto seq = p.addSequence(*f.sequence, "");
    automatic = p.createLabelSet(seq, LabelSetKind::Auto, "auto", "", "{}");
    p.storeLabels(automatic, 0, f.labels(0));
    manual = p.createManualSet(automatic, "ann");
  }
  std::atomic<bool> failed{false};
  std::thread job([&] {
    try {
      Project p(f.project_path, Project::Mode::Open);
      const auto seq = p.sequences().at(0).id;
      const auto out = p.createLabelSet(seq, LabelSetKind::Auto, "second run", "", "{}");
      for (int k = 0; k < 150; ++k)
        p.storeLabels(out, static_cast<std::size_t>(k % 3),
                      f.labels(static_cast<std::size_t>(k % 3)));
    } catch (const std::exception& e) {
      ADD_FAILURE() << "job: " << e.what();
      failed = true;
    }
  });
  {
    Project ui(f.project_path, Project::Mode::Open);
    for (std::uint32_t k = 0; k < 150; ++k) {
      ui.applyEdit(manual, 0, {k}, {label::make(251)}, "ann", "click");
      EXPECT_TRUE(ui.loadLabels(manual, 0).has_value());
    }
    EXPECT_EQ(ui.history(manual).size(), 150u);
  }
  job.join();
  EXPECT_FALSE(failed);
}

}  // namespace
}  // namespace dynalabel::store
