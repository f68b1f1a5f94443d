// A stop request is per call: a stopped call's token ends that computation (and the worker
// threads it starts) and no other; the process-wide flag is never touched by it.
#include <gtest/gtest.h>

#include <atomic>
#include <stop_token>
#include <thread>
#include <vector>

#include "gaitcont/common/interrupt.h"
#include "gaitcont/continuation/gait_finder.h"
#include "gaitcont/internal/worker_pool.h"
#include "gaitcont/io/specs.h"
#include "gaitcont/models.h"
#include "gaitcont/scan/grid.h"
#include "gaitcont/scan/scan.h"

namespace gaitcont {
namespace {

GaitResult TableIGait() {
  auto map = MakeReturnMap("torso_biped");
  GaitFinderOptions o;
  o.gait.floquet_fd = false;
  return FindGait(*map, o);
}

std::stop_source Stopped() {
  std::stop_source s;
  s.request_stop();
  return s;
}

TEST(StopTokenTest, AStoppedCallFindsNothingAndTheNextCallIsUnaffected) {
  const GaitResult reference = TableIGait();
  ASSERT_TRUE(reference.converged);
  {
    const std::stop_source stop = Stopped();
    const InterruptScope scope(stop.get_token());
    EXPECT_TRUE(InterruptRequested());
    const GaitResult g = TableIGait();
    EXPECT_FALSE(g.converged);
  }
  EXPECT_FALSE(InterruptRequested());
  EXPECT_FALSE(internal::interrupt_requested.load());
  const GaitResult again = TableIGait();
  ASSERT_TRUE(again.converged);
  EXPECT_EQ(again.fixed_point.z, reference.fixed_point.z);  // bitwise: same computation
}

TEST(StopTokenTest, ScopesNestAndRestore) {
  const std::stop_source stop = Stopped();
  const std::stop_source running;
  {
    const InterruptScope outer(running.get_token());
    EXPECT_FALSE(InterruptRequested());
    {
      const InterruptScope inner(stop.get_token());
      EXPECT_TRUE(InterruptRequested());
    }
    EXPECT_FALSE(InterruptRequested());
  }
  EXPECT_FALSE(InterruptRequested());
}

TEST(StopTokenTest, AnotherThreadsStoppedCallLeavesThisThreadsGaitAlone) {
  const GaitResult reference = TableIGait();
  ASSERT_TRUE(reference.converged);
  std::atomic<bool> done{false};
  std::atomic<int> stopped_runs{0};
  // Thread A keeps running stopped calls for as long as this thread computes.
  std::thread a([&] {
    const std::stop_source stop = Stopped();
    const InterruptScope scope(stop.get_token());
    while (!done) {
      if (!TableIGait().converged) ++stopped_runs;
    }
  });
  // This thread computes until thread A has run stopped calls meanwhile (bounded, so that a
  // thread that never starts fails the test rather than hanging it).
  std::vector<GaitResult> mine;
  while ((mine.size() < 5 || stopped_runs < 3) && mine.size() < 2000) mine.push_back(TableIGait());
  done = true;
  a.join();
  EXPECT_GE(stopped_runs.load(), 3);
  for (const GaitResult& g : mine) {
    ASSERT_TRUE(g.converged);
    EXPECT_EQ(g.fixed_point.z, reference.fixed_point.z);
  }
}

TEST(StopTokenTest, EveryWorkerOfAPoolRunsUnderTheCallersToken) {
  std::atomic<int> saw_stop{0};
  std::atomic<int> ran{0};
  auto worker = [&] {
    ++ran;
    if (InterruptRequested()) ++saw_stop;
  };
  internal::RunOnThreads(4, worker);
  EXPECT_EQ(ran.load(), 4);
  EXPECT_EQ(saw_stop.load(), 0);
  const std::stop_source stop = Stopped();
  const InterruptScope scope(stop.get_token());
  ran = 0;
  internal::RunOnThreads(4, worker);
  EXPECT_EQ(ran.load(), 4);
  EXPECT_EQ(saw_stop.load(), 4);
}

TEST(StopTokenTest, AStoppedCallsScanOnTwoThreadsIsInterrupted) {
  auto map = MakeReturnMap("torso_biped");
  ScanOptions o;
  o.grid = ParseGrid("psi=-0.04:0.04:3,R=0.25:0.4:4");
  o.threads = 2;
  const std::stop_source stop = Stopped();
  const InterruptScope scope(stop.get_token());
  const ScanResult r = RunScan(*map, o);
  EXPECT_TRUE(r.interrupted);
  EXPECT_FALSE(r.IsSolutionUsable());
  EXPECT_FALSE(internal::interrupt_requested.load());
}

}  // namespace
}  // namespace gaitcont
