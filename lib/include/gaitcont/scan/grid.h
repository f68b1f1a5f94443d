// A rectangular grid of design points: `NAME=LO:HI:N,NAME=LO:HI:N,...`.
//
// Points are numbered in row-major order with the LAST axis fastest: for the grid
// `psi=-0.2:0.1:61,R=0:0.5:51` point 0 is (psi=-0.2, R=0), point 1 is (psi=-0.2, R=0.01),
// ..., point 51 is (psi=-0.195, R=0). A *line* is the run of points along the last axis with
// the other coordinates fixed; lines are numbered in the same order, and a line is the unit
// of work of a scan (scan/scan.h).
#pragma once

#include <string>
#include <string_view>
#include <vector>

namespace gaitcont {

struct GridAxis {
  std::string name;  // a model parameter (gait scans) or a section coordinate (basin scans)
  double lo = 0.0;
  double hi = 0.0;
  int n = 1;  // number of values, lo and hi included (n = 1: lo only)

  // Value i of n: lo + (hi - lo) i / (n - 1), with the last value exactly hi.
  double Value(int i) const;
};

struct Grid {
  std::vector<GridAxis> axes;

  long size() const;        // number of points
  int line_length() const;  // points per line: the last axis's n
  long lines() const;       // size() / line_length()
  // The coordinates of point `index`, one per axis.
  std::vector<double> Point(long index) const;
  // The spec as `NAME=LO:HI:N,...`, numbers in the shortest round-trip form.
  std::string Spec() const;
};

inline constexpr int kMaxGridAxes = 6;
inline constexpr int kMaxAxisPoints = 100000;
inline constexpr long kMaxGridPoints = 100000000;

}  // namespace gaitcont
