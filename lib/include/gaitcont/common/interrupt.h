// Requests to stop long computations, at two scopes:
//  - process-wide: RequestInterrupt(), set by the command line's SIGINT handler;
//  - per call: an InterruptScope installs a std::stop_token on the calling thread (the Python
//    module gives each call its own std::stop_source, so a KeyboardInterrupt stops that call
//    and no other). Worker pools hand the token of the thread that started them to every
//    worker (internal/worker_pool.h).
//
// The stance integration checks InterruptRequested() once per accepted integrator step (an
// atomic load and a thread-local read) and ends the step with StepOutcome::kInterrupted, so
// every solver, continuation and optimiser above it winds down within a few map evaluations
// without knowing about signals. Callers that see InterruptRequested() after a computation
// discard its results.
//
// The flag and the token are defined once, in the library (common/interrupt.cc), not as inline
// variables: a model plugin (register_model.h) that inlines these functions then refers to
// the library's state instead of carrying a copy of its own that no signal handler sets.
#pragma once

#include <atomic>
#include <stop_token>
#include <utility>

namespace gaitcont {

namespace internal {
extern std::atomic<bool> interrupt_requested;
// The stop token of the call running on this thread; empty (never stopped) outside a scope.
extern thread_local std::stop_token call_stop_token;
}  // namespace internal

// Async-signal-safe (a lock-free atomic store).
inline void RequestInterrupt() noexcept {
  internal::interrupt_requested.store(true, std::memory_order_relaxed);
}
inline void ClearInterrupt() noexcept {
  internal::interrupt_requested.store(false, std::memory_order_relaxed);
}

// True when the process was interrupted or the current call's stop token was stopped.
inline bool InterruptRequested() noexcept {
  return internal::interrupt_requested.load(std::memory_order_relaxed) ||
         internal::call_stop_token.stop_requested();
}

// The token of the call running on this thread, to hand to threads it starts.
inline std::stop_token CurrentStopToken() noexcept { return internal::call_stop_token; }

// Makes `token` the current call's stop token on this thread for the scope's lifetime
// (restoring the previous one after, so scopes nest).
class InterruptScope {
 public:
  explicit InterruptScope(std::stop_token token) noexcept
      : previous_(std::exchange(internal::call_stop_token, std::move(token))) {}
  ~InterruptScope() { internal::call_stop_token = std::move(previous_); }
  InterruptScope(const InterruptScope&) = delete;
  InterruptScope& operator=(const InterruptScope&) = delete;

 private:
  std::stop_token previous_;
};

static_assert(std::atomic<bool>::is_always_lock_free, "RequestInterrupt must be signal-safe");

}  // namespace gaitcont
