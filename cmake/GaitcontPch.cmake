# Precompiled headers (CI time, docs/performance.md): the heavy headers that nearly every TU
# of a target parses again (Eigen, odeint and the model templates through gaitcont/models.h,
# fmt, nlohmann-json, GoogleTest, CLI11, pybind11) are parsed once per group of targets.
# The first target of a group compiles the header; the others reuse it (REUSE_FROM needs
# identical compile flags, which the targets of one group have: gaitcont_add_test,
# gaitcont_add_bench). -DGAITCONT_PCH=OFF builds without them.
option(GAITCONT_PCH "Precompiled headers for the heavy common headers" ON)

# The headers shared by the library, the command line, the tests and the benchmarks.
set(GAITCONT_PCH_COMMON
  <algorithm> <cmath> <functional> <memory> <stdexcept> <string> <string_view> <vector>
  <fmt/format.h> <fmt/ranges.h> <gaitcont/models.h>)

# gaitcont_pch(TARGET GROUP HEADER...): precompiled HEADERs for TARGET, shared by the targets
# of GROUP.
function(gaitcont_pch target group)
  if(NOT GAITCONT_PCH)
    return()
  endif()
  get_property(owner GLOBAL PROPERTY GAITCONT_PCH_OWNER_${group})
  if(owner)
    target_precompile_headers(${target} REUSE_FROM ${owner})
  else()
    target_precompile_headers(${target} PRIVATE ${ARGN})
    set_property(GLOBAL PROPERTY GAITCONT_PCH_OWNER_${group} ${target})
  endif()
endfunction()
