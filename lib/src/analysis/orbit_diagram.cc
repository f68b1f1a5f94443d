#include "gaitcont/analysis/orbit_diagram.h"

#include <fmt/format.h>

#include <algorithm>
#include <atomic>
#include <cmath>
#include <exception>
#include <mutex>
#include <stdexcept>

#include "gaitcont/common/interrupt.h"
#include "gaitcont/internal/worker_pool.h"

namespace gaitcont {

bool OrbitDiagramOptions::IsValid(std::string* why) const {
  auto fail = [why](std::string text) {
    if (why) *why = std::move(text);
    return false;
  };
  if (!(std::isfinite(from) && std::isfinite(to) && from != to)) {
    return fail(
        fmt::format("from = {}, to = {}: two different finite values are needed", from, to));
  }
  if (points < 2 || points > 100000) {
    return fail(fmt::format("points = {} is out of range: allowed 2 .. 100000", points));
  }
  if (transient < 0 || transient > 10000000) {
    return fail(fmt::format("transient = {} is out of range: allowed 0 .. 10000000", transient));
  }
  if (keep < 2 || keep > 100000) {
    return fail(fmt::format("keep = {} is out of range: allowed 2 .. 100000", keep));
  }
  if (!(std::isfinite(period_tolerance) && period_tolerance >= 1e-14 && period_tolerance <= 1e-2)) {
    return fail(fmt::format("period_tolerance = {} is out of range: allowed 1e-14 .. 1e-2",
                            period_tolerance));
  }
  if (threads < 0 || threads > 1024) {
    return fail(
        fmt::format("threads = {} is out of range: allowed 0 (all cores) .. 1024", threads));
  }
  return true;
}

int DetectPeriod(const std::vector<SectionVector>& states, double tolerance) {
  const int n = static_cast<int>(states.size());
  for (int p = 1; p <= n / 2; ++p) {
    bool periodic = true;
    for (int j = 0; j + p < n && periodic; ++j) {
      const double scale = std::max(1.0, states[j].cwiseAbs().maxCoeff());
      periodic = (states[j + p] - states[j]).cwiseAbs().maxCoeff() <= tolerance * scale;
    }
    if (periodic) return p;
  }
  return 0;
}

std::optional<double> OrbitDiagram::FirstPeriodDoubling() const {
  for (std::size_t i = 1; i < columns.size(); ++i) {
    const OrbitColumn& a = columns[i - 1];
    const OrbitColumn& b = columns[i];
    // Period 1 to period 2 only: a period-1 column next to a fall, to no period (chaos, a
    // walk not settled) or to a longer period is not a flip seen on this grid.
    if (a.ok && a.period == 1 && b.ok && b.period == 2) return b.value;
  }
  return std::nullopt;
}

namespace {

OrbitColumn Column(ReturnMap* map, const OrbitDiagramOptions& o, double value,
                   const SectionVector& start) {
  OrbitColumn c;
  c.value = value;
  try {
    map->SetParameter(o.parameter, value);
  } catch (const std::invalid_argument& e) {
    c.message = e.what();
    return c;
  }
  SectionVector z = start;
  c.states.reserve(static_cast<std::size_t>(o.keep));
  const int total = o.transient + o.keep;
  for (int k = 0; k < total; ++k) {
    const StepRecord r = map->Evaluate(z);
    if (!r.ok()) {
      c.message = fmt::format("step {}: {}", k + 1, ToString(r.outcome));
      c.states.clear();
      return c;
    }
    z = r.z_next;
    if (k >= o.transient) c.states.push_back(z);
  }
  c.ok = true;
  c.period = DetectPeriod(c.states, o.period_tolerance);
  return c;
}

}  // namespace

OrbitDiagram ComputeOrbitDiagram(const ReturnMap& map, const OrbitDiagramOptions& options) {
  std::string why;
  if (!options.IsValid(&why)) throw std::invalid_argument("orbit: " + why);
  // Both ends inside the parameter's range (throws naming the parameter and its range).
  {
    auto probe = map.Clone();
    probe->SetParameter(options.parameter, options.from);
    probe->SetParameter(options.parameter, options.to);
  }
  const SectionVector start = options.start ? *options.start : map.DefaultStart();
  if (start.size() != map.dim() || !start.allFinite()) {
    throw std::invalid_argument(fmt::format("start: {} finite numbers are needed", map.dim()));
  }
  OrbitDiagram out;
  out.parameter = options.parameter;
  const int n = options.points;
  out.columns.resize(static_cast<std::size_t>(n));
  std::atomic<int> next{0}, done{0};
  std::atomic<bool> failed{false};
  std::mutex mutex;
  std::exception_ptr error;
  auto worker = [&]() {
    try {
      auto work = map.Clone();
      for (;;) {
        if (failed || InterruptRequested()) return;
        const int i = next.fetch_add(1);
        if (i >= n) return;
        const double t = static_cast<double>(i) / (n - 1);
        const double value =
            i == n - 1 ? options.to : options.from + t * (options.to - options.from);
        OrbitColumn c = Column(work.get(), options, value, start);
        if (InterruptRequested()) return;
        const std::lock_guard<std::mutex> lock(mutex);
        out.columns[static_cast<std::size_t>(i)] = std::move(c);
        const int d = ++done;
        if (options.progress) options.progress(d, n);
      }
    } catch (...) {
      const std::lock_guard<std::mutex> lock(mutex);
      if (!error) error = std::current_exception();
      failed = true;
    }
  };
  internal::RunOnThreads(internal::PoolSize(options.threads, static_cast<std::size_t>(n)), worker);
  if (error) std::rethrow_exception(error);
  out.interrupted = done < n;
  return out;
}

}  // namespace gaitcont
