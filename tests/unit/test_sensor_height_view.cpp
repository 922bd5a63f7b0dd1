// A training crop seen from a sensor mounted higher or lower: points change rows by their new
// elevation, near ones more than far ones, the nearest return of a pixel is seen and points
// beyond the image's rows are gone.
#include <cmath>
#include <utility>

#include <gtest/gtest.h>

#include "core/learning/sensor_height_view.hpp"

namespace dynalabel::learning {
namespace {

constexpr int kRows = 16, kCols = 3, kChannels = 6;  // x, y, z, intensity, range, a residual
constexpr float kDegree = static_cast<float>(M_PI / 180.0);

/// Row r looks 1 degree lower than row r - 1, from +7 down to -8 degrees.
float rowElevation(int r) {
  return (7.0f - static_cast<float>(r)) * kDegree;
}

Normalization someNormalization() {
  Normalization n = Normalization::identity(kChannels);
  n.mean = {1.0f, -0.5f, -0.3f, 0.2f, 8.0f, 0.1f};
  n.std = {4.0f, 3.0f, 0.8f, 0.5f, 5.0f, 0.2f};
  return n;
}

struct Crop {
  torch::Tensor image = torch::zeros({kChannels, kRows, kCols});
  torch::Tensor mask = torch::zeros({1, kRows, kCols});
  torch::Tensor target = torch::full({kRows, kCols}, kIgnore, torch::kLong);
  Normalization n = someNormalization();

  /// A return `horizontal_m` away along column `col`'s azimuth, at row `row`'s elevation.
  void put(int row, int col, float horizontal_m, std::int64_t moving, float residual) {
    const float azimuth = 0.1f * static_cast<float>(col);
    const float z = horizontal_m * std::tan(rowElevation(row));
    const float raw[kChannels] = {horizontal_m * std::cos(azimuth),
                                  horizontal_m * std::sin(azimuth),
                                  z,
                                  0.7f,
                                  std::hypot(horizontal_m, z),
                                  residual};
    for (int ch = 0; ch < kChannels; ++ch) image[ch][row][col] = (raw[ch] - n.mean[ch]) / n.std[ch];
    mask[0][row][col] = 1.0f;
    target[row][col] = moving;
  }
  float raw(int ch, int row, int col) const {
    return image[ch][row][col].item<float>() * n.std[ch] + n.mean[ch];
  }
  bool shown(int row, int col) const { return mask[0][row][col].item<float>() > 0.5f; }
};

/// Column 0: a wall 10 m away in every row; column 1: one 2 m away; column 2: a wall 10 m away
/// with a person 2 m away in rows `person` and `person` + 1.
Crop wallsAndAPerson(int person = 12) {
  Crop c;
  for (int r = 0; r < kRows; ++r) {
    c.put(r, 0, 10.0f, 0, 0.0f);
    c.put(r, 1, 2.0f, 0, 0.0f);
    if (r != person && r != person + 1) c.put(r, 2, 10.0f, 0, 0.0f);
  }
  c.put(person, 2, 2.0f, 1, 0.9f);
  c.put(person + 1, 2, 2.0f, 1, 0.8f);
  return c;
}

TEST(SensorHeightView, RowElevationsAreTheMediansAndFillRowsWithoutPoints) {
  Crop c;
  for (int r : {2, 3, 6, 10}) c.put(r, 0, 5.0f, 0, 0.0f);
  const std::vector<float> e = rowElevations(c.image, c.mask, c.n);
  ASSERT_EQ(e.size(), static_cast<std::size_t>(kRows));
  for (int r = 0; r < kRows; ++r) EXPECT_NEAR(e[r], rowElevation(r), 1e-4) << r;
  Crop one;
  one.put(4, 1, 5.0f, 0, 0.0f);
  EXPECT_TRUE(rowElevations(one.image, one.mask, one.n).empty());
}

TEST(SensorHeightView, NearPointsMoveAcrossMoreRowsThanFarOnesAndKeepTheirOtherChannels) {
  Crop c = wallsAndAPerson();
  const float dz = 0.35f;  // the sensor 35 cm higher
  viewFromHeight(c.image, c.mask, c.target, dz, c.n);
  // A point of row 5 at 10 m: z = 10 tan(2 deg) - 0.35, so about 2 degrees lower: row 7.
  const float z_far = 10.0f * std::tan(rowElevation(5)) - dz;
  const int far_row = static_cast<int>(std::lround(7.0f - std::atan2(z_far, 10.0f) / kDegree));
  EXPECT_EQ(far_row, 7);
  ASSERT_TRUE(c.shown(far_row, 0));
  EXPECT_NEAR(c.raw(2, far_row, 0), z_far, 1e-4);
  EXPECT_NEAR(c.raw(4, far_row, 0), std::hypot(10.0f, z_far), 1e-4);
  EXPECT_NEAR(c.raw(0, far_row, 0), 10.0f, 1e-4);  // x, y and intensity as they were
  EXPECT_NEAR(c.raw(3, far_row, 0), 0.7f, 1e-5);
  // At 2 m the same height is 10 degrees: row 0's point lands on row 10.
  const float z_near = 2.0f * std::tan(rowElevation(0)) - dz;
  const int near_row = static_cast<int>(std::lround(7.0f - std::atan2(z_near, 2.0f) / kDegree));
  EXPECT_EQ(near_row, 10);
  EXPECT_TRUE(c.shown(near_row, 1));
  EXPECT_NEAR(c.raw(2, near_row, 1), z_near, 1e-4);
  // Nothing falls on the top rows any more: they are empty and ignored.
  for (int col = 0; col < kCols; ++col) {
    EXPECT_FALSE(c.shown(0, col));
    EXPECT_EQ(c.target[0][col].item<std::int64_t>(), kIgnore);
  }
  // The near wall's lower rows left the image: fewer points than before.
  EXPECT_LT(c.mask.sum().item<float>(), 3.0f * kRows - 2.0f);
}

TEST(SensorHeightView, APixelShowsTheNearestPointThatFallsOnIt) {
  // The person's points (2 m) cross more rows than the wall's (10 m): seen from lower they climb
  // onto the wall's rows above them, from higher they sink onto those below. Either way each
  // pixel the person reaches shows the person, its target and residual with it.
  for (const auto& [person, dz] : {std::pair{12, -0.2f}, std::pair{3, 0.2f}}) {
    Crop c = wallsAndAPerson(person);
    viewFromHeight(c.image, c.mask, c.target, dz, c.n);
    for (int from : {person, person + 1}) {
      const float z = 2.0f * std::tan(rowElevation(from)) - dz;
      const int to = static_cast<int>(std::lround(7.0f - std::atan2(z, 2.0f) / kDegree));
      ASSERT_GT(std::abs(to - from), 3) << from;  // five or six rows, onto the wall's rows
      ASSERT_TRUE(c.shown(to, 2));
      EXPECT_NEAR(c.raw(4, to, 2), std::hypot(2.0f, z), 1e-4) << from;
      EXPECT_EQ(c.target[to][2].item<std::int64_t>(), 1) << from;
      EXPECT_NEAR(c.raw(5, to, 2), from == person ? 0.9f : 0.8f, 1e-5);
    }
  }
}

TEST(SensorHeightView, NoHeightChangeOrTooFewRowsLeaveTheCropAsItIs) {
  Crop c = wallsAndAPerson();
  const torch::Tensor image = c.image.clone(), mask = c.mask.clone(), target = c.target.clone();
  viewFromHeight(c.image, c.mask, c.target, 0.0f, c.n);
  EXPECT_TRUE(torch::equal(c.image, image));
  EXPECT_TRUE(torch::equal(c.target, target));
  Crop one;
  one.put(4, 1, 5.0f, 1, 0.0f);
  const torch::Tensor single = one.image.clone();
  viewFromHeight(one.image, one.mask, one.target, 0.5f, one.n);
  EXPECT_TRUE(torch::equal(one.image, single));
  EXPECT_TRUE(torch::equal(one.mask, mask.zero_().index_put_({0, 4, 1}, 1.0f)));
}

}  // namespace
}  // namespace dynalabel::learning
