#pragma once
// The k-NN post-processing of RangeNet++ (Milioto et al., 2019), which range-image networks such
// as 3D-MiniNet run after the network: each point takes the vote of the k points nearest to it
// in range among the pixels in a small window around its own. It mends what a projection gets
// wrong: the pixels at an object's rim that mix it with the background, lone false alarms, and
// points whose pixel shows another, closer point. Measured on the carry-over suite with the
// shipped comparing starter it raised the IoU of every sequence by 0.01-0.05.
#include <cstdint>

#include "core/learning/predictor_options.hpp"
#include "core/scan/range_image.hpp"

namespace dynalabel::learning {

/// The largest window PredictorOptions::knn_window may ask for.
constexpr int kMaxKnnWindow = 9;
/// The most voters a point can have: every pixel of the largest window.
constexpr int kMaxKnnVoters = kMaxKnnWindow * kMaxKnnWindow;

/// The pixels whose points vote on the label of the point at (ring, column) with `range`: among
/// the non-empty pixels in the window around it whose range is within `knn_cutoff_m` of the
/// point's, the `knn_k` nearest in range. Writes their row-major indices, in no particular order,
/// into `voters` (room for kMaxKnnVoters) and returns how many (0: none near enough). They depend
/// on the scan alone, so validation finds them once and votes with every threshold it tries.
int knnVoters(const RangeImage& pixels, int ring, int column, float range,
              const PredictorOptions& options, std::int32_t* voters);

/// The moving probability a point is stored with after its `count` voters (knnVoters) voted:
/// each votes moving when its pixel's `probability` is above `threshold`; the point gets their
/// mean probability, kept above `static_up_to` / 255 when most voted moving and at most that
/// otherwise (so its label is the majority's). Without voters it keeps `own`, its pixel's.
float knnVote(const float* probability, const std::int32_t* voters, int count, float own,
              float threshold, int static_up_to);

}  // namespace dynalabel::learning
