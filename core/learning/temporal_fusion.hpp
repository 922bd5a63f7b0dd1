#pragma once
// Causal fusion of a network's moving probabilities over a sequence, a binary Bayes filter in
// log-odds as 4DMOS (Mersch et al., 2022) fuses its overlapping predictions: each point adds
// its own log-odds to those its place had in the previous scan, in the world frame, so a label
// that flickers from scan to scan follows what most scans said there. The log-odds are clamped,
// as an occupancy map's are (OctoMap: Hornung et al., 2013), so a person who starts or stops
// walking changes label within a few scans.
//
// Offline, where the whole sequence is there, a second filter runs backwards from the last scan
// and the two are combined (a forward-backward smoother: `combineDirections`), so the first
// scans of a sequence and a person who has just started walking get the evidence of the scans
// after them too.
//
// A point's place in the previous scan is the nearest of that scan's points seen from where the
// sensor is now, in the point's pixel and the eight around it (the previous scan projected into
// the current range image, as the range residuals do), and it must lie within a radius.
#include <cstdint>
#include <vector>

#include <Eigen/Core>

#include "core/scan/labels.hpp"
#include "core/scan/scan.hpp"
#include "core/scan/sensor_model.hpp"

namespace dynalabel::learning {

struct TemporalFusionOptions {
  /// A point takes its prior from a point of the previous scan only this close: what a person
  /// walking at 1 m/s moves between two scans at 10 Hz. Farther, the floor under a walker's
  /// feet and whatever stands beside a car lend their static past to what moves.
  float radius_m = 0.10f;
  /// The log-odds, counted from the threshold, stay within those of this probability and its
  /// complement (OctoMap's upper clamp).
  float clamp_probability = 0.97f;
};

class TemporalFusion {
 public:
  explicit TemporalFusion(SensorModel sensor, TemporalFusionOptions options = {});

  /// Fuses the next scan's probabilities (moving x 255, one per point) in place and decides its
  /// labels again at the model's `threshold` (as staticUpTo); the log-odds count from it, so a
  /// probability at the threshold is no evidence either way. Points without a return keep their
  /// label and take no part. The scan must be deskewed; its pose places its points in the world.
  void fuse(const Scan& scan, std::vector<std::uint8_t>& probability, Labels& labels,
            float threshold);

  /// Combines the scan fused last, in the pass backwards (with the scans after it), with its
  /// fusion forwards (with the scans before it, as `fuse` stored it in `forward`), into
  /// `forward`: each pass counted the scan's own evidence (`own`, the network's probabilities)
  /// once, so it is taken out once. Decides `labels` again at `threshold`; points the fusion
  /// left out (no return, unlabeled) keep theirs. A forward-backward smoother.
  void combineDirections(std::vector<std::uint8_t>& forward, const std::vector<std::uint8_t>& own,
                         Labels& labels, float threshold) const;

 private:
  /// The previous scan's point nearest to `here` (current sensor frame) within the radius, among
  /// those the z-buffer keeps around `pixel`; -1 if none.
  std::int64_t previousNear(const Eigen::Vector3f& here, int pixel) const;

  SensorModel sensor_;
  TemporalFusionOptions options_;
  /// The previous scan's points in the world and their log-odds, NaN where it had no return.
  std::vector<Eigen::Vector3f> previous_world_;
  std::vector<float> previous_log_odds_;
  /// Per pixel of the current range image, the previous point nearest to the sensor (-1: none),
  /// and those points in the current sensor frame.
  std::vector<std::int32_t> zbuffer_;
  std::vector<Eigen::Vector3f> previous_here_;
};

}  // namespace dynalabel::learning
