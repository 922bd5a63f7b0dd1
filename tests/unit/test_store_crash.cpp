// Crash safety: processes killed with SIGKILL at random moments while they edit or import.
// After each kill the project opens, passes PRAGMA integrity_check, and holds every edit whose
// commit returned before the kill.
#include <random>
#include <set>

#include <fcntl.h>
#include <sys/wait.h>
#include <unistd.h>
#include <csignal>

#include <gtest/gtest.h>

#include "core/scan/sequence.hpp"
#include "core/store/project.hpp"
#include "tests/support/test_support.hpp"

namespace dynalabel::store {
namespace {

std::unique_ptr<InMemorySequence> smallSequence(const std::string& path, std::size_t scans) {
  std::vector<Scan> s;
  for (std::size_t i = 0; i < scans; ++i) s.push_back(test::makeTestScan(2000, i));
  auto seq = std::make_unique<InMemorySequence>(SensorModel::os1_64(), std::move(s));
  seq->setPath(path);
  return seq;
}

/// Runs `work(report)` in a child process and kills it after `delay_ms`; returns what the child
/// reported (ids written after each committed transaction).
template <typename Work>
std::vector<std::int64_t> runAndKill(int delay_ms, Work&& work) {
  int fds[2];
  if (pipe(fds) != 0) throw std::runtime_error("pipe");
  const pid_t child = fork();
  if (child == 0) {
    close(fds[0]);
    try {
      work([&](std::int64_t id) {
        if (write(fds[1], &id, sizeof(id)) != sizeof(id)) _exit(3);
      });
    } catch (...) {
      _exit(2);
    }
    _exit(0);
  }
  close(fds[1]);
  usleep(static_cast<useconds_t>(delay_ms) * 1000);
  kill(child, SIGKILL);
  int status = 0;
  waitpid(child, &status, 0);
  std::vector<std::int64_t> ids;
  std::int64_t id;
  while (read(fds[0], &id, sizeof(id)) == sizeof(id)) ids.push_back(id);
  close(fds[0]);
  return ids;
}

TEST(ProjectCrashSafety, CommittedEditsSurviveSigkillDuringAnEditStorm) {
  test::TempDir tmp;
  const std::string path = (tmp / "storm.dlproj").string();
  const auto seq = smallSequence((tmp / "seq").string(), 4);
  std::int64_t manual = 0;
  {
    Project p(path, Project::Mode::CreateOrOpen);
    const auto id = p.addSequence(*seq, "");
    const auto automatic = p.createLabelSet(id, LabelSetKind::Auto, "auto", "", "{}");
    for (std::size_t i = 0; i < 4; ++i) p.storeLabels(automatic, i, Labels(2000, label::make(9)));
    manual = p.createManualSet(automatic, "ann");
  }
  std::mt19937 rng(42);
  std::set<std::int64_t> committed;
  for (int round = 0; round < 50; ++round) {
    const auto ids = runAndKill(std::uniform_int_distribution<int>(5, 60)(rng), [&](auto report) {
      Project p(path, Project::Mode::Open);
      std::mt19937 r(static_cast<unsigned>(round));
      for (int k = 0;; ++k) {
        std::vector<std::uint32_t> points;
        for (int j = 0; j < 200; ++j) points.push_back(r() % 2000);
        const auto id = p.applyEdit(manual, r() % 4, points,
                                    {label::make(251, static_cast<std::uint16_t>(k % 100 + 1))},
                                    "storm", "brush");
        if (id > 0) report(id);
      }
    });
    committed.insert(ids.begin(), ids.end());
    Project p(path, Project::Mode::Open);
    ASSERT_TRUE(p.integrityOk()) << "round " << round;
    std::set<std::int64_t> present;
    for (const auto& e : p.history(manual)) present.insert(e.id);
    for (auto id : committed)
      ASSERT_TRUE(present.count(id)) << "edit " << id << " lost in round " << round;
    // The labels agree with the journal: replaying every edit gives the stored labels.
    if (round % 10 == 9) {
      for (std::size_t scan = 0; scan < 4; ++scan) {
        Labels replay(2000, label::make(9));
        for (const auto& e : p.history(manual, scan))
          for (const auto& c : p.editChanges(e.id)) replay[c.index] = c.after;
        EXPECT_EQ(*p.loadLabels(manual, scan), replay);
      }
    }
  }
  // Every round committed edits before it was killed.
  EXPECT_GT(committed.size(), 50u);
}

TEST(ProjectCrashSafety, AnInterruptedImportLeavesNothingHalfWritten) {
  test::TempDir tmp;
  const std::string path = (tmp / "import.dlproj").string();
  { Project p(path, Project::Mode::CreateOrOpen); }
  std::mt19937 rng(7);
  for (int round = 0; round < 50; ++round) {
    const auto seq = smallSequence((tmp / ("seq" + std::to_string(round))).string(), 30);
    const auto ids = runAndKill(std::uniform_int_distribution<int>(2, 40)(rng), [&](auto report) {
      Project p(path, Project::Mode::Open);
      const auto id = p.addSequence(*seq, "loc");
      report(id);
      const auto set = p.createLabelSet(id, LabelSetKind::GroundTruth, "imported", "", "{}");
      for (std::size_t i = 0; i < seq->size(); ++i) {
        p.storeLabels(set, i, Labels(2000, label::make(9)));
        report(static_cast<std::int64_t>(i));
      }
    });
    Project p(path, Project::Mode::Open);
    ASSERT_TRUE(p.integrityOk()) << "round " << round;
    // A registered sequence always has all its scans: registration is one transaction.
    for (const auto& s : p.sequences()) EXPECT_EQ(p.scanStamps(s.id).size(), s.scans);
    if (!ids.empty()) {
      const auto s = p.findSequence(seq->info().path);
      ASSERT_TRUE(s.has_value());
      // Every scan whose labels were reported committed is there.
      const auto sets = p.labelSets(s->id);
      if (ids.size() > 1) {
        ASSERT_FALSE(sets.empty());
        for (std::size_t k = 1; k < ids.size(); ++k)
          EXPECT_TRUE(p.hasOwnLabels(sets.front().id, static_cast<std::size_t>(ids[k])));
      }
    }
  }
}

}  // namespace
}  // namespace dynalabel::store
