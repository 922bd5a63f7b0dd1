#pragma once
// Point labels in the SemanticKITTI convention: lower 16 bits class, upper 16 bits instance.
#include <cstdint>
#include <vector>

namespace dynalabel {

using Label = std::uint32_t;
using Labels = std::vector<Label>;

namespace label {
inline constexpr std::uint16_t kUnlabeled = 0;
inline constexpr std::uint16_t kOutlier = 1;   ///< SemanticKITTI "outlier": ignored like 0
inline constexpr std::uint16_t kStatic = 9;    ///< LiDAR-MOS "static"
inline constexpr std::uint16_t kPerson = 30;   ///< a person that is not moving
inline constexpr std::uint16_t kMoving = 251;  ///< LiDAR-MOS generic "moving"
inline constexpr std::uint16_t kFirstMoving = 251;
inline constexpr std::uint16_t kLastMoving = 259;

constexpr std::uint16_t classOf(Label l) {
  return static_cast<std::uint16_t>(l & 0xFFFFu);
}
constexpr std::uint16_t instanceOf(Label l) {
  return static_cast<std::uint16_t>(l >> 16);
}
constexpr Label make(std::uint16_t cls, std::uint16_t instance = 0) {
  return (static_cast<Label>(instance) << 16) | cls;
}
/// "Dynamic" in every metric and tool means a class in 251..259.
constexpr bool isMovingClass(std::uint16_t cls) {
  return cls >= kFirstMoving && cls <= kLastMoving;
}
constexpr bool isMoving(Label l) {
  return isMovingClass(classOf(l));
}
}  // namespace label

}  // namespace dynalabel
