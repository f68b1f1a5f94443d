// Numerical robustness: gaits asked for at random parameter sets over the valid ranges. Each
// call ends within a bounded time with a reported outcome (a gait, a named failure, or a
// parameter set refused by name), and no report holds a NaN or an infinity.
#include <gtest/gtest.h>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <map>
#include <nlohmann/json.hpp>
#include <random>
#include <regex>
#include <stdexcept>
#include <string>

#include "gaitcont/io/figures.h"
#include "gaitcont/io/json.h"
#include "gaitcont/io/report.h"
#include "gaitcont/models.h"
#include "gaitcont/poincare/gait.h"

namespace gaitcont {
namespace {

// A value of `p` near its default: within 30 % (or +-0.05 of a zero default). Outside the
// allowed interval it is refused by validation, which counts as an outcome too.
double DrawNear(const ParameterInfo& p, std::mt19937_64& rng) {
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  const double d = p.default_value;
  return d != 0.0 ? d * (1.0 + 0.3 * u(rng)) : 0.05 * u(rng);
}

// A value of `p` drawn over its allowed interval: a bounded interval uniformly, an unbounded
// one log-uniformly within a factor of 4 of the default (or up to 4x the default's scale above
// a finite bound), so that the draws stay in the range where walkers are designed while still
// covering the gait's failures (no gait, singularity, fall) at the edges.
double Draw(const ParameterInfo& p, std::mt19937_64& rng) {
  std::uniform_real_distribution<double> u(0.0, 1.0);
  const double d = p.default_value;
  double lo = p.lower, hi = p.upper;
  if (!std::isfinite(lo) || !std::isfinite(hi)) {
    const double scale = std::max(std::abs(d), 1e-3);
    if (d > 0 && std::isfinite(lo) && lo >= 0) {
      // Positive quantity (masses, lengths, g): log-uniform in [d/4, 4d].
      const double v = d * std::pow(4.0, 2 * u(rng) - 1);
      return std::min(v, hi);
    }
    lo = std::isfinite(lo) ? lo : d - 4 * scale;
    hi = std::isfinite(hi) ? hi : d + 4 * scale;
  }
  // Bounded: uniform, nudged off excluded bounds.
  const double v = lo + (hi - lo) * u(rng);
  if (!p.lower_inclusive && v <= lo) return std::nextafter(lo, hi);
  if (!p.upper_inclusive && v >= hi) return std::nextafter(hi, lo);
  return v;
}

bool HasNonFinite(const nlohmann::json& j) {
  if (j.is_number_float()) return !std::isfinite(j.get<double>());
  if (j.is_array() || j.is_object()) {
    for (const auto& e : j) {
      if (HasNonFinite(e)) return true;
    }
  }
  return false;
}

// "nan", "inf", "-inf" as a printed number (not inside a word such as ||.||_inf).
const std::regex kNonFiniteToken(R"((^|[\s=(,:\[])[-+]?(nan|inf)([\s,)\]]|$))", std::regex::icase);

const std::regex kNumber(R"([-+]?[0-9][0-9.]*(e[-+]?[0-9]+)?)");

struct Tally {
  int gaits = 0, refused = 0, failed = 0;
  std::map<std::string, int> reasons;
  double worst_seconds = 0.0;
};

// Upper bound on one call (s): the step's time limit and the integrator's step cap bound
// every map evaluation; a solve makes at most ~100 of them, each well under 0.1 s even at the
// stiff edge of the controller singularity (measured worst below 1 s, docs/robustness.md).
// Generous against a loaded CI machine and sanitizer builds.
constexpr double kMaxSecondsPerCall = 20.0;

// Half the draws over the valid ranges (mostly no gait: every failure path), half near the
// defaults (mostly gaits: the solver, the Floquet multipliers and the reports).
Tally Sample(const std::string& model, int count, std::uint64_t seed) {
  std::mt19937_64 rng(seed);
  Tally t;
  const auto prototype = MakeReturnMap(model);
  const std::vector<ParameterInfo> infos = prototype->parameter_info();
  const std::vector<ChoiceInfo> choices = prototype->choice_info();
  for (int k = 0; k < count; ++k) {
    auto map = prototype->Clone();
    std::vector<std::pair<std::string, double>> values;
    const bool near = k % 2 == 1;
    for (const auto& p : infos) values.emplace_back(p.name, near ? DrawNear(p, rng) : Draw(p, rng));
    std::vector<std::pair<std::string, std::string>> picks;
    for (const auto& c : choices) {
      picks.emplace_back(
          c.name,
          c.values[std::uniform_int_distribution<std::size_t>(0, c.values.size() - 1)(rng)]);
    }
    try {
      map->SetParameters(values, picks);
    } catch (const std::invalid_argument& e) {
      // A cross-parameter constraint (e.g. R < a + b): refused by name, the map unchanged.
      ++t.refused;
      EXPECT_FALSE(std::string(e.what()).empty());
      continue;
    }
    const auto t0 = std::chrono::steady_clock::now();
    GaitOptions o;
    o.floquet_exact = true;
    const GaitResult g = SolveGait(*map, o);
    const double seconds =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    t.worst_seconds = std::max(t.worst_seconds, seconds);
    EXPECT_LT(seconds, kMaxSecondsPerCall) << model << " draw " << k << ": " << ParameterLine(*map);
    const std::string json = GaitReportJson(*map, g, {"newton", "exact"});
    const std::string text = GaitReportText(*map, g, {"newton", "exact"});
    const nlohmann::json j = nlohmann::json::parse(json);
    EXPECT_FALSE(HasNonFinite(j)) << json;
    EXPECT_FALSE(std::regex_search(text, kNonFiniteToken)) << text;
    if (g.converged) {
      ++t.gaits;
      const FloquetResult* f = g.floquet();
      EXPECT_NE(f, nullptr);
      if (f == nullptr) continue;
      EXPECT_TRUE(f->ok) << f->message;
      EXPECT_TRUE(std::isfinite(g.figures.speed) && std::isfinite(g.figures.period) &&
                  g.figures.period > 0);
      EXPECT_TRUE(std::isfinite(f->max_abs));
    } else {
      ++t.failed;
      EXPECT_FALSE(g.fixed_point.message.empty()) << "a failure without its reason";
      // The named outcome: the message with its numbers blanked, e.g. "walking from the default
      // start failed at step #: the controller singularity ...".
      const std::string reason = std::regex_replace(g.fixed_point.message, kNumber, "#");
      t.reasons[reason.substr(0, 90)]++;
    }
  }
  std::printf("[ measured ] %s: %d draws: %d gaits, %d failed, %d refused; slowest call %.3f s\n",
              model.c_str(), count, t.gaits, t.failed, t.refused, t.worst_seconds);
  for (const auto& [r, n] : t.reasons) std::printf("[ measured ]   %5d  %s\n", n, r.c_str());
  return t;
}

TEST(RandomParameters, TorsoBipedThousandDrawsAllEndWithAnOutcome) {
  const Tally t = Sample("torso_biped", 1000, 20261213);
  // The draws cover both sides: gaits exist at some, fail at others.
  EXPECT_GT(t.gaits, 0);
  EXPECT_GT(t.failed, 0);
}

TEST(RandomParameters, ClassicWalkersEndWithAnOutcome) {
  for (const char* model : {"rimless_wheel", "simplest_walker"}) {
    const Tally t = Sample(model, 200, 7);
    EXPECT_GT(t.gaits + t.failed, 0) << model;
  }
}

}  // namespace
}  // namespace gaitcont
