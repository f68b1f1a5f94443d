#include "gaitcont/common/demand.h"

#include <fmt/format.h>

namespace gaitcont::internal {

void DemandFailed(const char* condition, const char* file, int line, const std::string& detail) {
  throw InternalError(fmt::format("internal error: {} failed at {}:{}{}{}", condition, file, line,
                                  detail.empty() ? "" : ": ", detail));
}

}  // namespace gaitcont::internal
