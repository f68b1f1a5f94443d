// Published reference values of data/benchmarks/*.yaml (see its README.md for the status
// vocabulary: verified, unverified, reproduced, derived), read by the classic-model tests.
#pragma once

#include <gtest/gtest.h>
#include <yaml-cpp/yaml.h>

#include <cmath>
#include <complex>
#include <string>
#include <vector>

#include "gaitcont/poincare/floquet.h"

namespace gaitcont::testing {

// The entry `name` of the `values` list of data/benchmarks/<file>; fails the test (and
// returns a null node) when it is missing.
inline YAML::Node BenchmarkValue(const std::string& file, const std::string& name) {
  const YAML::Node root = YAML::LoadFile(std::string(GAITCONT_DATA_DIR) + "/benchmarks/" + file);
  for (const auto& v : root["values"]) {
    if (v["name"] && v["name"].as<std::string>() == name) return v;
  }
  ADD_FAILURE() << "no value named '" << name << "' in data/benchmarks/" << file;
  return YAML::Node();
}

inline std::vector<double> Doubles(const YAML::Node& n) { return n.as<std::vector<double>>(); }

// A list of {re, im} maps as complex numbers.
inline std::vector<std::complex<double>> Complexes(const YAML::Node& n) {
  std::vector<std::complex<double>> out;
  for (const auto& m : n) out.emplace_back(m["re"].as<double>(), m["im"].as<double>());
  return out;
}

// The distance from `target` to the nearest computed multiplier.
inline double DistanceToNearest(const std::vector<Multiplier>& mus, std::complex<double> target) {
  double best = INFINITY;
  for (const auto& m : mus)
    best = std::min(best, std::abs(std::complex<double>(m.re, m.im) - target));
  return best;
}

// The largest distance from a published multiplier to the nearest computed one.
inline double MultiplierError(const std::vector<Multiplier>& mus,
                              const std::vector<std::complex<double>>& published) {
  double worst = 0.0;
  for (const auto& p : published) worst = std::max(worst, DistanceToNearest(mus, p));
  return worst;
}

}  // namespace gaitcont::testing
