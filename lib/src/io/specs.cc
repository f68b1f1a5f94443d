#include "gaitcont/io/specs.h"

#include <fmt/format.h>
#include <fmt/ranges.h>

#include <algorithm>
#include <charconv>
#include <stdexcept>

#include "gaitcont/common/printable.h"
#include "gaitcont/io/parameter_settings.h"

namespace gaitcont {

namespace {

std::vector<std::string_view> Split(std::string_view text, char sep) {
  std::vector<std::string_view> out;
  std::size_t start = 0;
  for (;;) {
    const std::size_t p = text.find(sep, start);
    out.push_back(
        text.substr(start, p == std::string_view::npos ? std::string_view::npos : p - start));
    if (p == std::string_view::npos) return out;
    start = p + 1;
  }
}

std::string_view Trim(std::string_view t) {
  while (!t.empty() && (t.front() == ' ' || t.front() == '\t')) t.remove_prefix(1);
  while (!t.empty() && (t.back() == ' ' || t.back() == '\t')) t.remove_suffix(1);
  return t;
}

// Comma-separated items with their blanks trimmed.
std::vector<std::string_view> SplitTrimmed(std::string_view text, char sep) {
  std::vector<std::string_view> parts;
  for (std::string_view p : Split(text, sep)) parts.push_back(Trim(p));
  return parts;
}

}  // namespace

Grid ParseGrid(std::string_view spec, std::string_view field) {
  const std::string allowed = "allowed NAME=LO:HI:N[,NAME=LO:HI:N...]";
  if (spec.empty())
    throw std::invalid_argument(fmt::format("{}: the grid is empty: {}", field, allowed));
  Grid g;
  for (std::string_view item : Split(spec, ',')) {
    const std::size_t eq = item.find('=');
    if (eq == std::string_view::npos) {
      throw std::invalid_argument(fmt::format("{}: '{}' is not an axis: {}", field, item, allowed));
    }
    GridAxis a;
    // One rule for blanks: ignored around every field (name, LO, HI and N), as in --set.
    a.name = std::string(Trim(item.substr(0, eq)));
    if (a.name.empty()) {
      throw std::invalid_argument(
          fmt::format("{}: '{}' has no axis name: {}", field, item, allowed));
    }
    for (const auto& b : g.axes) {
      if (b.name == a.name) {
        throw std::invalid_argument(
            fmt::format("{}: axis {} is given twice: each name once", field, a.name));
      }
    }
    const std::vector<std::string_view> parts = Split(item.substr(eq + 1), ':');
    if (parts.size() != 3) {
      throw std::invalid_argument(
          fmt::format("{}: axis {}: '{}' is not LO:HI:N (three fields separated by ':')", field,
                      a.name, item.substr(eq + 1)));
    }
    const std::string where = fmt::format("{}: axis {}", field, a.name);
    a.lo = ParseNumber(parts[0], where + " LO");
    a.hi = ParseNumber(parts[1], where + " HI");
    long n = 0;
    const std::string_view n_text = Trim(parts[2]);
    const auto* end = n_text.data() + n_text.size();
    const auto r = std::from_chars(n_text.data(), end, n);
    if (n_text.empty() || r.ec != std::errc() || r.ptr != end || n < 1 || n > kMaxAxisPoints) {
      throw std::invalid_argument(fmt::format("{} N: '{}' is not allowed: an integer 1..{}", where,
                                              Printable(parts[2]), kMaxAxisPoints));
    }
    a.n = static_cast<int>(n);
    if (a.n > 1 && !(a.lo < a.hi)) {
      throw std::invalid_argument(
          fmt::format("{}: LO = {} and HI = {} are not allowed with N = {}: LO < HI (or N = 1)",
                      where, fmt::format("{}", a.lo), fmt::format("{}", a.hi), a.n));
    }
    g.axes.push_back(std::move(a));
    if (static_cast<int>(g.axes.size()) > kMaxGridAxes) {
      throw std::invalid_argument(fmt::format("{}: {} axes are too many: allowed 1..{}", field,
                                              g.axes.size(), kMaxGridAxes));
    }
  }
  double points = 1;
  for (const auto& a : g.axes) points *= a.n;
  if (points > static_cast<double>(kMaxGridPoints)) {
    throw std::invalid_argument(fmt::format("{}: {:.0f} points are too many: allowed at most {}",
                                            field, points, kMaxGridPoints));
  }
  return g;
}

std::vector<std::string> ParseNameList(std::string_view text, std::string_view field) {
  std::vector<std::string> names;
  for (std::string_view part : SplitTrimmed(text, ',')) {
    if (part.empty()) {
      throw std::invalid_argument(fmt::format(
          "{}: '{}' has an empty name: give names separated by commas, e.g. psi,R", field, text));
    }
    if (std::find(names.begin(), names.end(), part) != names.end()) {
      throw std::invalid_argument(fmt::format("{}: '{}' is named twice", field, part));
    }
    names.emplace_back(part);
  }
  return names;
}

std::vector<OptimizationVariable> ParseBounds(std::string_view text, std::string_view field) {
  std::vector<OptimizationVariable> bounds;
  for (std::string_view part : SplitTrimmed(text, ',')) {
    const std::size_t eq = part.find('=');
    const std::size_t colon = part.find(':', eq == std::string_view::npos ? 0 : eq);
    if (eq == std::string_view::npos || colon == std::string_view::npos || eq == 0) {
      throw std::invalid_argument(
          fmt::format("{}: '{}' is not NAME=LOWER:UPPER (e.g. psi=-0.3:0.3,R=0:0.5)", field, part));
    }
    OptimizationVariable v;
    v.name = std::string(Trim(part.substr(0, eq)));
    const std::string sub = fmt::format("{} ({})", field, v.name);
    v.lower = ParseNumber(Trim(part.substr(eq + 1, colon - eq - 1)), sub);
    v.upper = ParseNumber(Trim(part.substr(colon + 1)), sub);
    if (!(v.lower < v.upper)) {
      throw std::invalid_argument(fmt::format("{}: {}={}:{} needs lower < upper", field, v.name,
                                              FormatDouble(v.lower), FormatDouble(v.upper)));
    }
    for (const auto& b : bounds) {
      if (b.name == v.name) {
        throw std::invalid_argument(fmt::format("{}: bounds of '{}' given twice", field, v.name));
      }
    }
    bounds.push_back(std::move(v));
  }
  return bounds;
}

}  // namespace gaitcont
