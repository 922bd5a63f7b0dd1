#pragma once
// How 3D-MiniNet's intensity channel is fed, kept apart from the network input so that code
// choosing it does not need libtorch's headers.
#include <string>

namespace dynalabel::learning {

/// How the intensity channel is fed. Sensors and writers use unrelated intensity units (KITTI's
/// reflectance 0-1, an Ouster's photon counts in the thousands, dynalabel's simulator 0-1000) and
/// gains, so a network that learnt raw values sees another sensor's scans as all dark or all
/// bright. `ScanRank` feeds each return's rank among the scan's returns (0 dimmest, 1 brightest,
/// ties share their mean rank): the same for any unit, gain or monotonic calibration. `Raw` is
/// what models before it were trained on (their files name no encoding). `None` feeds 0 for every
/// return, for models trained on simulated scans: a simulator's reflectances are made up (a
/// ground of one dim material, people of a few), and what a network learns from their ranks does
/// not hold on real scans (one trained on them called most of a real KITTI clip's road moving).
enum class IntensityEncoding { Raw, ScanRank, None };
std::string toString(IntensityEncoding encoding);
IntensityEncoding parseIntensityEncoding(const std::string& name);

}  // namespace dynalabel::learning
