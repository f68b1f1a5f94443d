// Checks of the library's own invariants (programmer errors), apart from the checks of user
// input, which throw std::invalid_argument naming the field and its allowed range.
//
// GAITCONT_DEMAND(condition) is always on (Release included), as Drake's DRAKE_DEMAND: a
// broken invariant means a result cannot be trusted. It throws InternalError, which names the
// condition and where it failed, rather than aborting: the command line reports it and exits 1,
// and the Python module raises it as RuntimeError, with no result that looks valid.
#pragma once

#include <stdexcept>
#include <string>

namespace gaitcont {

class InternalError : public std::logic_error {
 public:
  using std::logic_error::logic_error;
};

namespace internal {
[[noreturn]] void DemandFailed(const char* condition, const char* file, int line,
                               const std::string& detail);
}  // namespace internal

}  // namespace gaitcont

// GAITCONT_DEMAND(condition) or GAITCONT_DEMAND(condition, detail): detail is a std::string
// built only when the condition fails.
#define GAITCONT_DEMAND(condition, ...)                                           \
  do {                                                                            \
    if (!(condition)) [[unlikely]] {                                              \
      ::gaitcont::internal::DemandFailed(#condition, __FILE__, __LINE__,          \
                                         ::std::string(__VA_OPT__(__VA_ARGS__))); \
    }                                                                             \
  } while (false)
