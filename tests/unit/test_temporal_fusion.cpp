// Temporal fusion after the network: a point's moving probability adds, in log-odds, to what
// its place said in the scan before, so one scan's flicker does not flip a label that the
// scans before agree on, while a lasting change still comes through within a few scans; fused in
// both directions, the scans after a point's count too.
#include <cmath>
#include <vector>

#include <gtest/gtest.h>

#include "core/common/error.hpp"
#include "core/learning/predictor_options.hpp"
#include "core/learning/temporal_fusion.hpp"

namespace dynalabel::learning {
namespace {

/// A scan of one return at `world` (and one without a return), seen from a sensor at `sensor`.
Scan scanAt(const Eigen::Vector3d& world, const Eigen::Vector3d& sensor) {
  Scan s;
  s.resize(2);
  s.pose = Pose::Identity();
  s.pose.translation() = sensor;
  s.xyz[0] = (world - sensor).cast<float>();
  s.xyz[1] = Eigen::Vector3f::Zero();
  return s;
}

struct Fused {
  std::uint8_t probability;
  Label label;
};

Fused fuseOne(TemporalFusion& fusion, const Scan& scan, float p, float threshold = 0.5f) {
  std::vector<std::uint8_t> probability{storedProbability(p), 0};
  Labels labels{label::make(p > threshold ? label::kMoving : label::kStatic),
                label::make(label::kUnlabeled)};
  fusion.fuse(scan, probability, labels, threshold);
  EXPECT_EQ(labels[1], label::make(label::kUnlabeled)) << "a point without a return stays so";
  EXPECT_EQ(probability[1], 0);
  return {probability[0], labels[0]};
}

const Eigen::Vector3d kPlace(5.0, 2.0, 0.5);

TEST(TemporalFusion, TheFirstScanKeepsTheNetworksProbabilities) {
  TemporalFusion fusion(SensorModel::os1_64());
  const Fused f = fuseOne(fusion, scanAt(kPlace, {0, 0, 0}), 0.8f);
  EXPECT_NEAR(f.probability, storedProbability(0.8f), 1);
  EXPECT_EQ(f.label, label::make(label::kMoving));
}

TEST(TemporalFusion, OneScansFlickerDoesNotFlipWhatTheScansBeforeAgreeOn) {
  TemporalFusion fused(SensorModel::os1_64());
  for (int t = 0; t < 5; ++t) {
    // The sensor moves: the place is found in the world frame, not in the sensor's.
    const Scan scan = scanAt(kPlace, {0.3 * t, 0.0, 0.0});
    const float p = t == 3 ? 0.8f : 0.1f;
    const Fused f = fuseOne(fused, scan, p);
    EXPECT_EQ(f.label, label::make(label::kStatic)) << "scan " << t;
    if (t == 3) {
      TemporalFusion fresh(SensorModel::os1_64());  // the same scan with nothing before it
      EXPECT_EQ(fuseOne(fresh, scan, p).label, label::make(label::kMoving));
    }
  }
}

TEST(TemporalFusion, ALastingChangeComesThroughWithinTwoScansDespiteAHistory) {
  TemporalFusion fusion(SensorModel::os1_64());
  for (int t = 0; t < 50; ++t) fuseOne(fusion, scanAt(kPlace, {0, 0, 0}), 0.01f);
  // The clamp keeps a long static past from outweighing the network for long.
  fuseOne(fusion, scanAt(kPlace, {0, 0, 0}), 0.99f);
  EXPECT_EQ(fuseOne(fusion, scanAt(kPlace, {0, 0, 0}), 0.99f).label, label::make(label::kMoving));
}

TEST(TemporalFusion, APlaceFartherThanTheRadiusFromAnyEarlierPointStartsAfresh) {
  const TemporalFusionOptions options;
  TemporalFusion fusion(SensorModel::os1_64(), options);
  for (int t = 0; t < 5; ++t) fuseOne(fusion, scanAt(kPlace, {0, 0, 0}), 0.01f);
  // In the same pixel, behind where the static point was: something that moved in between.
  const Eigen::Vector3d behind = kPlace * (1.0 + 1.5 * options.radius_m / kPlace.norm());
  const Fused f = fuseOne(fusion, scanAt(behind, {0, 0, 0}), 0.8f);
  EXPECT_EQ(f.label, label::make(label::kMoving));
  EXPECT_NEAR(f.probability, storedProbability(0.8f), 1);
}

TEST(TemporalFusion, AgreeingScansGrowMoreSureUpToTheClamp) {
  TemporalFusion fusion(SensorModel::os1_64());
  const Scan scan = scanAt(kPlace, {0, 0, 0});
  const std::uint8_t first = fuseOne(fusion, scan, 0.7f).probability;
  const std::uint8_t second = fuseOne(fusion, scan, 0.7f).probability;
  EXPECT_GT(second, first);
  for (int t = 0; t < 20; ++t) fuseOne(fusion, scan, 0.7f);
  EXPECT_NEAR(fuseOne(fusion, scan, 0.7f).probability,
              storedProbability(TemporalFusionOptions{}.clamp_probability), 1);
}

TEST(TemporalFusion, EvidenceCountsFromTheModelsOwnThreshold) {
  // A model that decides at 0.3 calls 0.4 moving, scan after scan: fused, it stays moving, and
  // grows surer; 0.2 stays static.
  TemporalFusion fusion(SensorModel::os1_64());
  const Scan scan = scanAt(kPlace, {0, 0, 0});
  std::uint8_t first = 0, last = 0;
  for (int t = 0; t < 10; ++t) {
    const Fused f = fuseOne(fusion, scan, 0.4f, 0.3f);
    EXPECT_EQ(f.label, label::make(label::kMoving)) << "scan " << t;
    (t == 0 ? first : last) = f.probability;
  }
  EXPECT_GT(last, first);
  TemporalFusion other(SensorModel::os1_64());
  for (int t = 0; t < 10; ++t)
    EXPECT_EQ(fuseOne(other, scan, 0.2f, 0.3f).label, label::make(label::kStatic)) << "scan " << t;
}

/// The labels of a place whose network probabilities over the scans are `p`, fused forwards and
/// then backwards and combined, as infer does offline.
std::vector<Label> fusedBothWays(const std::vector<float>& p, float threshold = 0.5f) {
  const Scan scan = scanAt(kPlace, {0, 0, 0});
  const auto n = p.size();
  std::vector<std::vector<std::uint8_t>> own(n), forward(n);
  std::vector<Labels> labels(n);
  TemporalFusion forwards(SensorModel::os1_64()), backwards(SensorModel::os1_64());
  for (std::size_t t = 0; t < n; ++t) {
    own[t] = {storedProbability(p[t]), 0};
    labels[t] = {label::make(p[t] > threshold ? label::kMoving : label::kStatic),
                 label::make(label::kUnlabeled)};
    forward[t] = own[t];
    forwards.fuse(scan, forward[t], labels[t], threshold);
  }
  std::vector<Label> result(n);
  for (std::size_t t = n; t-- > 0;) {
    std::vector<std::uint8_t> backward = own[t];
    Labels backward_labels = labels[t];
    backwards.fuse(scan, backward, backward_labels, threshold);
    backwards.combineDirections(forward[t], own[t], labels[t], threshold);
    EXPECT_EQ(labels[t][1], label::make(label::kUnlabeled)) << "a point without a return stays so";
    result[t] = labels[t][0];
  }
  return result;
}

TEST(TemporalFusionBothWays, TheScansAfterMendWhatTheFirstScanMissed) {
  // Someone starts walking: the network is unsure in the first scan and sure after it. Fused
  // forwards, the first scan has nothing before it and stays static.
  const std::vector<float> p{0.4f, 0.8f, 0.8f, 0.8f};
  const auto both = fusedBothWays(p);
  for (std::size_t t = 0; t < p.size(); ++t)
    EXPECT_EQ(both[t], label::make(label::kMoving)) << "scan " << t;
}

TEST(TemporalFusionBothWays, OneScansFlickerIsOutweighedFromBothSides) {
  const std::vector<float> p{0.1f, 0.1f, 0.9f, 0.1f, 0.1f};
  for (const Label l : fusedBothWays(p)) EXPECT_EQ(l, label::make(label::kStatic));
}

TEST(TemporalFusionBothWays, EachScansOwnEvidenceCountsOnce) {
  // The last scan's fusion backwards is its own evidence alone: combined, it keeps its fusion
  // forwards (and the first scan, whose fusion forwards is its own, its fusion backwards).
  const Scan scan = scanAt(kPlace, {0, 0, 0});
  for (const float own_p : {0.3f, 0.6f, 0.9f}) {
    for (const float fused_p : {0.1f, 0.55f, 0.95f}) {
      TemporalFusion backwards(SensorModel::os1_64());
      const std::vector<std::uint8_t> own{storedProbability(own_p), 0};
      fuseOne(backwards, scan, own_p);  // the last scan: nothing after it
      std::vector<std::uint8_t> forward{storedProbability(fused_p), 0};
      Labels labels{label::make(label::kStatic), label::make(label::kUnlabeled)};
      backwards.combineDirections(forward, own, labels, 0.5f);
      EXPECT_NEAR(forward[0], storedProbability(fused_p), 1) << own_p << " " << fused_p;
      EXPECT_EQ(labels[0], label::make(fused_p > 0.5f ? label::kMoving : label::kStatic));
      EXPECT_EQ(labels[1], label::make(label::kUnlabeled)) << "left out of the fusion";
    }
  }
}

TEST(TemporalFusion, ProbabilitiesOrLabelsThatDoNotMatchTheScanAreRefused) {
  TemporalFusion fusion(SensorModel::os1_64());
  const Scan scan = scanAt(kPlace, {0, 0, 0});
  std::vector<std::uint8_t> probability(1, 0);
  Labels labels(2, label::make(label::kStatic));
  EXPECT_THROW(fusion.fuse(scan, probability, labels, 0.5f), Error);
  // Combined with the scan fused last, whose size it must have.
  fuseOne(fusion, scan, 0.5f);
  std::vector<std::uint8_t> two(2, 0);
  Labels two_labels(2, label::make(label::kStatic));
  EXPECT_NO_THROW(fusion.combineDirections(two, two, two_labels, 0.5f));
  EXPECT_THROW(fusion.combineDirections(two, probability, two_labels, 0.5f), Error);
  Labels one_label(1, label::make(label::kStatic));
  EXPECT_THROW(fusion.combineDirections(two, two, one_label, 0.5f), Error);
}

}  // namespace
}  // namespace dynalabel::learning
