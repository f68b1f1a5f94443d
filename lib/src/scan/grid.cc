#include "gaitcont/scan/grid.h"

#include <fmt/format.h>

#include <algorithm>
#include <charconv>
#include <cmath>
#include <stdexcept>
#include <string>

namespace gaitcont {

// An inner grid value lo + (hi - lo) i / (n - 1) rounded to 15 significant digits of the
// axis's scale max(|lo|, |hi|), so that the values of psi=-0.2:0.1:61 read -0.005 rather than
// the -0.0050000000000000044 of the arithmetic (and 0 rather than 1.4e-17).
double GridAxis::Value(int i) const {
  if (n <= 1 || i <= 0) return lo;
  if (i >= n - 1) return hi;
  const double v = lo + (hi - lo) * static_cast<double>(i) / static_cast<double>(n - 1);
  const double scale = std::max(std::abs(lo), std::abs(hi));
  if (!(scale > 0) || !std::isfinite(scale)) return v;
  const int decimals = std::clamp(14 - static_cast<int>(std::floor(std::log10(scale))), 0, 300);
  const std::string text = fmt::format("{:.{}f}", v, decimals);
  double rounded = v;
  const auto r = std::from_chars(text.data(), text.data() + text.size(), rounded);
  if (r.ec != std::errc()) return v;
  return rounded == 0.0 ? 0.0 : rounded;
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
