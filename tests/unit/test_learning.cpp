// 3D-MiniNet: module shapes, parameter counts, input encoding, flips, model files.
#include <cmath>
#include <filesystem>
#include <limits>
#include <optional>
#include <sstream>
#include <string>

#include <ATen/CPUGeneratorImpl.h>
#include <gtest/gtest.h>

#include "core/common/error.hpp"
#include "core/learning/batchnorm_statistics.hpp"
#include "core/learning/mininet.hpp"
#include "core/learning/model_file.hpp"
#include "core/learning/network_input.hpp"
#include "core/learning/predictor.hpp"
#include "core/learning/trainer.hpp"
#include "core/learning/training_start.hpp"
#include "core/learning/weight_average.hpp"
#include "tests/support/filled_network.hpp"
#include "tests/support/test_support.hpp"

namespace dynalabel::learning {
namespace {

TEST(NetworkInput, AWrappedCropIsTheRolledSweepsFirstColumns) {
  const torch::Tensor t = torch::arange(2 * 3 * 16, torch::kFloat).reshape({2, 3, 16});
  for (const std::int64_t offset : {0, 5, 12, 15, 16, 21})
    for (const std::int64_t columns : {1, 4, 8, 16})
      EXPECT_TRUE(torch::equal(learning::wrappedCrop(t, offset, columns),
                               t.roll({-offset}, {-1}).narrow(-1, 0, columns)))
          << "offset " << offset << ", " << columns << " columns";
}

TEST(MiniNet, EveryModuleHasTheExpectedShape) {
  torch::NoGradGuard no_grad;
  const torch::Tensor image = torch::randn({2, 5, 64, 512}), mask = torch::ones({2, 1, 64, 512});
  ProjectionModule projection(96, 5);
  projection->eval();
  EXPECT_EQ(projection(image, mask).sizes(), (std::vector<std::int64_t>{2, 96, 16, 128}));
  SeparableBlock block(96, 4);
  block->eval();
  const torch::Tensor features = torch::randn({2, 96, 4, 32});
  EXPECT_EQ(block(features).sizes(), features.sizes());
  Downsample down(96, 96);
  down->eval();
  EXPECT_EQ(down(features).sizes(), (std::vector<std::int64_t>{2, 96, 2, 16}));
  MiniNet3D net(Variant::Tiny);
  net->eval();
  EXPECT_EQ(net(image, mask).sizes(), (std::vector<std::int64_t>{2, 2, 64, 512}));
  EXPECT_EQ(net(torch::randn({1, 5, 64, 2048}), torch::ones({1, 1, 64, 2048})).sizes(),
            (std::vector<std::int64_t>{1, 2, 64, 2048}));
  EXPECT_THROW(net(torch::randn({1, 5, 64, 500}), torch::ones({1, 1, 64, 500})), Error);
}

TEST(MiniNet, ParameterCountsAreCloseToTheReference) {
  const std::pair<Variant, double> reference[] = {
      {Variant::Full, 3.97e6}, {Variant::Small, 1.13e6}, {Variant::Tiny, 0.45e6}};
  for (const auto& [variant, count] : reference) {
    MiniNet3D net(variant);
    const double n = static_cast<double>(net->parameterCount());
    std::cout << toString(variant) << ": " << n / 1e6 << " M parameters (reference " << count / 1e6
              << " M)\n";
    EXPECT_NEAR(n / count, 1.0, 0.1) << toString(variant);
  }
}

Scan smallScan() {
  Scan s = test::makeTestScan(200, 3);
  for (std::size_t i = 0; i < s.size(); ++i) {
    s.ring[i] = static_cast<std::uint16_t>(i % 16);
    s.column[i] = static_cast<std::uint16_t>((i / 16) * 3);
  }
  s.xyz[5].setZero();  // no return
  return s;
}

/// A tiny model of smallScan()'s 16 x 64 range images.
ModelInfo smallModelInfo() {
  ModelInfo info;
  info.variant = Variant::Tiny;
  info.rows = 16;
  info.columns = 64;
  return info;
}

TEST(NetworkInput, EncodesChannelsMaskAndTargets) {
  const Scan s = smallScan();
  const NetworkInput in = makeInput(s, 16, 64, IntensityEncoding::Raw, nullptr);
  EXPECT_EQ(in.image.sizes(), (std::vector<std::int64_t>{5, 16, 64}));
  const int r = s.ring[7], c = s.column[7];
  EXPECT_FLOAT_EQ(in.image[0][r][c].item<float>(), s.xyz[7].x());
  EXPECT_FLOAT_EQ(in.image[4][r][c].item<float>(), s.range(7));
  EXPECT_FLOAT_EQ(in.mask[0][r][c].item<float>(), 1.0f);
  EXPECT_FLOAT_EQ(in.mask[0][s.ring[5]][s.column[5]].item<float>(), 0.0f);
  Labels labels(s.size(), label::make(label::kStatic));
  labels[7] = label::make(label::kMoving, 4);
  labels[8] = label::make(label::kUnlabeled);
  const torch::Tensor t = makeTarget(labels, in.pixels);
  EXPECT_EQ(t[r][c].item<std::int64_t>(), 1);
  EXPECT_EQ(t[s.ring[8]][s.column[8]].item<std::int64_t>(), kIgnore);
  EXPECT_EQ(t[s.ring[9]][s.column[9]].item<std::int64_t>(), 0);
  EXPECT_EQ(t[0][1].item<std::int64_t>(), kIgnore);  // an empty pixel
}

TEST(NetworkInput, ResidualChannelsFollowTheScansOwnAndAreNormalizedToo) {
  const Scan s = smallScan();
  RangeResiduals residuals(2, std::vector<float>(s.size(), 0.0f));
  residuals[0][7] = 0.25f;
  residuals[1][7] = 0.75f;
  const NetworkInput raw = makeInput(s, 16, 64, IntensityEncoding::Raw, nullptr, residuals);
  ASSERT_EQ(raw.image.sizes(), (std::vector<std::int64_t>{7, 16, 64}));
  const int r = s.ring[7], c = s.column[7];
  EXPECT_FLOAT_EQ(raw.image[4][r][c].item<float>(), s.range(7));  // the scan's channels first
  EXPECT_FLOAT_EQ(raw.image[5][r][c].item<float>(), 0.25f);
  EXPECT_FLOAT_EQ(raw.image[6][r][c].item<float>(), 0.75f);
  const Normalization n = estimateNormalization({raw});
  ASSERT_EQ(n.channels(), 7);
  const NetworkInput normalized = makeInput(s, 16, 64, IntensityEncoding::Raw, &n, residuals);
  EXPECT_NEAR(normalized.image[6][r][c].item<float>(), (0.75f - n.mean[6]) / n.std[6], 1e-5);
  // A normalization for the scan alone does not fit, nor does a residual of another scan.
  const Normalization five;
  EXPECT_THROW(makeInput(s, 16, 64, IntensityEncoding::Raw, &five, residuals), Error);
  EXPECT_THROW(makeInput(s, 16, 64, IntensityEncoding::Raw, nullptr, {std::vector<float>(3)}),
               Error);
  EXPECT_THROW(Normalization::fromJson({{"mean", {0, 0, 0, 0, 0, 0}}, {"std", {1, 1, 1, 1, 1}}}),
               Error);
}

TEST(NetworkInput, FlippingMirrorsColumnsNegatesYAndUndoesItself) {
  const Scan s = smallScan();
  NetworkInput raw = makeInput(s, 16, 64, IntensityEncoding::Raw, nullptr);
  const Normalization n = estimateNormalization({raw});
  NetworkInput in = makeInput(s, 16, 64, IntensityEncoding::Raw, &n);
  Labels labels(s.size(), label::make(label::kStatic));
  torch::Tensor image = in.image.clone(), mask = in.mask.clone(),
                target = makeTarget(labels, in.pixels);
  const torch::Tensor image0 = image.clone(), target0 = target.clone();
  flipHorizontally(image, mask, target, n);
  const int r = s.ring[7], c = s.column[7];
  const float y_raw = image[1][r][63 - c].item<float>() * n.std[1] + n.mean[1];
  EXPECT_NEAR(y_raw, -s.xyz[7].y(), 1e-4);
  EXPECT_NEAR(image[0][r][63 - c].item<float>(), image0[0][r][c].item<float>(),
              1e-6);                                                     // x unchanged
  EXPECT_EQ(image[1][s.ring[5]][63 - s.column[5]].item<float>(), 0.0f);  // empty stays empty
  flipHorizontally(image, mask, target, n);
  EXPECT_TRUE(torch::allclose(image, image0, 1e-5, 1e-5));
  EXPECT_TRUE(torch::equal(target, target0));
}

TEST(NetworkInput, ScanRankIntensityIsTheSameForAnyUnitOrGainAndKeepsTheOrder) {
  Scan s = smallScan();
  for (std::size_t i = 0; i < s.size(); ++i)
    s.intensity[i] = static_cast<float>((i * 37) % 101);  // shuffled values with some ties
  s.intensity[11] = s.intensity[12] = 500.0f;             // a tie at the top
  const NetworkInput ranked = makeInput(s, 16, 64, IntensityEncoding::ScanRank, nullptr);
  Scan reflectance = s;  // another writer's units: 0-1 and a different gain
  for (auto& v : reflectance.intensity) v = 0.3f * v / 1000.0f;
  const NetworkInput same = makeInput(reflectance, 16, 64, IntensityEncoding::ScanRank, nullptr);
  EXPECT_TRUE(torch::equal(ranked.image[3], same.image[3]));
  const torch::Tensor shown = ranked.mask[0] > 0.5f;
  EXPECT_GE(ranked.image[3].masked_select(shown).min().item<float>(), 0.0f);
  EXPECT_LT(ranked.image[3].masked_select(shown).min().item<float>(), 0.01f);
  EXPECT_LT(ranked.image[3].masked_select(shown).max().item<float>(), 1.0f);  // the tie shares
  auto at = [&](std::size_t i) { return ranked.image[3][s.ring[i]][s.column[i]].item<float>(); };
  EXPECT_FLOAT_EQ(at(11), at(12));
  for (const std::size_t i : {2, 7, 20, 40})
    for (const std::size_t j : {3, 9, 33, 60}) {
      if (s.intensity[i] < s.intensity[j]) {
        EXPECT_LT(at(i), at(j)) << i << " " << j;
      }
    }
  // The other channels are the raw encoding's.
  const NetworkInput raw = makeInput(s, 16, 64, IntensityEncoding::Raw, nullptr);
  EXPECT_FLOAT_EQ(raw.image[3][s.ring[7]][s.column[7]].item<float>(), s.intensity[7]);
  EXPECT_TRUE(torch::equal(raw.image.narrow(0, 0, 3), ranked.image.narrow(0, 0, 3)));
  EXPECT_EQ(parseIntensityEncoding(toString(IntensityEncoding::ScanRank)),
            IntensityEncoding::ScanRank);
  EXPECT_THROW(parseIntensityEncoding("log"), Error);
}

TEST(NetworkInput, NoIntensityFeedsZeroWhateverTheReturnsSayAndKeepsTheOtherChannels) {
  Scan s = smallScan();
  for (std::size_t i = 0; i < s.size(); ++i) s.intensity[i] = static_cast<float>((i * 37) % 101);
  Scan brighter = s;
  for (auto& v : brighter.intensity) v = 1000.0f - v;  // another order of the materials
  const NetworkInput none = makeInput(s, 16, 64, IntensityEncoding::None, nullptr);
  const NetworkInput other = makeInput(brighter, 16, 64, IntensityEncoding::None, nullptr);
  EXPECT_TRUE(torch::equal(none.image, other.image));
  EXPECT_EQ(none.image[3].abs().max().item<float>(), 0.0f);
  const NetworkInput raw = makeInput(s, 16, 64, IntensityEncoding::Raw, nullptr);
  EXPECT_TRUE(torch::equal(raw.image.narrow(0, 0, 3), none.image.narrow(0, 0, 3)));
  EXPECT_TRUE(torch::equal(raw.image[4], none.image[4]));
  EXPECT_TRUE(torch::equal(raw.mask, none.mask));  // the returns are still shown
  // A constant channel normalizes to 0, not to a division by a zero deviation.
  const Normalization n = estimateNormalization({none});
  EXPECT_GT(n.std[3], 0.0f);
  const NetworkInput normalized = makeInput(s, 16, 64, IntensityEncoding::None, &n);
  EXPECT_EQ(normalized.image[3].abs().max().item<float>(), 0.0f);
  EXPECT_EQ(parseIntensityEncoding(toString(IntensityEncoding::None)), IntensityEncoding::None);
}

/// The raw value of channel `ch` at a pixel of a normalized image.
float rawAt(const torch::Tensor& image, const Normalization& n, int ch, int r, int c) {
  return image[ch][r][c].item<float>() * n.std[ch] + n.mean[ch];
}

TEST(NetworkInput, AugmentationsMoveTheSensorScaleTheSceneAndEmptyPixels) {
  const Scan s = smallScan();
  const Normalization n =
      estimateNormalization({makeInput(s, 16, 64, IntensityEncoding::Raw, nullptr)});
  const NetworkInput in = makeInput(s, 16, 64, IntensityEncoding::Raw, &n);
  const int r = s.ring[7], c = s.column[7], er = s.ring[5], ec = s.column[5];

  torch::Tensor image = in.image.clone();
  shiftHeight(image, in.mask, 0.4f, n);
  EXPECT_NEAR(rawAt(image, n, 2, r, c), s.xyz[7].z() + 0.4f, 1e-4);
  EXPECT_NEAR(rawAt(image, n, 0, r, c), s.xyz[7].x(), 1e-4);
  EXPECT_EQ(image[2][er][ec].item<float>(), 0.0f);  // empty stays empty

  image = in.image.clone();
  scaleScene(image, in.mask, 1.1f, n);
  for (int ch = 0; ch < 3; ++ch)
    EXPECT_NEAR(rawAt(image, n, ch, r, c), 1.1f * s.xyz[7][ch], 1e-4) << ch;
  EXPECT_NEAR(rawAt(image, n, 4, r, c), 1.1f * s.range(7), 1e-4);
  EXPECT_NEAR(rawAt(image, n, 3, r, c), s.intensity[7], 1e-4);  // intensity unchanged
  EXPECT_EQ(image[4][er][ec].item<float>(), 0.0f);

  image = in.image.clone();
  torch::Tensor mask = in.mask.clone();
  torch::Tensor target = makeTarget(Labels(s.size(), label::make(label::kStatic)), in.pixels);
  const double shown = in.mask.sum().item<double>();
  torch::manual_seed(3);
  dropPixels(image, mask, target, 0.3);
  const double kept = mask.sum().item<double>();
  EXPECT_NEAR(kept / shown, 0.7, 0.1);
  const torch::Tensor dropped = (in.mask[0] > 0.5f).logical_and(mask[0] < 0.5f);
  EXPECT_TRUE(image.select(0, 4).masked_select(dropped).eq(0).all().item<bool>());
  EXPECT_TRUE(target.masked_select(dropped).eq(kIgnore).all().item<bool>());
  EXPECT_EQ((target != kIgnore).sum().item<double>(), kept);
  torch::Tensor untouched = in.image.clone(), untouched_mask = in.mask.clone();
  dropPixels(untouched, untouched_mask, target, 0.0);
  EXPECT_TRUE(torch::equal(untouched, in.image));
}

TEST(ModelFile, RoundTripsWeightsAndMetadataAndRejectsFilesThatDoNotFit) {
  test::TempDir tmp;
  MiniNet3D net(Variant::Tiny);
  net->eval();
  ModelInfo info = smallModelInfo();
  info.normalization.mean = {1, 2, 3, 4, 5};
  info.training = {{"epochs", 3}};
  info.class_weights = {0.5f, 2.0f};
  info.intensity = IntensityEncoding::ScanRank;
  info.moving_threshold = 0.35f;
  info.flip_average_threshold = 0.4f;
  const std::string path = (tmp / "m.pt").string();
  saveModel(path, net, info);
  ModelInfo back;
  MiniNet3D loaded = loadModel(path, back);
  loaded->eval();
  EXPECT_EQ(back.variant, Variant::Tiny);
  EXPECT_EQ(back.columns, 64);
  EXPECT_EQ(back.normalization.mean[2], 3.0f);
  EXPECT_EQ(back.training["epochs"], 3);
  EXPECT_EQ(back.class_weights[1], 2.0f);
  EXPECT_EQ(back.intensity, IntensityEncoding::ScanRank);
  EXPECT_EQ(back.moving_threshold, 0.35f);
  EXPECT_EQ(back.flip_average_threshold.value_or(0.0f), 0.4f);
  EXPECT_EQ(back.thresholdFor(true), 0.4f);
  EXPECT_EQ(back.thresholdFor(false), 0.35f);
  torch::NoGradGuard no_grad;
  const torch::Tensor x = torch::randn({1, 5, 16, 64}), m = torch::ones({1, 1, 16, 64});
  EXPECT_TRUE(torch::allclose(net(x, m), loaded(x, m)));

  auto message = [](const std::string& p) {
    ModelInfo i;
    try {
      loadModel(p, i);
    } catch (const Error& e) {
      return std::string(e.what());
    }
    return std::string();
  };
  test::writeText(tmp / "garbage.pt", "not a model");
  EXPECT_NE(message((tmp / "garbage.pt").string()).find("not a model file"), std::string::npos);
  EXPECT_NE(message((tmp / "missing.pt").string()).find("no such model file"), std::string::npos);
  // Weights of a tiny network described as a small one.
  torch::serialize::OutputArchive archive;
  net->save(archive);
  archive.write("dynalabel_metadata",
                c10::IValue(std::string(
                    R"({"format":"dynalabel-3d-mininet","variant":"small","rows":16,"columns":64,)"
                    R"("normalization":{"mean":[0,0,0,0,0],"std":[1,1,1,1,1]}})")));
  archive.save_to((tmp / "wrong.pt").string());
  EXPECT_NE(message((tmp / "wrong.pt").string()).find("do not fit a 'small'"), std::string::npos);
  // A file from before intensity encodings (no entry) fed raw intensity; an unknown one is damage.
  auto withMetadata = [&](const std::string& name, const std::string& extra) {
    torch::serialize::OutputArchive a;
    net->save(a);
    a.write("dynalabel_metadata",
            c10::IValue(R"({"format":"dynalabel-3d-mininet","variant":"tiny","rows":16,)"
                        R"("columns":64,"normalization":{"mean":[0,0,0,0,0],"std":[1,1,1,1,1]})" +
                        extra + "}"));
    a.save_to((tmp / name).string());
    return (tmp / name).string();
  };
  ModelInfo old;
  loadModel(withMetadata("old.pt", ""), old);
  EXPECT_EQ(old.intensity, IntensityEncoding::Raw);
  EXPECT_TRUE(old.residual_offsets.empty());          // from before residuals: the scan alone
  EXPECT_EQ(old.residual_form, ResidualForm::Pixel);  // from before the span
  EXPECT_EQ(old.moving_threshold, 0.5f);              // from before chosen thresholds
  // From before the mirror average had its own: it decides at the plain one.
  ModelInfo plain_only;
  loadModel(withMetadata("plain.pt", R"(,"moving_threshold":0.3)"), plain_only);
  EXPECT_FALSE(plain_only.flip_average_threshold.has_value());
  EXPECT_EQ(plain_only.thresholdFor(true), 0.3f);
  EXPECT_NE(message(withMetadata("mirror.pt", R"(,"flip_average_threshold":0)")).find("mirror"),
            std::string::npos);
  EXPECT_NE(message(withMetadata("word.pt", R"(,"flip_average_threshold":"high")")).find("damaged"),
            std::string::npos);
  EXPECT_NE(message(withMetadata("never.pt", R"(,"moving_threshold":1.5)")).find("threshold"),
            std::string::npos);
  EXPECT_NE(message(withMetadata("short.pt", R"(,"residual_offsets":[1])")).find("normalization"),
            std::string::npos);
  EXPECT_NE(message(withMetadata("odd.pt", R"(,"intensity":"log")")).find("unknown intensity"),
            std::string::npos);
  EXPECT_NE(message(withMetadata("form.pt", R"(,"residual_form":"voxel")")).find("residual form"),
            std::string::npos);
}

TEST(ModelFile, AModelThatComparesScansKeepsItsOffsetsAndItsWiderInput) {
  test::TempDir tmp;
  MiniNet3D net(Variant::Tiny, 7);
  net->eval();
  ModelInfo info = smallModelInfo();
  info.residual_offsets = {1, 3};
  info.residual_form = ResidualForm::Span;
  info.normalization = Normalization::identity(7);
  info.normalization.mean[6] = 0.5f;
  const std::string path = (tmp / "residual.pt").string();
  saveModel(path, net, info);
  ModelInfo back;
  MiniNet3D loaded = loadModel(path, back);
  loaded->eval();
  EXPECT_EQ(back.residual_offsets, (std::vector<int>{1, 3}));
  EXPECT_EQ(back.residual_form, ResidualForm::Span);
  EXPECT_EQ(back.inputChannels(), 7);
  EXPECT_EQ(back.normalization.mean[6], 0.5f);
  torch::NoGradGuard no_grad;
  const torch::Tensor x = torch::randn({1, 7, 16, 64}), m = torch::ones({1, 1, 16, 64});
  EXPECT_TRUE(torch::allclose(net(x, m), loaded(x, m)));
  EXPECT_THROW(loaded(torch::randn({1, 5, 16, 64}), m), Error);  // the scan alone does not fit

  // The predictor needs one residual per offset.
  const Predictor predictor(path);
  const Scan s = smallScan();
  EXPECT_THROW(predictor.predict(s), Error);
  const RangeResiduals residuals(2, std::vector<float>(s.size(), 0.1f));
  EXPECT_EQ(predictor.predict(s, residuals).labels.size(), s.size());
}

TEST(ModelFile, AModelThatComparesByBothFormsTakesTwoChannelsPerEarlierScan) {
  test::TempDir tmp;
  MiniNet3D net(Variant::Tiny, 9);
  ModelInfo info = smallModelInfo();
  info.residual_offsets = {1, 3};
  info.residual_form = ResidualForm::PixelAndSpan;
  info.normalization = Normalization::identity(9);
  EXPECT_EQ(info.inputChannels(), 9);
  const std::string path = (tmp / "both.pt").string();
  saveModel(path, net, info);
  ModelInfo back;
  loadModel(path, back);
  EXPECT_EQ(back.residual_form, ResidualForm::PixelAndSpan);
  EXPECT_EQ(back.inputChannels(), 9);
  const Predictor predictor(path);
  const Scan s = smallScan();
  try {
    predictor.predict(s, RangeResiduals(2, std::vector<float>(s.size(), 0.1f)));
    ADD_FAILURE() << "one channel per earlier scan given to a model that takes two";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("(residual form both, 4 channels); given 2"),
              std::string::npos)
        << e.what();
  }
  const RangeResiduals residuals(4, std::vector<float>(s.size(), 0.1f));
  EXPECT_EQ(predictor.predict(s, residuals).labels.size(), s.size());
}

TEST(ModelFile, CalibrationDividesOutTheLossWeights) {
  const torch::Tensor logits = torch::zeros({1, 2, 2, 3});
  // A network trained with the moving class weighted 4x more than static says "50 %" where the
  // data says 1 in 5 (posterior odds scaled by 4).
  const torch::Tensor p = torch::softmax(calibratedLogits(logits, {0.5f, 2.0f}), 1);
  EXPECT_NEAR(p[0][1][1][2].item<float>(), 0.2f, 1e-6);
  EXPECT_TRUE(torch::allclose(calibratedLogits(logits, {1.0f, 1.0f}), logits));
}

TEST(Trainer, LearningRateFallsAlongACosineToItsFinalFraction) {
  learning::TrainConfig config;
  config.epochs = 11;
  config.learning_rate = 1e-3;
  config.final_learning_rate_fraction = 0.1;
  EXPECT_DOUBLE_EQ(learning::learningRateAt(config, 1), 1e-3);
  EXPECT_NEAR(learning::learningRateAt(config, 6), 0.55e-3, 1e-12);  // half way
  EXPECT_NEAR(learning::learningRateAt(config, 11), 1e-4, 1e-12);
  for (int e = 2; e <= config.epochs; ++e)
    EXPECT_LT(learning::learningRateAt(config, e), learning::learningRateAt(config, e - 1));
  config.final_learning_rate_fraction = 1.0;
  EXPECT_DOUBLE_EQ(learning::learningRateAt(config, 7), 1e-3);
}

TEST(Trainer, WarmUpRisesLinearlyOverItsEpochsThenFollowsTheCosine) {
  learning::TrainConfig config;
  config.epochs = 10;
  config.learning_rate = 1e-3;
  config.warmup_epochs = 1.5;
  const std::size_t steps = 100;  // 150 warm-up steps
  EXPECT_NEAR(learning::learningRateAt(config, 1, 0, steps), 1e-3 / 150.0, 1e-15);
  EXPECT_NEAR(learning::learningRateAt(config, 1, 74, steps), 0.5e-3, 1e-15);
  // In the second epoch the ramp continues towards that epoch's cosine rate.
  EXPECT_NEAR(learning::learningRateAt(config, 2, 24, steps),
              learning::learningRateAt(config, 2) * 125.0 / 150.0, 1e-15);
  EXPECT_DOUBLE_EQ(learning::learningRateAt(config, 2, 49, steps),
                   learning::learningRateAt(config, 2));
  EXPECT_DOUBLE_EQ(learning::learningRateAt(config, 5, 0, steps),
                   learning::learningRateAt(config, 5));
  config.warmup_epochs = 0.0;
  EXPECT_DOUBLE_EQ(learning::learningRateAt(config, 1, 0, steps), 1e-3);
}

TEST(Trainer, ARecordedConfigNamesTheIntensityEncodingEvenBeforeItIsSettled) {
  learning::TrainConfig config;  // a fresh training feeds ranks
  EXPECT_EQ(config.toJson()["intensity"], "scan_rank");
  config.init_from = "starter.pt";  // a fine-tuning feeds what the starting model was fed
  EXPECT_EQ(config.toJson()["intensity"], "the starting model's");
  config.intensity = learning::IntensityEncoding::None;
  EXPECT_EQ(config.toJson()["intensity"], "none");
}

TEST(Trainer, TheResidualFormIsRecordedWhereScansAreComparedAndSettledFromTheStartingModel) {
  learning::TrainConfig config;
  EXPECT_FALSE(config.toJson().contains("residual_form"));  // the scan alone compares nothing
  config.residual_offsets = {1, 3};
  EXPECT_EQ(config.toJson()["residual_form"], "both");  // a fresh training's, the starter's
  EXPECT_EQ(learning::settledConfig(config, nullptr).residual_form, ResidualForm::PixelAndSpan);
  // Fine-tuning compares as the starting model did, unless asked otherwise.
  ModelInfo starting_model = smallModelInfo();
  starting_model.residual_form = ResidualForm::Span;
  config.init_from = "span.pt";
  EXPECT_EQ(config.toJson()["residual_form"], "the starting model's");
  EXPECT_EQ(learning::settledConfig(config, &starting_model).residual_form, ResidualForm::Span);
  config.residual_form = ResidualForm::Pixel;
  EXPECT_EQ(config.toJson()["residual_form"], "pixel");
  EXPECT_EQ(learning::settledConfig(config, &starting_model).residual_form, ResidualForm::Pixel);
  config.residual_form = ResidualForm::Span;
  EXPECT_EQ(learning::settledConfig(config, nullptr).residual_form, ResidualForm::Span);
}

TEST(Trainer, SettlesTheIntensityAsTheResidualForm) {
  learning::TrainConfig config;
  EXPECT_EQ(learning::settledConfig(config, nullptr).intensity, learning::kFreshTrainingIntensity);
  ModelInfo starting_model = smallModelInfo();
  starting_model.intensity = learning::IntensityEncoding::None;
  EXPECT_EQ(learning::settledConfig(config, &starting_model).intensity,
            learning::IntensityEncoding::None);
  config.intensity = learning::IntensityEncoding::Raw;
  EXPECT_EQ(learning::settledConfig(config, &starting_model).intensity,
            learning::IntensityEncoding::Raw);
}

/// What checkContinuable says refusing `starting` for `config` ("" when it accepts).
std::string refusalOf(const learning::TrainConfig& config, const ModelInfo& starting) {
  try {
    learning::checkContinuable(config, starting);
  } catch (const Error& e) {
    return e.what();
  }
  return "";
}

TEST(Trainer, RefusesToContinueAModelWithOtherSettingsThanTheConfigNames) {
  learning::TrainConfig config;
  config.variant = smallModelInfo().variant;
  config.init_from = "starter.pt";
  ModelInfo starting_model = smallModelInfo();
  starting_model.intensity = learning::IntensityEncoding::None;
  EXPECT_EQ(refusalOf(config, starting_model), "");
  config.intensity = learning::IntensityEncoding::ScanRank;
  EXPECT_NE(refusalOf(config, starting_model).find("needs the same (--intensity none)"),
            std::string::npos);
  config.intensity.reset();
  config.residual_offsets = {1};
  EXPECT_NE(refusalOf(config, starting_model).find("the same residual offsets"), std::string::npos);
  starting_model.residual_offsets = {1};
  starting_model.residual_form = ResidualForm::Span;
  config.residual_form = ResidualForm::Pixel;
  EXPECT_NE(refusalOf(config, starting_model).find("needs the same (--residual-form span)"),
            std::string::npos);
  config.residual_form.reset();
  EXPECT_EQ(refusalOf(config, starting_model), "");
  config.variant = Variant::Small;
  EXPECT_NE(refusalOf(config, starting_model).find("is a 'tiny' model"), std::string::npos);
}

/// Eight 16 x 64 scans whose points on one side move; a training of them with every random
/// draw in use (flips, crops, height, scale, emptied pixels).
ScanSource smallTrainingSource() {
  ScanSource source;
  source.size = 8;
  source.rows = 16;
  source.columns = 64;
  source.read = [](std::size_t k) -> std::optional<LabelledScan> {
    LabelledScan s{smallScan(), {}, {}};
    for (auto& p : s.scan.xyz) p.z() += 0.05 * static_cast<double>(k);
    s.labels.assign(s.scan.size(), label::make(label::kStatic));
    for (std::size_t i = 0; i < s.scan.size(); ++i)
      if (s.scan.column[i] < 12) s.labels[i] = label::make(label::kMoving, 1);
    return s;
  };
  return source;
}

TrainConfig smallTraining() {
  TrainConfig config;
  config.variant = Variant::Tiny;
  config.epochs = 3;
  config.batch = 2;
  config.crop_columns = 32;
  config.crops_per_scan = 2;
  config.threads = 1;
  config.seed = 5;
  config.intensity = IntensityEncoding::None;
  config.pixel_dropout = 0.3;
  return config;
}

/// The model files hold the same weights and batch-norm statistics.
void expectSameWeights(const std::string& a_file, const std::string& b_file) {
  ModelInfo info;
  const MiniNet3D a = loadModel(a_file, info), b = loadModel(b_file, info);
  const auto pa = a->named_parameters(), pb = b->named_parameters();
  ASSERT_EQ(pa.size(), pb.size());
  for (const auto& item : pa) EXPECT_TRUE(torch::equal(item.value(), pb[item.key()])) << item.key();
  const auto ba = a->named_buffers(), bb = b->named_buffers();
  for (const auto& item : ba) EXPECT_TRUE(torch::equal(item.value(), bb[item.key()])) << item.key();
}

/// Whether the two networks hold the same weights.
bool sameParameters(const MiniNet3D& a, const MiniNet3D& b) {
  const auto pb = b->named_parameters();
  for (const auto& item : a->named_parameters())
    if (!torch::equal(item.value(), pb[item.key()])) return false;
  return true;
}

/// The small training run through without a checkpoint, into `tmp`/whole.pt.
std::string trainUninterrupted(const test::TempDir& tmp, TrainConfig config) {
  config.resume = false;
  const std::string whole = (tmp / "whole.pt").string();
  trainModel(smallTrainingSource(), {}, config, whole, {});
  return whole;
}

TEST(Trainer, RefusesScansWhoseResidualsWereTakenByAnotherFormThanItCompares) {
  test::TempDir tmp;
  ScanSource source = smallTrainingSource();
  source.residual_form = ResidualForm::Pixel;
  TrainConfig config = smallTraining();
  config.residual_offsets = {1};
  config.residual_form = ResidualForm::Span;
  try {
    trainModel(source, {}, config, (tmp / "m.pt").string(), {});
    ADD_FAILURE() << "trained on residuals of another form";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("the scans were compared by the pixel's residuals, the "
                                         "training compares by the span's residuals"),
              std::string::npos)
        << e.what();
  }
  EXPECT_FALSE(std::filesystem::exists(tmp / "m.pt"));
}

TEST(Trainer, ARunInterruptedAndResumedEndsWithTheWeightsOfOneThatWasNot) {
  test::TempDir tmp;
  const ScanSource source = smallTrainingSource();
  TrainConfig config = smallTraining();
  const std::string whole = trainUninterrupted(tmp, config);

  // Cancelled in its last epoch, after the second epoch's checkpoint; then asked again.
  const std::string resumed = (tmp / "resumed.pt").string();
  config.resume = true;
  jobs::CancelToken cancel;
  const jobs::JobContext stop_in_last_epoch(
      [&](const jobs::Progress& p) {
        if (p.stage == "epoch 3/3") cancel.cancel();
      },
      cancel);
  EXPECT_THROW(trainModel(source, {}, config, resumed, {}, stop_in_last_epoch), Cancelled);
  ASSERT_TRUE(std::filesystem::exists(resumed + ".checkpoint"));
  const TrainReport report = trainModel(source, {}, config, resumed, {});
  EXPECT_EQ(report.resumed_from_epoch, 2);
  expectSameWeights(whole, resumed);
}

/// smallTrainingSource's scans with nothing moving.
ScanSource nothingMovingSource() {
  ScanSource source = smallTrainingSource();
  source.read = [read = source.read](std::size_t k) {
    std::optional<LabelledScan> s = read(k);
    if (s) s->labels.assign(s->scan.size(), label::make(label::kStatic));
    return s;
  };
  return source;
}

/// The weights (and batch-norm statistics) the checkpoint at `path` holds, read into `net`.
void readCheckpointInto(const std::string& path, MiniNet3D& net) {
  torch::serialize::InputArchive archive;
  archive.load_from(path);
  net->load(archive);
}

// A model that learnt to find smallTrainingSource's moving side, fine-tuned to call nothing
// moving and validated on that side: it forgets the side with every epoch, so an early epoch
// validates best, and the run must write that epoch's weights, not the last.
TEST(Trainer, KeepingTheBestEpochWritesTheWeightsTheRunHadAfterIt) {
  test::TempDir tmp;
  const ScanSource val = smallTrainingSource();
  TrainConfig config = smallTraining();
  config.epochs = 8;
  config.learning_rate = 0.003;
  config.seed = 11;
  config.resume = false;
  const std::string start = (tmp / "start.pt").string();
  const TrainReport learnt = trainModel(smallTrainingSource(), val, config, start, {});
  ASSERT_GT(learnt.threshold_val.iou, 0.3) << "the starting model finds the moving side";

  config.init_from = start;
  config.epochs = 4;
  config.learning_rate = 0.0003;
  // With no moving point to learn from, class weighting would weigh the moving class as though
  // it had one.
  config.class_weighting = false;
  const std::string last = (tmp / "last.pt").string();
  const TrainReport plain = trainModel(nothingMovingSource(), val, config, last, {});
  EXPECT_EQ(plain.best_epoch.epoch, 0);
  config.keep_best_epoch = true;
  const std::string best = (tmp / "best.pt").string();
  const TrainReport kept = trainModel(nothingMovingSource(), val, config, best, {});
  // Keeping it changes nothing of the training itself.
  ASSERT_EQ(kept.epochs.size(), plain.epochs.size());
  int expected = 0;
  double top = -1.0;
  for (std::size_t i = 0; i < kept.epochs.size(); ++i) {
    EXPECT_EQ(kept.epochs[i].train_loss, plain.epochs[i].train_loss);
    EXPECT_EQ(kept.epochs[i].val.iou, plain.epochs[i].val.iou);
    if (kept.epochs[i].val.iou >= top) {
      top = kept.epochs[i].val.iou;
      expected = kept.epochs[i].epoch;
    }
  }
  EXPECT_EQ(kept.best_epoch.epoch, expected);
  EXPECT_EQ(kept.best_epoch.val.iou, top);
  ASSERT_LT(kept.best_epoch.epoch, config.epochs) << "the model forgets what it validates on";
  ModelInfo info;
  MiniNet3D written = loadModel(best, info);
  EXPECT_EQ(info.training["best_epoch"]["epoch"], kept.best_epoch.epoch);
  EXPECT_EQ(info.training["best_epoch"]["val_iou"], kept.best_epoch.val.iou);
  EXPECT_FALSE(sameParameters(written, loadModel(last, info)));

  // Its weights are those a run stopped in the next epoch left in its checkpoint; resumed, that
  // run writes them too.
  const std::string stopped = (tmp / "stopped.pt").string();
  config.resume = true;
  const std::string next_epoch =
      "epoch " + std::to_string(kept.best_epoch.epoch + 1) + "/" + std::to_string(config.epochs);
  jobs::CancelToken cancel;
  const jobs::JobContext stop_in_next_epoch(
      [&](const jobs::Progress& p) {
        if (p.stage == next_epoch) cancel.cancel();
      },
      cancel);
  EXPECT_THROW(trainModel(nothingMovingSource(), val, config, stopped, {}, stop_in_next_epoch),
               Cancelled);
  MiniNet3D after_best = loadModel(last, info);
  readCheckpointInto(stopped + ".checkpoint", after_best);
  EXPECT_TRUE(sameParameters(written, after_best));
  const auto written_buffers = written->named_buffers();
  for (const auto& item : after_best->named_buffers())
    EXPECT_TRUE(torch::equal(item.value(), written_buffers[item.key()])) << item.key();
  const TrainReport resumed = trainModel(nothingMovingSource(), val, config, stopped, {});
  EXPECT_EQ(resumed.resumed_from_epoch, kept.best_epoch.epoch);
  EXPECT_EQ(resumed.best_epoch.epoch, kept.best_epoch.epoch);
  expectSameWeights(best, stopped);
}

TEST(Trainer, KeepingTheBestEpochNeedsValidationScansAndNoWeightAverage) {
  test::TempDir tmp;
  TrainConfig config = smallTraining();
  config.epochs = 2;
  config.keep_best_epoch = true;
  const auto refusal = [&](const ScanSource& val) {
    try {
      trainModel(smallTrainingSource(), val, config, (tmp / "m.pt").string(), {});
    } catch (const Error& e) {
      return std::string(e.what());
    }
    return std::string();
  };
  EXPECT_NE(refusal({}).find("keeping the best epoch needs validation sets"), std::string::npos);
  config.average_last_epochs = 1;
  EXPECT_NE(refusal(smallTrainingSource()).find("not both"), std::string::npos);
  EXPECT_FALSE(std::filesystem::exists(tmp / "m.pt"));
}

TEST(Trainer, ACheckpointThatFailsPartwayIsIgnoredAndTheRunStartsOverAsIfThereWereNone) {
  test::TempDir tmp;
  const ScanSource source = smallTrainingSource();
  TrainConfig config = smallTraining();
  const std::string whole = trainUninterrupted(tmp, config);

  // A checkpoint of this training whose weights read (the trained ones) but that has no
  // optimizer: an older or damaged file. Its weights must not be where the run starts.
  const std::string again = (tmp / "again.pt").string();
  {
    ModelInfo info;
    const MiniNet3D trained = loadModel(whole, info);
    torch::serialize::OutputArchive archive;
    trained->save(archive);
    archive.write("config", c10::IValue(config.toJson().dump()));
    archive.write("epoch", c10::IValue(std::int64_t{1}));
    archive.save_to(again + ".checkpoint");
  }
  config.resume = true;
  const TrainReport report = trainModel(source, {}, config, again, {});
  EXPECT_EQ(report.resumed_from_epoch, 0);
  EXPECT_EQ(report.epochs.size(), 3u);
  expectSameWeights(whole, again);
}

// A checkpoint keeps the epochs' reports as JSON text, which writes a NaN (a loss that
// diverged) as null: it reads back as NaN, the other fields as written.
TEST(Trainer, AnEpochReportReadsBackAsWrittenEvenWithALossThatDiverged) {
  EpochReport e;
  e.epoch = 4;
  e.train_loss = std::numeric_limits<double>::quiet_NaN();
  e.val = {0.5, 0.625, 0.75};
  e.seconds = 2.5;
  e.elapsed_seconds = 9.0;
  const nlohmann::json written = nlohmann::json::parse(epochsToJson({e}).dump())[0];
  EXPECT_TRUE(written["train_loss"].is_null());
  const EpochReport back = epochFromJson(written);
  EXPECT_EQ(back.epoch, 4);
  EXPECT_TRUE(std::isnan(back.train_loss));
  EXPECT_EQ(back.val.iou, 0.5);
  EXPECT_EQ(back.val.precision, 0.625);
  EXPECT_EQ(back.val.recall, 0.75);
  EXPECT_EQ(back.seconds, 2.5);
  EXPECT_EQ(back.elapsed_seconds, 9.0);
}

// Validated on two sets, a training scores each set as a training validated on it alone would,
// epoch by epoch (validation draws nothing at random, so the runs train alike), and reports
// each set's labelled scans and score at the written threshold, in its report and model file.
TEST(Trainer, ScoresEachValidationSetAsIfItWereTheOnlyOne) {
  test::TempDir tmp;
  const TrainConfig config = smallTraining();
  // Scans 0-3 are set "side" (one side moves), 4-7 set "still" (nothing moves); scan 7 has no
  // labels.
  ScanSource both = smallTrainingSource();
  both.set_names = {"side", "still"};
  both.set_of = {0, 0, 0, 0, 1, 1, 1, 1};
  const ScanSource still_source = nothingMovingSource();
  both.read = [side = both.read, still = still_source.read](std::size_t k) {
    return k < 4 ? side(k) : k == 7 ? std::nullopt : still(k);
  };
  const auto alone = [&](std::size_t from, std::size_t count) {
    ScanSource one = both;
    one.size = count;
    one.set_names.clear();
    one.set_of.clear();
    one.read = [read = both.read, from](std::size_t k) { return read(from + k); };
    return one;
  };
  const TrainReport pooled =
      trainModel(smallTrainingSource(), both, config, (tmp / "both.pt").string(), {});
  const TrainReport side =
      trainModel(smallTrainingSource(), alone(0, 4), config, (tmp / "side.pt").string(), {});
  const TrainReport still =
      trainModel(smallTrainingSource(), alone(4, 4), config, (tmp / "still.pt").string(), {});
  ASSERT_EQ(pooled.epochs.size(), side.epochs.size());
  for (std::size_t e = 0; e < pooled.epochs.size(); ++e) {
    ASSERT_EQ(pooled.epochs[e].val_by_set.size(), 2u);
    EXPECT_EQ(pooled.epochs[e].train_loss, side.epochs[e].train_loss);
    EXPECT_DOUBLE_EQ(pooled.epochs[e].val_by_set[0].iou, side.epochs[e].val.iou);
    EXPECT_DOUBLE_EQ(pooled.epochs[e].val_by_set[0].recall, side.epochs[e].val.recall);
    EXPECT_DOUBLE_EQ(pooled.epochs[e].val_by_set[1].precision, still.epochs[e].val.precision);
    EXPECT_DOUBLE_EQ(pooled.epochs[e].val_by_set[1].iou, still.epochs[e].val.iou);
    // A source without set names is scored only as a whole.
    EXPECT_TRUE(side.epochs[e].val_by_set.empty());
  }
  // At the written threshold the set where something moves is found, and the one where
  // nothing does gets false alarms (IoU 0) that pull the pooled figure below the first set's.
  ASSERT_EQ(pooled.val_set_scores.size(), 2u);
  EXPECT_GT(pooled.val_set_scores[0].val.iou, pooled.threshold_val.iou);
  EXPECT_EQ(pooled.val_set_scores[1].val.iou, 0.0);
  EXPECT_EQ(pooled.val_set_scores[0].name, "side");
  EXPECT_EQ(pooled.val_set_scores[0].scans, 4u);
  EXPECT_EQ(pooled.val_set_scores[1].name, "still");
  EXPECT_EQ(pooled.val_set_scores[1].scans, 3u);
  EXPECT_EQ(pooled.val_scans, 7u);
  EXPECT_TRUE(side.val_set_scores.empty());

  // The record: each set at the written threshold, in the model file as in the report, and the
  // epochs' scores by set read back from it (a resumed run's history).
  ModelInfo info;
  loadModel((tmp / "both.pt").string(), info);
  const nlohmann::json recorded = info.training["val_set_scores"];
  ASSERT_EQ(recorded.size(), 2u);
  EXPECT_EQ(recorded[1]["name"], "still");
  EXPECT_EQ(recorded[1]["scans"], 3);
  EXPECT_EQ(recorded[0]["val_iou"], pooled.val_set_scores[0].val.iou);
  const EpochReport last = epochFromJson(info.training["epochs"].back());
  ASSERT_EQ(last.val_by_set.size(), 2u);
  EXPECT_EQ(last.val_by_set[0].iou, pooled.epochs.back().val_by_set[0].iou);
  EXPECT_EQ(last.val_by_set[1].recall, pooled.epochs.back().val_by_set[1].recall);

  // Sets named for some scans only, or a scan of a set not named, are a caller's mistake.
  ScanSource wrong = both;
  wrong.set_of.pop_back();
  EXPECT_THROW(trainModel(smallTrainingSource(), wrong, config, (tmp / "w.pt").string(), {}),
               std::invalid_argument);
  wrong.set_of = {0, 0, 0, 0, 1, 1, 1, 2};
  EXPECT_THROW(trainModel(smallTrainingSource(), wrong, config, (tmp / "w.pt").string(), {}),
               std::invalid_argument);
}

// A fine-tuning without validation scans keeps both thresholds of the model it starts from, the
// plain one and the mirror average's; one with validation scans chooses both anew.
TEST(Trainer, ThresholdsComeFromTheValidationScansOrElseFromTheStartingModel) {
  test::TempDir tmp;
  TrainConfig config = smallTraining();
  config.epochs = 1;
  const std::string start = trainUninterrupted(tmp, config);
  ModelInfo info;
  MiniNet3D net = loadModel(start, info);
  EXPECT_FALSE(info.flip_average_threshold.has_value());  // from scratch, without validation
  info.moving_threshold = 0.33f;  // neither on the grid a validation chooses from
  info.flip_average_threshold = 0.31f;
  saveModel(start, net, info);

  config.init_from = start;
  config.resume = false;
  const std::string tuned = (tmp / "tuned.pt").string();
  trainModel(smallTrainingSource(), {}, config, tuned, {});
  ModelInfo tuned_info;
  loadModel(tuned, tuned_info);
  EXPECT_EQ(tuned_info.moving_threshold, 0.33f);
  EXPECT_EQ(tuned_info.flip_average_threshold.value_or(0.0f), 0.31f);

  const std::string validated = (tmp / "validated.pt").string();
  const TrainReport report =
      trainModel(smallTrainingSource(), smallTrainingSource(), config, validated, {});
  ModelInfo validated_info;
  loadModel(validated, validated_info);
  EXPECT_EQ(validated_info.moving_threshold, report.moving_threshold);
  EXPECT_EQ(validated_info.flip_average_threshold.value_or(0.0f), report.flip_average_threshold);
  const auto onTheGrid = [](float t) {
    return std::abs(t * 20.0f - std::round(t * 20.0f)) < 1e-4f;
  };
  EXPECT_TRUE(onTheGrid(report.moving_threshold)) << report.moving_threshold;
  EXPECT_TRUE(onTheGrid(report.flip_average_threshold)) << report.flip_average_threshold;
  const nlohmann::json recorded = thresholdToJson(report);
  EXPECT_EQ(recorded["flip_average"]["value"], report.flip_average_threshold);
  EXPECT_EQ(recorded["flip_average"]["val_iou"], report.flip_average_threshold_val.iou);
}

TEST(Trainer, TheHeightJitterReprojectsTheCropsWhenAskedTo) {
  test::TempDir tmp;
  TrainConfig config = smallTraining();
  config.epochs = 1;
  config.resume = false;
  config.pixel_dropout = 0.0;
  std::vector<MiniNet3D> trained;
  for (const bool reprojects : {false, true}) {
    config.height_jitter_reprojects = reprojects;
    const std::string out = (tmp / (reprojects ? "reprojected.pt" : "shifted.pt")).string();
    trainModel(smallTrainingSource(), {}, config, out, {});
    ModelInfo info;
    trained.push_back(loadModel(out, info));
    EXPECT_EQ(info.training["config"]["height_jitter_reprojects"], reprojects);
  }
  // The same draws, other crops: other weights.
  EXPECT_FALSE(sameParameters(trained[0], trained[1]));
}

TEST(Trainer, TheLovaszLossJoinsTheCrossEntropyWhenWeighted) {
  test::TempDir tmp;
  TrainConfig config = smallTraining();
  config.epochs = 1;
  config.resume = false;
  // Unused, it is not recorded: a checkpoint from before the option still resumes. So too the
  // pose noise of the residuals (recorded when used: tests/e2e/test_cli_learning.cpp).
  EXPECT_FALSE(config.toJson().contains("lovasz_weight"));
  EXPECT_FALSE(config.toJson().contains("residual_pose_noise_m"));
  EXPECT_FALSE(config.toJson().contains("residual_pose_noise_deg"));
  std::vector<MiniNet3D> trained;
  for (const double weight : {0.0, 1.0}) {
    config.lovasz_weight = weight;
    const std::string out = (tmp / (weight > 0 ? "lovasz.pt" : "cross-entropy.pt")).string();
    const TrainReport report = trainModel(smallTrainingSource(), {}, config, out, {});
    ModelInfo info;
    trained.push_back(loadModel(out, info));
    EXPECT_EQ(info.training["config"].value("lovasz_weight", 0.0), weight);
    EXPECT_TRUE(std::isfinite(report.epochs.back().train_loss));
  }
  // The same draws, another loss: other weights.
  EXPECT_FALSE(sameParameters(trained[0], trained[1]));
}

TEST(BatchNormStatistics, AreThePlainAverageOfTheBatchesAndTouchNothingElse) {
  torch::nn::Sequential net(torch::nn::Conv2d(torch::nn::Conv2dOptions(1, 2, 1)),
                            torch::nn::BatchNorm2d(2));
  auto* norm = net[1]->as<torch::nn::BatchNorm2dImpl>();
  net->eval();
  const torch::Tensor weights_before = net[0]->as<torch::nn::Conv2dImpl>()->weight.clone();
  torch::manual_seed(3);
  std::vector<torch::Tensor> batches;
  for (int b = 0; b < 5; ++b) batches.push_back(torch::randn({3, 1, 4, 8}) * (b + 1) + 2.0 * b);
  std::size_t next = 0;
  at::Generator generator = at::detail::getDefaultCPUGenerator();
  const torch::Tensor generator_state = generator.get_state();
  const torch::Tensor drawn_next = torch::rand({4});
  generator.set_state(generator_state);
  recalibrateBatchNorm(*net, 5, 11,
                       [&] { net->forward(batches[next++] + 0.0 * torch::rand({1})); });
  ASSERT_EQ(next, 5u);
  // What the batches drew from torch's generator is not missing from the draws that follow.
  EXPECT_TRUE(torch::equal(torch::rand({4}), drawn_next));
  // The mean and the unbiased variance of each batch's features, averaged with equal weights.
  torch::Tensor mean = torch::zeros({2}), variance = torch::zeros({2});
  {
    torch::NoGradGuard no_gradients;
    for (const auto& batch : batches) {
      const torch::Tensor features = net[0]->as<torch::nn::Conv2dImpl>()->forward(batch);
      mean += features.mean({0, 2, 3}) / 5.0;
      variance += features.transpose(0, 1).reshape({2, -1}).var(1) / 5.0;
    }
  }
  EXPECT_TRUE(torch::allclose(norm->running_mean, mean, 1e-5, 1e-5)) << norm->running_mean;
  EXPECT_TRUE(torch::allclose(norm->running_var, variance, 1e-4, 1e-5)) << norm->running_var;
  // With libtorch's moving average (momentum 0.1) the last batches would weigh most.
  EXPECT_EQ(norm->options.momentum(), c10::optional<double>(0.1));
  EXPECT_FALSE(net->is_training());
  EXPECT_TRUE(torch::equal(net[0]->as<torch::nn::Conv2dImpl>()->weight, weights_before));
  // A forward pass that fails leaves the momentum and the mode as they were.
  net->train();
  EXPECT_THROW(recalibrateBatchNorm(*net, 2, 11, [] { throw std::runtime_error("stop"); }),
               std::runtime_error);
  EXPECT_EQ(norm->options.momentum(), c10::optional<double>(0.1));
  EXPECT_TRUE(net->is_training());
  // Batches drawn from torch's generator give the same statistics for the same seed, whatever
  // was drawn before (a resumed training has drawn nothing), and others for another seed.
  const auto statistics = [&](std::uint64_t seed) {
    recalibrateBatchNorm(*net, 3, seed, [&] { net->forward(torch::rand({3, 1, 4, 8})); });
    return norm->running_mean.clone();
  };
  const torch::Tensor first = statistics(5);
  torch::rand({100});
  EXPECT_TRUE(torch::equal(statistics(5), first));
  EXPECT_FALSE(torch::equal(statistics(6), first));
}

TEST(WeightAverage, IsTheMeanOfTheAddedWeightsAndSurvivesACheckpoint) {
  const auto network = test::filledNetwork;
  WeightAverage average;
  EXPECT_EQ(average.count(), 0);
  for (float value : {1.0f, 2.0f, 6.0f}) average.add(*network(value));
  EXPECT_EQ(average.count(), 3);
  torch::nn::Sequential target = network(-1.0f);
  average.copyTo(*target);
  for (const auto& p : target->parameters())
    EXPECT_TRUE(torch::allclose(p, torch::full_like(p, 3.0f))) << p;
  // The batch normalizations' statistics are not weights: they are recomputed, not averaged.
  auto* norm = target[1]->as<torch::nn::BatchNorm2dImpl>();
  EXPECT_TRUE(torch::equal(norm->running_mean, torch::full({2}, -1.0f)));

  // A resumed training goes on adding to the mean it left off with.
  torch::serialize::OutputArchive out;
  average.save(out, "average");
  std::stringstream stored;
  out.save_to(stored);
  torch::serialize::InputArchive in;
  in.load_from(stored);
  WeightAverage resumed;
  ASSERT_TRUE(resumed.load(in, "average", *target));
  EXPECT_EQ(resumed.count(), 3);
  resumed.add(*network(7.0f));
  resumed.copyTo(*target);
  for (const auto& p : target->parameters())
    EXPECT_TRUE(torch::allclose(p, torch::full_like(p, 4.0f))) << p;
  // A checkpoint without an average (written before any epoch was averaged, or by an older
  // version) gives none; a network of another shape is refused.
  torch::serialize::OutputArchive none;
  none.write("epoch", c10::IValue(std::int64_t{1}));
  std::stringstream empty;
  none.save_to(empty);
  torch::serialize::InputArchive without;
  without.load_from(empty);
  EXPECT_FALSE(resumed.load(without, "average", *target));
  EXPECT_EQ(resumed.count(), 0);
  WeightAverage other;
  other.add(*network(1.0f));
  torch::nn::Sequential wider(torch::nn::Conv2d(torch::nn::Conv2dOptions(1, 3, 1)));
  EXPECT_THROW(other.copyTo(*wider), std::invalid_argument);
  EXPECT_THROW(other.add(*wider), std::invalid_argument);
}

TEST(Predictor, LabelsEveryPointWithAProbability) {
  test::TempDir tmp;
  MiniNet3D net(Variant::Tiny);
  ModelInfo info = smallModelInfo();
  saveModel((tmp / "m.pt").string(), net, info);
  const Scan s = smallScan();
  for (bool knn : {false, true}) {
    std::size_t moving_before = s.size();
    for (float threshold : {0.2f, 0.5f, 0.8f}) {  // a lower threshold finds at least as many
      PredictorOptions o;
      o.knn = knn;
      o.moving_threshold = threshold;
      const Predictor predictor((tmp / "m.pt").string(), o);
      const Prediction p = predictor.predict(s);
      ASSERT_EQ(p.labels.size(), s.size());
      EXPECT_EQ(label::classOf(p.labels[5]), label::kUnlabeled);  // no return
      std::size_t moving = 0;
      for (std::size_t i = 0; i < s.size(); ++i) {
        if (i == 5) continue;
        moving += label::isMoving(p.labels[i]);
        EXPECT_EQ(label::isMoving(p.labels[i]), p.probability[i] / 255.0f > threshold)
            << i << " at " << threshold << (knn ? " with k-NN" : "");
      }
      EXPECT_LE(moving, moving_before) << threshold;
      moving_before = moving;
    }
  }
}

// Averaged with its mirror image, a prediction does not depend on which way the sensor turned:
// the mirrored scan gets the mirrored probabilities. An untrained network alone does not.
TEST(Predictor, FlipAveragingGivesTheMirroredScanTheSameProbabilities) {
  test::TempDir tmp;
  torch::manual_seed(5);
  MiniNet3D net(Variant::Tiny);
  const ModelInfo info = smallModelInfo();
  saveModel((tmp / "m.pt").string(), net, info);
  const Scan s = smallScan();
  Scan mirrored = s;
  for (std::size_t i = 0; i < s.size(); ++i) {
    mirrored.xyz[i].y() = -s.xyz[i].y();
    mirrored.column[i] = static_cast<std::uint16_t>(info.columns - 1 - s.column[i]);
  }
  const auto largestDifference = [&](bool flip_average) {
    PredictorOptions o;
    o.flip_average = flip_average;
    const Predictor predictor((tmp / "m.pt").string(), o);
    const Prediction a = predictor.predict(s), b = predictor.predict(mirrored);
    int largest = 0;
    for (std::size_t i = 0; i < s.size(); ++i)
      largest = std::max(largest, std::abs(int{a.probability[i]} - int{b.probability[i]}));
    return largest;
  };
  EXPECT_LE(largestDifference(true), 1);  // stored x 255: rounding may differ by one
  EXPECT_GT(largestDifference(false), 1);
}

TEST(Predictor, DecidesAtTheModelsOwnThresholdUnlessToldAnother) {
  test::TempDir tmp;
  MiniNet3D net(Variant::Tiny);
  ModelInfo info = smallModelInfo();
  const Scan s = smallScan();
  auto movingPoints = [&](float model_threshold, std::optional<float> asked,
                          bool flip_average = false) {
    info.moving_threshold = model_threshold;
    saveModel((tmp / "m.pt").string(), net, info);
    PredictorOptions o;
    o.moving_threshold = asked;
    o.flip_average = flip_average;
    const Prediction p = Predictor((tmp / "m.pt").string(), o).predict(s);
    return std::count_if(p.labels.begin(), p.labels.end(), label::isMoving);
  };
  const long all_returns = static_cast<long>(s.size()) - 1;
  // An untrained network's probabilities lie strictly between 0.01 and 0.99.
  EXPECT_EQ(movingPoints(0.01f, std::nullopt), all_returns);
  EXPECT_EQ(movingPoints(0.99f, std::nullopt), 0);
  EXPECT_EQ(movingPoints(0.99f, 0.01f), all_returns);
  // Averaged with the mirror image it decides at the threshold chosen so, where the model has one.
  EXPECT_EQ(movingPoints(0.99f, std::nullopt, true), 0);
  info.flip_average_threshold = 0.01f;
  EXPECT_EQ(movingPoints(0.99f, std::nullopt, true), all_returns);
  EXPECT_EQ(movingPoints(0.99f, std::nullopt, false), 0);
  EXPECT_EQ(movingPoints(0.01f, 0.99f, true), 0);  // unless told another
}

}  // namespace
}  // namespace dynalabel::learning
