// A training's checkpoint is read all or nothing.
#include <filesystem>
#include <fstream>
#include <limits>
#include <optional>
#include <random>

#include <ATen/CPUGeneratorImpl.h>
#include <gtest/gtest.h>
#include <torch/torch.h>

#include "core/learning/training_checkpoint.hpp"
#include "core/learning/training_random_state.hpp"
#include "tests/support/test_support.hpp"

namespace dynalabel::learning {
namespace {

torch::nn::Sequential smallNetwork() {
  return torch::nn::Sequential(torch::nn::Conv2d(torch::nn::Conv2dOptions(1, 2, 1)),
                               torch::nn::BatchNorm2d(2));
}

std::vector<torch::Tensor> stateOf(const torch::nn::Module& net) {
  std::vector<torch::Tensor> state;
  for (const auto& p : net.parameters()) state.push_back(p.detach().clone());
  for (const auto& b : net.buffers()) state.push_back(b.detach().clone());
  return state;
}

bool sameState(const std::vector<torch::Tensor>& a, const std::vector<torch::Tensor>& b) {
  if (a.size() != b.size()) return false;
  for (std::size_t i = 0; i < a.size(); ++i)
    if (!torch::equal(a[i], b[i])) return false;
  return true;
}

torch::Tensor torchGeneratorState() {
  at::Generator generator = at::detail::getDefaultCPUGenerator();
  std::lock_guard<std::mutex> lock(generator.mutex());
  return generator.get_state();
}

/// A run two epochs in: trained weights, an optimizer that has stepped, generators that drew.
struct RunSoFar {
  torch::nn::Sequential net = smallNetwork();
  torch::optim::Adam optimizer{net->parameters(), torch::optim::AdamOptions(0.01)};
  std::mt19937_64 rng{11};
  KeptWeights kept;

  RunSoFar() {
    for (int step = 0; step < 3; ++step) {
      optimizer.zero_grad();
      net->forward(torch::rand({2, 1, 3, 3})).pow(2).sum().backward();
      optimizer.step();
    }
    kept.average.add(*net);
    kept.best.offer(*net, 2, 0.5);
    rng.discard(5);
  }
};

/// A run about to start, into which a checkpoint any configuration passes is read.
struct FreshRun {
  torch::nn::Sequential net = smallNetwork();
  torch::optim::Adam optimizer{net->parameters(), torch::optim::AdamOptions(0.01)};
  std::mt19937_64 rng{11};
  KeptWeights kept;
  const std::vector<torch::Tensor> weights = stateOf(*net);  ///< as it started
  const std::mt19937_64 rng_at_start = rng;

  std::optional<TrainingProgress> resume(const std::string& path) {
    const auto accepts = [](const std::string&) { return true; };
    return resumeFromCheckpoint(path, accepts, *net, optimizer, kept, rng);
  }
  /// Nothing of a checkpoint was left in it.
  void expectAsItStarted() const {
    EXPECT_TRUE(sameState(stateOf(*net), weights));
    EXPECT_TRUE(optimizer.state().empty());
    EXPECT_EQ(kept.average.count(), 0);
    EXPECT_EQ(kept.best.epoch(), 0);
    EXPECT_EQ(rng, rng_at_start);
  }
};

TEST(TrainingCheckpoint, ContinuesTheRunItWasWrittenBy) {
  test::TempDir tmp;
  const std::string path = (tmp / "run.pt.checkpoint").string();
  torch::manual_seed(3);
  RunSoFar run;
  TrainingProgress progress;
  progress.epochs_done = 2;
  progress.history = nlohmann::json::array({{{"epoch", 1}}, {{"epoch", 2}}});
  writeCheckpoint(path, *run.net, run.optimizer, "config A", progress, run.kept, run.rng);
  EXPECT_FALSE(std::filesystem::exists(path + ".tmp"));
  const torch::Tensor generator_then = torchGeneratorState();
  torch::rand({10});  // what the resuming run drew before it reads the checkpoint

  torch::nn::Sequential net = smallNetwork();
  torch::optim::Adam optimizer(net->parameters(), torch::optim::AdamOptions(0.01));
  std::mt19937_64 rng(11);
  KeptWeights kept;
  const auto accepts = [](const std::string& config) { return config == "config A"; };
  const auto resumed = resumeFromCheckpoint(path, accepts, *net, optimizer, kept, rng);
  ASSERT_TRUE(resumed.has_value());
  EXPECT_EQ(resumed->epochs_done, 2);
  EXPECT_EQ(resumed->history, progress.history);
  EXPECT_TRUE(sameState(stateOf(*net), stateOf(*run.net)));
  EXPECT_EQ(optimizer.state().size(), run.optimizer.state().size());
  EXPECT_EQ(kept.average.count(), 1);
  EXPECT_EQ(kept.best.epoch(), 2);
  EXPECT_EQ(kept.best.iou(), 0.5);
  EXPECT_EQ(rng, run.rng);
  EXPECT_TRUE(torch::equal(torchGeneratorState(), generator_then));

  // Another training's checkpoint is not read.
  const auto refuses = [](const std::string&) { return false; };
  torch::nn::Sequential other = smallNetwork();
  torch::optim::Adam other_optimizer(other->parameters(), torch::optim::AdamOptions(0.01));
  const auto before = stateOf(*other);
  EXPECT_FALSE(resumeFromCheckpoint(path, refuses, *other, other_optimizer, kept, rng));
  EXPECT_TRUE(sameState(stateOf(*other), before));
  EXPECT_FALSE(
      resumeFromCheckpoint((tmp / "none").string(), accepts, *other, other_optimizer, kept, rng));
}

TEST(TrainingCheckpoint, OneThatFailsPartwayLeavesTheFreshStartAsItWas) {
  test::TempDir tmp;
  const std::string path = (tmp / "run.pt.checkpoint").string();
  // A checkpoint whose weights, optimizer and generators read, but whose weight average or best
  // epoch is of another network: reading fails after all of them were loaded.
  for (const char* wrong_key : {"average", "best_epoch"}) {
    RunSoFar run;
    torch::rand({10});
    torch::serialize::OutputArchive archive;
    run.net->save(archive);
    torch::serialize::OutputArchive optimizer;
    run.optimizer.save(optimizer);
    archive.write("optimizer", optimizer);
    archive.write("config", c10::IValue(std::string("config A")));
    archive.write("epoch", c10::IValue(std::int64_t{2}));
    archive.write("history", c10::IValue(std::string("[]")));
    saveTrainingRandomState(archive, run.rng);
    torch::serialize::OutputArchive wrong;
    wrong.write("count", c10::IValue(std::int64_t{1}));
    wrong.write("epoch", c10::IValue(std::int64_t{1}));
    wrong.write("iou", c10::IValue(0.5));
    wrong.write("0", torch::zeros({7}));
    archive.write(wrong_key, wrong);
    archive.save_to(path);
    torch::manual_seed(3);
    FreshRun fresh;
    const torch::Tensor fresh_generator = torchGeneratorState();
    EXPECT_FALSE(fresh.resume(path)) << wrong_key;
    fresh.expectAsItStarted();
    EXPECT_TRUE(torch::equal(torchGeneratorState(), fresh_generator));
  }
  FreshRun fresh;

  // So is a file that is not an archive at all.
  std::ofstream(path) << "not a checkpoint";
  EXPECT_FALSE(fresh.resume(path));
  EXPECT_TRUE(sameState(stateOf(*fresh.net), fresh.weights));
}

// A loss that diverged is NaN, which JSON writes as null: the run still goes on from there.
TEST(TrainingCheckpoint, AReportOfALossThatDivergedStillContinues) {
  test::TempDir tmp;
  const std::string path = (tmp / "run.pt.checkpoint").string();
  RunSoFar run;
  TrainingProgress progress;
  progress.epochs_done = 1;
  progress.history = nlohmann::json::array(
      {{{"epoch", 1}, {"train_loss", std::numeric_limits<double>::quiet_NaN()}}});
  writeCheckpoint(path, *run.net, run.optimizer, "config A", progress, run.kept, run.rng);
  FreshRun fresh;
  const auto resumed = fresh.resume(path);
  ASSERT_TRUE(resumed.has_value());
  EXPECT_TRUE(resumed->history[0]["train_loss"].is_null());
}

// The trainer reads the epochs' reports after the checkpoint was accepted; one it cannot read
// (edited by hand) must have made the checkpoint fail, not the resumed run.
TEST(TrainingCheckpoint, OneWhoseProgressCannotBeReadLeavesTheFreshStartAsItWas) {
  test::TempDir tmp;
  const std::string path = (tmp / "run.pt.checkpoint").string();
  TrainingProgress text_in_a_report;
  text_in_a_report.epochs_done = 1;
  text_in_a_report.history = nlohmann::json::array({{{"epoch", 1}, {"train_loss", "low"}}});
  TrainingProgress negative_count;
  negative_count.epochs_done = -2;
  for (const TrainingProgress& progress : {text_in_a_report, negative_count}) {
    {
      RunSoFar run;
      writeCheckpoint(path, *run.net, run.optimizer, "config A", progress, run.kept, run.rng);
    }
    torch::manual_seed(3);
    FreshRun fresh;
    EXPECT_FALSE(fresh.resume(path));
    fresh.expectAsItStarted();
  }
}

}  // namespace
}  // namespace dynalabel::learning
