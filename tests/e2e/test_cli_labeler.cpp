// dynalabel-cli label and eval on simulated sequences and the real KITTI scans: the numbers.
#include <filesystem>
#include <fstream>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "core/io/label_folder.hpp"
#include "core/scan/sequence.hpp"
#include "tests/support/test_support.hpp"

namespace dynalabel {
namespace {
namespace fs = std::filesystem;
using nlohmann::json;
using test::runCli;
using test::runJson;

class Simulated : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    dir_ = new test::TempDir;
    for (const char* scenario : {"crowd", "mixed", "static"})
      runJson({"simulate", "--out", (*dir_ / scenario).string(), "--scenario", scenario, "--scans",
               "40", "--seed", "5", "--json"});
  }
  static void TearDownTestSuite() { delete dir_; }
  static std::string seq(const char* scenario) { return (*dir_ / scenario).string(); }
  static std::string out(const std::string& name) { return (*dir_ / ("out-" + name)).string(); }
  static test::TempDir* dir_;
};
test::TempDir* Simulated::dir_ = nullptr;

TEST_F(Simulated, CrowdIsLabelledAccuratelyAndBetterThanNaiveRayTracing) {
  const json label = runJson({"label", seq("crowd"), "--out", out("crowd"), "--json"});
  EXPECT_EQ(label["scans"], 40);
  EXPECT_GT(label["seconds_per_scan"].get<double>(), 0.0);
  EXPECT_TRUE(fs::exists(fs::path(out("crowd")) / "labels" / "000039.label"));
  EXPECT_TRUE(fs::exists(fs::path(out("crowd")) / "labeler.json"));
  const json eval = runJson({"eval", "--pred", out("crowd"), "--gt", seq("crowd"), "--json"});
  EXPECT_GE(eval["mean_iou"].get<double>(), 0.85);
  EXPECT_EQ(eval["scans"].size(), 40u);
  // The range bands split the pooled counts: each scored point lies in one of 0.5-5 ... 15-20 m.
  ASSERT_EQ(eval["pooled_by_range"].size(), 4u);
  std::uint64_t tp = 0, fp = 0, fn = 0, moving_bands = 0;
  for (const auto& band : eval["pooled_by_range"]) {
    tp += band["tp"].get<std::uint64_t>();
    fp += band["fp"].get<std::uint64_t>();
    fn += band["fn"].get<std::uint64_t>();
    moving_bands += band["tp"].get<std::uint64_t>() + band["fn"].get<std::uint64_t>() > 0 ? 1 : 0;
  }
  EXPECT_EQ(tp, eval["pooled"]["tp"].get<std::uint64_t>());
  EXPECT_EQ(fp, eval["pooled"]["fp"].get<std::uint64_t>());
  EXPECT_EQ(fn, eval["pooled"]["fn"].get<std::uint64_t>());
  EXPECT_GE(moving_bands, 3u);  // a crowd walks at every distance
  const auto text = runCli({"eval", "--pred", out("crowd"), "--gt", seq("crowd")});
  EXPECT_NE(text.out.find(" 15.0- 20.0 m: IoU "), std::string::npos) << text.out;
  runJson({"label", seq("crowd"), "--out", out("crowd-naive"), "--naive", "--json"});
  const json naive =
      runJson({"eval", "--pred", out("crowd-naive"), "--gt", seq("crowd"), "--json"});
  EXPECT_LT(naive["mean_iou"].get<double>(), eval["mean_iou"].get<double>() - 0.05);
}

TEST_F(Simulated, MixedObjectsAreLabelled) {
  runJson({"label", seq("mixed"), "--out", out("mixed"), "--json"});
  const json eval = runJson({"eval", "--pred", out("mixed"), "--gt", seq("mixed"), "--json"});
  EXPECT_GE(eval["mean_iou"].get<double>(), 0.78);
  EXPECT_GE(eval["pooled_iou"].get<double>(), 0.78);
  // Once seen free is free (the paper): the voxels that the boxes' faces and edges lie in are
  // mostly empty, rays pass through that part from a few places, and the faces' next sight
  // made them candidates. The free-space vote takes voxels that held points in more than 8
  // scans per free one for static surfaces, and costs the movers next to nothing.
  const std::string once = (*dir_ / "once-free.json").string();
  std::ofstream(once) << R"({"free_space_hits_per_free": 0})";
  runJson({"label", seq("mixed"), "--out", out("mixed-once"), "--config", once, "--json"});
  const json paper = runJson({"eval", "--pred", out("mixed-once"), "--gt", seq("mixed"), "--json"});
  const auto count = [](const json& e, const char* k) { return e["pooled"][k].get<double>(); };
  std::cout << "false positives: vote " << count(eval, "fp") << ", once free " << count(paper, "fp")
            << "; missed: vote " << count(eval, "fn") << ", once free " << count(paper, "fn")
            << "\n";
  EXPECT_LT(count(eval, "fp"), 0.5 * count(paper, "fp"));
  EXPECT_LT(count(eval, "fn"), 1.02 * count(paper, "fn") + 50);
}

TEST_F(Simulated, StaticSceneGetsAlmostNoMovingLabels) {
  const json label = runJson({"label", seq("static"), "--out", out("static"), "--json"});
  const auto sequence = openSequence(seq("static"));
  std::size_t points = 0;
  for (std::size_t i = 0; i < sequence->size(); ++i) points += sequence->readScan(i).size();
  EXPECT_LT(label["dynamic_points"].get<double>() / static_cast<double>(points), 0.001);
}

TEST_F(Simulated, LabelsADoalsBagExactlyAsTheSameSequenceInSemanticKitti) {
  const std::string bag_dir = (*dir_ / "bag").string(), kitti_dir = (*dir_ / "kitti").string();
  const json sim = runJson({"simulate", "--out", bag_dir, "--scenario", "crowd", "--scans", "25",
                            "--seed", "8", "--format", "doals-bag", "--json"});
  runJson({"simulate", "--out", kitti_dir, "--scenario", "crowd", "--scans", "25", "--seed", "8",
           "--json"});
  const std::string bag = sim["sequence"];
  runJson({"label", bag, "--out", out("bag"), "--json"});
  runJson({"label", kitti_dir, "--out", out("kitti"), "--json"});
  const json from_bag = runJson({"eval", "--pred", out("bag"), "--gt", bag, "--json"});
  const json from_kitti = runJson({"eval", "--pred", out("kitti"), "--gt", kitti_dir, "--json"});
  EXPECT_EQ(from_bag["scans"].size(), 25u);  // every scan annotated in indices.csv
  EXPECT_NEAR(from_bag["mean_iou"].get<double>(), from_kitti["mean_iou"].get<double>(), 0.005);
  EXPECT_GE(from_bag["mean_iou"].get<double>(), 0.7);
}

TEST_F(Simulated, BadInputIsAOneLineError) {
  test::TempDir tmp;
  test::writeText(tmp / "typo.yaml", "voxel_sise_m: 0.3\n");
  const auto typo = runCli({"label", seq("crowd"), "--out", (tmp / "o").string(), "--config",
                            (tmp / "typo.yaml").string()});
  EXPECT_EQ(typo.exit_code, 1);
  EXPECT_NE(typo.err.find("unknown parameter 'voxel_sise_m'"), std::string::npos) << typo.err;
  const auto missing = runCli({"eval", "--pred", (tmp / "nothing").string(), "--gt", seq("crowd")});
  EXPECT_EQ(missing.exit_code, 1);
  EXPECT_NE(missing.err.find("no predicted labels for scan 0"), std::string::npos) << missing.err;
  // A sequence without poses cannot be labelled.
  fs::copy(seq("crowd"), tmp / "noposes", fs::copy_options::recursive);
  fs::remove(tmp / "noposes" / "sequences" / "00" / "poses.txt");
  const auto no_poses =
      runCli({"label", (tmp / "noposes").string(), "--out", (tmp / "o2").string()});
  EXPECT_EQ(no_poses.exit_code, 1);
  EXPECT_NE(no_poses.err.find("needs sensor poses"), std::string::npos) << no_poses.err;
}

TEST(CliLabelerReal, FindsTheKittiMotorcyclistAndLeavesParkedCarsStatic) {
  const fs::path kitti = test::kittiSequence();
  DYNALABEL_NEED_SHARED_DATA(kitti);
  test::TempDir tmp;
  const json label = runJson({"label", kitti.string(), "--out", (tmp / "out").string(), "--json"});
  // The sample's poses disagree with its scans by ~15 cm per scan: the labeler notices and refines.
  EXPECT_TRUE(label["poses_refined"].get<bool>());
  const auto sequence = openSequence(kitti.string());
  const io::LabelFolder pred(tmp / "out");
  std::size_t cars = 0, cars_moving = 0, moto = 0, moto_found = 0;
  for (std::size_t i = 0; i < 3; ++i) {
    const auto truth = sequence->readLabels(i);
    const Labels labels = pred.read(i, truth->size());
    for (std::size_t k = 0; k < labels.size(); ++k) {
      const auto cls = label::classOf((*truth)[k]);
      if (cls == 10) {
        ++cars;
        cars_moving += label::isMoving(labels[k]);
      }
      if (cls == 255) {
        ++moto;
        moto_found += label::isMoving(labels[k]);
      }
    }
  }
  std::cout << "KITTI: motorcyclist " << moto_found << "/" << moto
            << " found, parked-car points moving " << cars_moving << "/" << cars << "\n";
  EXPECT_GT(static_cast<double>(moto_found) / static_cast<double>(moto), 0.8);
  EXPECT_LT(static_cast<double>(cars_moving) / static_cast<double>(cars), 0.01);
  // Moving-class IoU over the three labelled scans, the motorcyclist (24 m) inside the range.
  const json eval = runJson({"eval", "--pred", (tmp / "out").string(), "--gt", kitti.string(),
                             "--max-range", "30", "--json"});
  std::cout << "KITTI moving IoU (0.5-30 m): " << eval["mean_iou"] << " pooled "
            << eval["pooled_iou"] << "\n";
  EXPECT_GE(eval["pooled_iou"].get<double>(), 0.5);
}

}  // namespace
}  // namespace dynalabel
