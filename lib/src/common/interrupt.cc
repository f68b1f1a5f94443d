// The process's one stop flag and the per-thread stop token of common/interrupt.h.
#include "gaitcont/common/interrupt.h"

namespace gaitcont::internal {

constinit std::atomic<bool> interrupt_requested{false};
constinit thread_local std::stop_token call_stop_token;

}  // namespace gaitcont::internal
