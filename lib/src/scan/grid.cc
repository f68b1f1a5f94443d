#include "gaitcont/scan/grid.h"

#include <fmt/format.h>

#include <cmath>
#include <stdexcept>

namespace gaitcont {

double GridAxis::Value(int i) const {
  if (n <= 1 || i <= 0) return lo;
  if (i >= n - 1) return hi;
  return lo + (hi - lo) * static_cast<double>(i) / static_cast<double>(n - 1);
}

long Grid::size() const {
  long s = 1;
  for (const auto& a : axes) s *= a.n;
  return axes.empty() ? 0 : s;
}

int Grid::line_length() const { return axes.empty() ? 0 : axes.back().n; }

long Grid::lines() const { return axes.empty() ? 0 : size() / line_length(); }

std::vector<double> Grid::Point(long index) const {
  std::vector<double> v(axes.size());
  for (std::size_t k = axes.size(); k-- > 0;) {
    const int i = static_cast<int>(index % axes[k].n);
    index /= axes[k].n;
    v[k] = axes[k].Value(i);
  }
  return v;
}

std::string Grid::Spec() const {
  std::string s;
  for (const auto& a : axes) {
    if (!s.empty()) s += ",";
    s += fmt::format("{}={}:{}:{}", a.name, a.lo, a.hi, a.n);
  }
  return s;
}

}  // namespace gaitcont
