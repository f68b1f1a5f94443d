// A process-wide request to stop long computations: set by the command line's SIGINT handler
// and by the Python module on KeyboardInterrupt.
//
// The stance integration checks it once per accepted integrator step (one relaxed atomic
// load) and ends the step with StepOutcome::kInterrupted, so every solver, continuation and
// optimiser above it winds down within a few map evaluations without knowing about signals.
// Callers that see InterruptRequested() after a computation discard its results.
#pragma once

#include <atomic>

namespace gaitcont {

namespace internal {
inline std::atomic<bool> interrupt_requested{false};
}  // namespace internal

// Async-signal-safe (a lock-free atomic store).
inline void RequestInterrupt() noexcept {
  internal::interrupt_requested.store(true, std::memory_order_relaxed);
}
inline void ClearInterrupt() noexcept {
  internal::interrupt_requested.store(false, std::memory_order_relaxed);
}
inline bool InterruptRequested() noexcept {
  return internal::interrupt_requested.load(std::memory_order_relaxed);
}

static_assert(std::atomic<bool>::is_always_lock_free, "RequestInterrupt must be signal-safe");

}  // namespace gaitcont
