// Warm starts for the gait solves of an optimisation: a small store of (parameter point,
// fixed point) pairs, queried for the fixed point solved nearest to a new parameter point.
//
// Distances are Euclidean in the caller's coordinates; the gait optimiser passes parameters
// scaled to [0, 1] by their bounds, so that no variable dominates by its units.
#pragma once

#include <cstddef>
#include <vector>

#include "gaitcont/model/step_record.h"

namespace gaitcont {

class FixedPointCache {
 public:
  struct Entry {
    std::vector<double> point;  // where the fixed point was solved
    SectionVector z;            // the fixed point there
    SectionMatrix jacobian;     // DP(z) there (0 x 0 when not known)
  };

  // Keeps at most `capacity` entries (>= 1), replacing the oldest when full; throws
  // std::invalid_argument for capacity < 1.
  explicit FixedPointCache(int capacity);

  // Stores z solved at `point`, with DP(z) when known (else a 0 x 0 matrix). A point equal to
  // a stored one replaces that entry's z and Jacobian.
  void Insert(const std::vector<double>& point, const SectionVector& z,
              const SectionMatrix& jacobian = SectionMatrix());

  // The entry nearest to `point` (of the same dimension), nullptr when empty. Among equally
  // near entries the most recently inserted wins, so that the answer does not depend on
  // where the ring buffer wraps. The pointer is valid until the next Insert.
  const Entry* Nearest(const std::vector<double>& point) const;

  int size() const { return static_cast<int>(entries_.size()); }
  int capacity() const { return capacity_; }

 private:
  int capacity_;
  std::vector<Entry> entries_;
  std::vector<long> stamps_;  // insertion order of each entry
  long next_stamp_ = 0;
};

}  // namespace gaitcont
