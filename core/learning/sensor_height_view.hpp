#pragma once
// A training crop as a sensor mounted higher or lower would have seen it. Moving the sensor up
// does more than lower every point's z: each point is seen under another elevation, so it falls
// on another ring, and near objects move across more rings than far ones. Of a person 2 m away
// an OS1-64 2.2 m high sees only what is above 1.6 m, one 1.5 m high everything above 0.9 m. A
// network trained on a few mounting heights sees the others only this way.
#include <vector>

#include <torch/torch.h>

#include "core/learning/network_input.hpp"

namespace dynalabel::learning {

/// Re-projects a normalized crop ([channels, H, W] image, [1, H, W] mask, [H, W] target) as seen
/// from a sensor `dz_m` metres higher (lower where negative). Every shown point keeps x, y, its
/// intensity and residuals; its z falls by dz, its range and elevation follow, and it moves to
/// the row whose elevation is nearest (each row's elevation is the median of the crop's points
/// in it, rows without points interpolated). Where several points fall on one pixel the nearest
/// is seen; pixels no point falls on, and points beyond the top or bottom row, are empty. A crop
/// with fewer than two rows of points is left as it is.
void viewFromHeight(torch::Tensor& image, torch::Tensor& mask, torch::Tensor& target, float dz_m,
                    const Normalization& n);

/// The elevation (radians) of each row of a normalized crop: the median over its shown points,
/// linear between rows that have some, extended beyond them by the nearest rows' spacing. Empty
/// when fewer than two rows have points.
std::vector<float> rowElevations(const torch::Tensor& image, const torch::Tensor& mask,
                                 const Normalization& n);

}  // namespace dynalabel::learning
