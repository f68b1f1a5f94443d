#include "gaitcont/optimize/fixed_point_cache.h"

#include <fmt/format.h>

#include <limits>
#include <stdexcept>

namespace gaitcont {

FixedPointCache::FixedPointCache(int capacity) : capacity_(capacity) {
  if (capacity < 1) {
    throw std::invalid_argument(
        fmt::format("cache capacity = {} is out of range: allowed >= 1", capacity));
  }
  entries_.reserve(static_cast<std::size_t>(capacity));
  stamps_.reserve(static_cast<std::size_t>(capacity));
}

void FixedPointCache::Insert(const std::vector<double>& point, const SectionVector& z,
                             const SectionMatrix& jacobian) {
  for (std::size_t i = 0; i < entries_.size(); ++i) {
    if (entries_[i].point == point) {
      entries_[i].z = z;
      entries_[i].jacobian = jacobian;
      stamps_[i] = next_stamp_++;
      return;
    }
  }
  if (static_cast<int>(entries_.size()) < capacity_) {
    entries_.push_back({point, z, jacobian});
    stamps_.push_back(next_stamp_++);
    return;
  }
  std::size_t oldest = 0;
  for (std::size_t i = 1; i < stamps_.size(); ++i) {
    if (stamps_[i] < stamps_[oldest]) oldest = i;
  }
  entries_[oldest] = {point, z, jacobian};
  stamps_[oldest] = next_stamp_++;
}

const FixedPointCache::Entry* FixedPointCache::Nearest(const std::vector<double>& point) const {
  const Entry* best = nullptr;
  double best_d2 = std::numeric_limits<double>::infinity();
  long best_stamp = -1;
  for (std::size_t i = 0; i < entries_.size(); ++i) {
    const auto& p = entries_[i].point;
    if (p.size() != point.size()) continue;
    double d2 = 0.0;
    for (std::size_t k = 0; k < p.size(); ++k) d2 += (p[k] - point[k]) * (p[k] - point[k]);
    if (d2 < best_d2 || (d2 == best_d2 && stamps_[i] > best_stamp)) {
      best = &entries_[i];
      best_d2 = d2;
      best_stamp = stamps_[i];
    }
  }
  return best;
}

}  // namespace gaitcont
