#include "core/scan/scan.hpp"

namespace dynalabel {

void Scan::resize(std::size_t n) {
  xyz.resize(n, Eigen::Vector3f::Zero());
  intensity.resize(n, 0.0f);
  time.resize(n, 0.0f);
  ring.resize(n, 0);
  column.resize(n, 0);
}

void Scan::reserve(std::size_t n) {
  xyz.reserve(n);
  intensity.reserve(n);
  time.reserve(n);
  ring.reserve(n);
  column.reserve(n);
}

std::size_t Scan::countReturns() const {
  std::size_t n = 0;
  for (std::size_t i = 0; i < size(); ++i) n += hasReturn(i) ? 1 : 0;
  return n;
}

bool Scan::consistent() const {
  const std::size_t n = xyz.size();
  return intensity.size() == n && time.size() == n && ring.size() == n && column.size() == n;
}

}  // namespace dynalabel
