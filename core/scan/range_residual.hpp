#pragma once
// Range residuals: how far each point of a scan lies from where an earlier scan saw the scene
// along the same beam, once both are in the current sensor frame. A static scene with good poses
// leaves them near 0; a moving object leaves them large where it is and where it was. This is the
// multi-scan cue of the SemanticKITTI moving-object networks (Chen et al., 2021), which a single
// scan lacks: a parked car and a driving one look alike in one sweep.
#include <cstddef>
#include <cstdint>
#include <map>
#include <string>
#include <vector>

#include "core/scan/scan.hpp"

namespace dynalabel {

struct SensorModel;
class Sequence;

/// Residual channels against earlier scans (one each, two by the pixel and the span), one value
/// per point of the current scan.
using RangeResiduals = std::vector<std::vector<float>>;

/// What a point's range is compared with in the earlier scan.
enum class ResidualForm {
  /// The range the earlier scan saw in the same pixel (models trained before the span).
  Pixel,
  /// The span of the ranges it saw in that pixel and the eight around it: 0 inside the span, the
  /// distance to it outside. A surface seen at a grazing angle (a wall along the walk, the ground
  /// ahead) changes its range by a few per cent from one pixel to the next, as much as a person
  /// walking slowly a few metres away moves in half a second; its neighbours' ranges span that
  /// change, a person's do not (its surface faces the sensor, what was behind it lies metres away).
  Span,
  /// Both, the pixel's channel then the span's for each earlier scan: the span leaves the static
  /// scene still but also much of what a person walking slowly leaves in the pixel's (a real
  /// clip's walker 14 m away: 0.4 % of its points above 0.02 one scan back against 8 %), so the
  /// network is given the two to tell a grazing wall from a slow walker.
  PixelAndSpan,
};
const char* toString(ResidualForm form);
/// For messages: "the pixel's residuals", "the span's residuals" or "the pixel's and the span's
/// residuals".
std::string describe(ResidualForm form);
/// "pixel", "span" or "both"; throws Error for anything else.
ResidualForm parseResidualForm(const std::string& name);

/// The residual channels a comparison with `offsets` earlier scans gives by `form`.
std::size_t residualChannels(std::size_t offsets, ResidualForm form);

/// Throws Error unless every offset counts at least one scan back.
void checkResidualOffsets(const std::vector<int>& offsets);

/// Per point of `current`: how far its range r lies from what `previous` saw along its beam,
/// relative to r: |r - r'| / r with r' the range of the nearest point of `previous` in the same
/// pixel (Pixel), or r's distance to the span of those ranges in the pixel and the eight around
/// it (Span). Both scans are moved into `current`'s frame by their poses and projected alike (the
/// sensor's nearest beam elevation and the azimuth), so the ring order of a file does not matter.
/// 0 where `previous` shows nothing in that pixel and for points without a return; at most 1 (a
/// doubling of the range says nothing more than a move does). PixelAndSpan: the pixel's.
std::vector<float> rangeResiduals(const Scan& current, const Scan& previous,
                                  const SensorModel& sensor, ResidualForm form);

/// For training on simulated sequences, whose poses are exact: a real sequence's poses (from
/// odometry or SLAM) are off by centimetres, and the residuals of its static scene with them.
/// Each earlier scan is compared as though its pose relative to the current one were off by a
/// random rigid motion, normal with these deviations per axis, drawn once per scan and offset.
struct PoseNoise {
  double translation_m = 0.0;
  double rotation_deg = 0.0;
  std::uint64_t seed = 0;
  bool any() const { return translation_m > 0.0 || rotation_deg > 0.0; }
};

/// The residuals of a sequence's scans against the scans `offsets` before each. Both scans are
/// deskewed by the sequence's trajectory first: a hand-held sensor pitches and sways within a
/// sweep, and at grazing angles on the ground a degree of that is a tenth of the range. The
/// earlier scans read are kept (as many as the largest offset needs), so scans taken in order are
/// read and deskewed once.
class SequenceResiduals {
 public:
  /// Throws Error naming the sequence when there are offsets and it has no poses: without them the
  /// residuals would measure the sensor's own motion.
  SequenceResiduals(const Sequence& sequence, std::vector<int> offsets, ResidualForm form,
                    PoseNoise noise = {});
  /// Scan `index`, read already as `current`; before the first scan the first one stands in (its
  /// residuals against itself are 0). residualChannels(offsets, form) channels, in the offsets'
  /// order (PixelAndSpan: the pixel's then the span's of each).
  RangeResiduals of(std::size_t index, const Scan& current);
  /// Scan `index` deskewed, as `of` keeps it for the later scans; nullptr where it keeps none
  /// (no offsets) or `of` was not asked for it.
  const Scan* deskewedScan(std::size_t index) const;

 private:
  Scan deskewed(Scan scan) const;
  /// The pose error scan `index` is compared with its earlier scan `offset` back under (identity
  /// without noise).
  Eigen::Isometry3f poseError(std::size_t index, int offset) const;

  const Sequence& sequence_;
  std::vector<int> offsets_;
  ResidualForm form_;
  PoseNoise noise_;
  std::map<std::size_t, Scan> kept_;
};

}  // namespace dynalabel
