// The MPI distribution of `gaitcont scan` (declared in scan_mpi.h). MPI stays out of the
// library: the library solves lines (scan/scan.h), this file moves them between ranks.
//
// Ranks take contiguous blocks of the lines still to do (four per rank, dealt round-robin),
// each solved on the rank's threads;
// every finished line is sent to rank 0 (tag kLineTag: int64 line, then the rows' bytes) as
// it finishes, and rank 0 appends it to the checkpoint, so a killed run keeps what any rank
// finished. Each rank ends with a kDoneTag message (int64 lines computed, int64 interrupted).
// Rank 0 computes its own block on a worker thread while its main thread receives; only main
// thread calls MPI on rank 0; on the other ranks the calls come from the thread that runs
// ComputeLines' sink, serialised by it: MPI_THREAD_SERIALIZED is requested.
#include <fmt/format.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cstdint>
#include <cstdlib>
#include <cstring>
#include <exception>
#include <functional>
#include <iostream>
#include <map>
#include <mutex>
#include <stdexcept>
#include <string>
#include <thread>
#include <vector>

#include "gaitcont/common/interrupt.h"
#include "gaitcont/scan/scan.h"
#include "scan_mpi.h"

#ifdef GAITCONT_HAVE_MPI
#include <mpi.h>
#endif

namespace gaitcont::cli {

namespace {

// The launcher's word that we are one of several ranks (Open MPI, PMI, PMIx).
int LaunchedRanks() {
  for (const char* var : {"OMPI_COMM_WORLD_SIZE", "PMI_SIZE", "PMIX_SIZE"}) {
    if (const char* v = std::getenv(var)) return std::max(1, std::atoi(v));
  }
  return 0;
}

}  // namespace

#ifdef GAITCONT_HAVE_MPI

namespace {
constexpr int kLineTag = 1;
constexpr int kDoneTag = 2;
constexpr std::size_t kBlocksPerRank = 4;

// A barrier that sleeps while it waits: a rank done early would otherwise spin in
// MPI_Finalize, taking a core from the ranks still working.
void SleepingBarrier() {
  MPI_Request request;
  MPI_Ibarrier(MPI_COMM_WORLD, &request);
  for (int done = 0;;) {
    MPI_Test(&request, &done, MPI_STATUS_IGNORE);
    if (done) return;
    std::this_thread::sleep_for(std::chrono::milliseconds(2));
  }
}
}  // namespace

MpiSession::MpiSession() {
  if (LaunchedRanks() == 0) return;
  int provided = 0;
  MPI_Init_thread(nullptr, nullptr, MPI_THREAD_SERIALIZED, &provided);
  if (provided < MPI_THREAD_SERIALIZED) {
    MPI_Finalize();
    throw std::runtime_error("MPI does not provide MPI_THREAD_SERIALIZED");
  }
  world_.active = true;
  MPI_Comm_rank(MPI_COMM_WORLD, &world_.rank);
  MPI_Comm_size(MPI_COMM_WORLD, &world_.size);
}

MpiSession::~MpiSession() {
  if (!world_.active) return;
  if (std::uncaught_exceptions() > 0 && !together_ && world_.size > 1) {
    MPI_Abort(MPI_COMM_WORLD, 1);  // the other ranks may wait for this one: end them all
  }
  SleepingBarrier();
  MPI_Finalize();
}

bool MpiAllOk(const MpiWorld& world, bool ok) {
  if (!world.active) return ok;
  int mine = ok ? 1 : 0, all = 0;
  MPI_Allreduce(&mine, &all, 1, MPI_INT, MPI_MIN, MPI_COMM_WORLD);
  return all == 1;
}

std::vector<long> MpiBroadcastLines(const MpiWorld& world, std::vector<long> lines) {
  if (!world.active) return lines;
  std::int64_t n = static_cast<std::int64_t>(lines.size());
  MPI_Bcast(&n, 1, MPI_INT64_T, 0, MPI_COMM_WORLD);
  std::vector<std::int64_t> buf(lines.begin(), lines.end());
  buf.resize(static_cast<std::size_t>(n));
  if (n > 0) MPI_Bcast(buf.data(), static_cast<int>(n), MPI_INT64_T, 0, MPI_COMM_WORLD);
  return {buf.begin(), buf.end()};
}

MpiRun MpiComputeLines(const MpiWorld& world, const ScanSetup& setup, const std::vector<long>& todo,
                       int threads, long stop_after, ScanCheckpoint* checkpoint,
                       std::map<long, std::string>* lines,
                       const std::function<void(long points)>& progress) {
  // This rank's blocks: todo cut into kBlocksPerRank * size contiguous blocks, dealt out
  // round-robin. The cost of a line varies smoothly across a design map (failing points cost
  // 10-50 gaits), so one block per rank leaves the ranks uneven (60:40 on the 61 x 51 map);
  // four each even it out while keeping the blocks contiguous.
  const std::size_t total = todo.size(), n = static_cast<std::size_t>(world.size);
  const std::size_t r = static_cast<std::size_t>(world.rank);
  const std::size_t blocks = std::min(total, kBlocksPerRank * n);
  std::vector<long> block;
  for (std::size_t b = r; b < blocks; b += n) {
    block.insert(block.end(), todo.begin() + static_cast<long>(total * b / blocks),
                 todo.begin() + static_cast<long>(total * (b + 1) / blocks));
  }
  const long points = setup.grid().line_length();
  MpiRun out;
  if (world.rank != 0) {
    const LinesRun lr =
        ComputeLines(setup, block, threads, stop_after, [](long line, const std::string& text) {
          std::vector<char> msg(sizeof(std::int64_t) + text.size());
          const std::int64_t l = line;
          std::memcpy(msg.data(), &l, sizeof l);
          std::memcpy(msg.data() + sizeof l, text.data(), text.size());
          MPI_Send(msg.data(), static_cast<int>(msg.size()), MPI_BYTE, 0, kLineTag, MPI_COMM_WORLD);
        });
    std::int64_t done[2] = {lr.computed, (lr.interrupted || lr.stopped) ? 1 : 0};
    MPI_Send(done, 2, MPI_INT64_T, 0, kDoneTag, MPI_COMM_WORLD);
    out.computed = lr.computed;
    out.interrupted = done[1] != 0;
    return out;
  }
  // Rank 0: compute the own block on a worker thread, receive on this one.
  std::mutex mutex;
  std::exception_ptr error;
  LinesRun local;
  std::atomic<bool> local_done{false};
  std::atomic<bool> failed{false};  // this thread failed: the worker stops at its next line
  auto accept = [&](long line, std::string text) {
    if (failed) throw std::runtime_error("scan: stopped after an error on rank 0");
    const std::lock_guard<std::mutex> lock(mutex);
    if (checkpoint) checkpoint->Append(line, text);
    lines->emplace(line, std::move(text));
    if (progress) progress(points);
  };
  std::thread worker([&]() {
    try {
      local = ComputeLines(setup, block, threads, stop_after,
                           [&](long line, const std::string& text) { accept(line, text); });
    } catch (...) {
      error = std::current_exception();
    }
    local_done = true;
  });
  // An exception below (a failed checkpoint append) must not leave the worker joinable:
  // it is told to stop and joined first.
  struct JoinOnExit {
    std::thread& worker;
    std::atomic<bool>& failed;
    ~JoinOnExit() {
      if (worker.joinable()) {
        failed = true;
        worker.join();
      }
    }
  } join_on_exit{worker, failed};
  int pending = world.size - 1;
  while (pending > 0 || !local_done) {
    int flag = 0;
    MPI_Status st;
    MPI_Iprobe(MPI_ANY_SOURCE, MPI_ANY_TAG, MPI_COMM_WORLD, &flag, &st);
    if (!flag) {
      // Polling with a sleep rather than a blocking receive: Open MPI's blocking calls spin
      // and would take a core from this rank's worker.
      std::this_thread::sleep_for(std::chrono::milliseconds(2));
      continue;
    }
    if (st.MPI_TAG == kDoneTag) {
      std::int64_t done[2];
      MPI_Recv(done, 2, MPI_INT64_T, st.MPI_SOURCE, kDoneTag, MPI_COMM_WORLD, MPI_STATUS_IGNORE);
      out.computed += done[0];
      out.interrupted = out.interrupted || done[1] != 0;
      --pending;
      continue;
    }
    int count = 0;
    MPI_Get_count(&st, MPI_BYTE, &count);
    std::vector<char> msg(static_cast<std::size_t>(count));
    MPI_Recv(msg.data(), count, MPI_BYTE, st.MPI_SOURCE, kLineTag, MPI_COMM_WORLD,
             MPI_STATUS_IGNORE);
    std::int64_t line = 0;
    std::memcpy(&line, msg.data(), sizeof line);
    accept(static_cast<long>(line),
           std::string(msg.data() + sizeof line, msg.size() - sizeof line));
  }
  worker.join();
  if (error) std::rethrow_exception(error);
  out.computed += local.computed;
  out.interrupted = out.interrupted || local.interrupted || local.stopped || InterruptRequested();
  return out;
}

#else  // !GAITCONT_HAVE_MPI

MpiSession::MpiSession() {
  if (LaunchedRanks() > 1) {
    throw std::invalid_argument(
        "mpirun: this gaitcont was built without MPI (install libopenmpi-dev and reconfigure); "
        "allowed: run it without mpirun, on threads (--threads)");
  }
}

MpiSession::~MpiSession() = default;

bool MpiAllOk(const MpiWorld&, bool ok) { return ok; }

std::vector<long> MpiBroadcastLines(const MpiWorld&, std::vector<long> lines) { return lines; }

MpiRun MpiComputeLines(const MpiWorld&, const ScanSetup&, const std::vector<long>&, int, long,
                       ScanCheckpoint*, std::map<long, std::string>*,
                       const std::function<void(long points)>&) {
  throw std::logic_error("MpiComputeLines without MPI");
}

#endif  // GAITCONT_HAVE_MPI

void MpiSession::ReportAbort(std::string_view what) const {
  if (!world_.active || together_ || world_.size <= 1) return;
  std::cerr << fmt::format("gaitcont: failed on MPI rank {}: {}\n", world_.rank, what)
            << std::flush;
}

}  // namespace gaitcont::cli
