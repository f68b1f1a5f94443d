// Many branches: RunBranches runs a list of jobs (parameters set on a clone of the map, then
// a continuation, and the period-2 branches of its period doublings) on a pool of threads
// (internal::RunOnThreads) and returns them in job order; FamilyJobs makes the jobs of a
// family of branches (`gaitcont continue --for`).
#include "gaitcont/continuation/branch.h"

#include <fmt/format.h>

#include <atomic>
#include <chrono>
#include <cmath>
#include <exception>
#include <limits>
#include <mutex>
#include <stdexcept>
#include <utility>

#include "continuer.h"
#include "gaitcont/internal/worker_pool.h"

namespace gaitcont {

namespace {

// The summary of a branch whose first gait was not found.
BranchSummary NoStart(const ContinuationOptions& o, const std::string& why) {
  BranchSummary s = internal::NewSummary(o);
  s.start_solve.termination = FixedPointTermination::kNoProgress;
  s.start_solve.message = why;
  s.start_solve.residual = std::numeric_limits<double>::quiet_NaN();
  internal::EndAtStart(
      &s, BranchTermination::kStartFailed, s.start,
      fmt::format("no gait at {} = {}: {}", o.parameter, FormatDouble(s.start), why));
  return s;
}

}  // namespace

std::vector<BranchSummary> RunBranches(
    const ReturnMap& map, const std::vector<BranchJob>& jobs, int threads,
    const std::function<void(const ContinuationProgress&)>& progress) {
  if (threads < 0 || threads > 1024) {
    throw std::invalid_argument(
        fmt::format("threads = {} is out of range: allowed 0 (all cores) .. 1024", threads));
  }
  // Everything that can be wrong with the input is checked before any branch starts.
  for (const auto& job : jobs) {
    auto m = map.Clone();
    try {
      m->SetParameters(job.settings, {});
      internal::CheckAgainstMap(*m, job.options);
    } catch (const std::invalid_argument& e) {
      throw std::invalid_argument(fmt::format("branch {}: {}", job.label, e.what()));
    }
  }
  std::vector<std::vector<BranchSummary>> results(jobs.size());
  std::vector<std::exception_ptr> errors(jobs.size());
  std::mutex progress_mutex;
  std::atomic<std::size_t> next{0};
  auto run = [&](std::size_t i) {
    const BranchJob& job = jobs[i];
    auto m = map.Clone();
    m->SetParameters(job.settings, {});
    ContinuationOptions o = job.options;
    if (o.label.empty()) o.label = job.label;
    if (progress || o.progress) {
      auto own = o.progress;
      o.progress = [&progress_mutex, &progress, own](const ContinuationProgress& p) {
        const std::lock_guard<std::mutex> lock(progress_mutex);
        if (own) own(p);
        if (progress) progress(p);
      };
    }
    StartSearch search;
    const auto t0 = std::chrono::steady_clock::now();
    if (job.find_start) {
      auto at = m->Clone();
      at->SetParameter(o.parameter, std::isnan(o.start) ? o.from : o.start);
      search = job.find_start(*at);
      if (search.z) o.start_solver.initial_guess = *search.z;
    }
    const bool start_found = !job.find_start || search.z.has_value();
    BranchSummary b = start_found ? ContinueBranch(*m, o) : NoStart(o, search.why);
    b.start_search_evaluations = search.map_evaluations;
    if (job.find_start) {
      b.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    }
    b.settings = job.settings;
    results[i].push_back(std::move(b));
    if (!job.switch_period_doubling) return;
    std::vector<BranchEvent> doublings;
    for (const auto* e : results[i].front().EventsOf(BranchEventType::kPeriodDoubling)) {
      if (e->located) doublings.push_back(*e);
    }
    for (const auto& e : doublings) {
      ContinuationOptions o2 = o;
      o2.label = fmt::format("{}/period2@{}", o.label, FormatDouble(e.parameter));
      BranchSummary b2 = ContinuePeriodDoubled(*m, e, o2);
      b2.settings = job.settings;
      results[i].push_back(std::move(b2));
    }
  };
  auto worker = [&]() {
    for (;;) {
      const std::size_t i = next.fetch_add(1);
      if (i >= jobs.size()) return;
      try {
        run(i);
      } catch (...) {
        errors[i] = std::current_exception();
      }
    }
  };
  internal::RunOnThreads(internal::PoolSize(threads, jobs.size()), worker);
  for (const auto& e : errors) {
    if (e) std::rethrow_exception(e);
  }
  std::vector<BranchSummary> out;
  for (auto& r : results) {
    for (auto& b : r) out.push_back(std::move(b));
  }
  return out;
}

std::vector<BranchJob> FamilyJobs(const ContinuationOptions& options,
                                  const std::string& family_parameter,
                                  const std::vector<double>& values, bool switch_period_doubling) {
  if (family_parameter == options.parameter) {
    throw std::invalid_argument(fmt::format(
        "the family parameter '{}' must differ from the continued parameter", family_parameter));
  }
  std::vector<BranchJob> jobs;
  for (double v : values) {
    BranchJob job;
    job.label = fmt::format("{}={}", family_parameter, FormatDouble(v));
    job.settings = {{family_parameter, v}};
    job.options = options;
    job.options.label = job.label;
    job.switch_period_doubling = switch_period_doubling;
    jobs.push_back(std::move(job));
  }
  return jobs;
}

}  // namespace gaitcont
