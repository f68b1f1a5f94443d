#include "gaitcont/scan/scan.h"

#include <fmt/format.h>

#include <atomic>
#include <chrono>
#include <exception>
#include <map>
#include <stdexcept>

#include "gaitcont/common/interrupt.h"
#include "gaitcont/internal/worker_pool.h"

namespace gaitcont {

LinesRun ComputeLines(const ScanSetup& setup, const std::vector<long>& lines, int threads,
                      long stop_after,
                      const std::function<void(long line, const std::string& text)>& sink) {
  if (threads < 0 || threads > 1024) {
    throw std::invalid_argument(
        fmt::format("--threads: {} is out of range: allowed 0 (all cores)..1024", threads));
  }
  std::atomic<std::size_t> next{0};
  std::atomic<long> computed{0};
  std::atomic<bool> interrupted{false}, stopped{false}, failed{false};
  std::mutex sink_mutex;
  std::exception_ptr error;
  auto worker = [&]() {
    try {
      auto work = setup.map().Clone();
      for (;;) {
        if (interrupted || stopped || failed || InterruptRequested()) return;
        const std::size_t i = next.fetch_add(1);
        if (i >= lines.size()) return;
        bool stop = false;
        const std::vector<ScanPoint> pts = setup.SolveLine(work.get(), lines[i], &stop);
        if (stop) {
          interrupted = true;
          return;
        }
        const std::string text = setup.LineCsv(pts);
        const std::lock_guard<std::mutex> lock(sink_mutex);
        sink(lines[i], text);
        const long c = ++computed;
        if (stop_after > 0 && c >= stop_after) stopped = true;
      }
    } catch (...) {
      const std::lock_guard<std::mutex> lock(sink_mutex);
      if (!error) error = std::current_exception();
      failed = true;
    }
  };
  internal::RunOnThreads(internal::PoolSize(threads, lines.size()), worker);
  if (error) std::rethrow_exception(error);
  LinesRun r;
  r.computed = computed;
  r.interrupted = interrupted || InterruptRequested();
  r.stopped = stopped && !r.interrupted;
  // Stopped with every line done is a complete run.
  if (r.stopped && static_cast<std::size_t>(r.computed) == lines.size()) r.stopped = false;
  return r;
}

ScanResult RunScan(const ReturnMap& map, const ScanOptions& options,
                   std::function<void(const std::string&)> log) {
  using Clock = std::chrono::steady_clock;
  const auto t0 = Clock::now();
  const ScanSetup setup(map, options);
  ScanResult result;
  const Grid& g = setup.grid();
  result.lines_total = g.lines();
  if (!setup.usable()) {
    result.failure = setup.failure();
    return result;
  }
  std::unique_ptr<ScanCheckpoint> checkpoint;
  std::map<long, std::string> lines;
  if (!options.checkpoint.empty()) {
    checkpoint = std::make_unique<ScanCheckpoint>(options.checkpoint, setup, options.fresh);
    lines = checkpoint->resumed();
    result.lines_resumed = static_cast<long>(lines.size());
    if (log && result.lines_resumed > 0) {
      log(fmt::format("scan: resumed {} of {} lines from {}", result.lines_resumed,
                      result.lines_total, checkpoint->path()));
    }
  }
  std::vector<long> todo;
  for (long k = 0; k < result.lines_total; ++k) {
    if (!lines.count(k)) todo.push_back(k);
  }
  ScanProgress pr;
  pr.lines_total = result.lines_total;
  pr.points_total = g.size();
  pr.lines_done = static_cast<long>(lines.size());
  pr.points_done = pr.lines_done * g.line_length();
  const LinesRun run = ComputeLines(setup, todo, options.threads, options.stop_after_lines,
                                    [&](long line, const std::string& text) {
                                      if (checkpoint) checkpoint->Append(line, text);
                                      lines.emplace(line, text);
                                      ++pr.lines_done;
                                      pr.points_done += g.line_length();
                                      pr.points_this_run += g.line_length();
                                      pr.seconds =
                                          std::chrono::duration<double>(Clock::now() - t0).count();
                                      if (options.progress) options.progress(pr);
                                    });
  result.lines_computed = run.computed;
  result.points_computed = run.computed * g.line_length();
  result.interrupted = run.interrupted || run.stopped;
  result.complete = static_cast<long>(lines.size()) == result.lines_total && !result.interrupted;
  if (result.complete) result.csv = setup.Csv(lines);
  result.seconds = std::chrono::duration<double>(Clock::now() - t0).count();
  return result;
}

}  // namespace gaitcont
