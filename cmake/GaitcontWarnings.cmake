# Warnings for our own targets only (PRIVATE); dependency headers are SYSTEM.
# Warnings become errors where CMAKE_COMPILE_WARNING_AS_ERROR is on (the CI preset).
#
# g++ 12's flow-sensitive warnings (-Warray-bounds, -Wstringop-overflow,
# -Wmaybe-uninitialized) fire on libstdc++'s and odeint's own code once it is inlined into
# ours (std::string concatenation, odeint's stepper copies: GCC bugs 105329, 105651, 107138),
# and more often with precompiled headers, whose inlined code loses its system-header status.
# They stay warnings there, not errors; clang (the sanitizer tree) keeps them as errors.
function(gaitcont_set_warnings target)
  target_compile_options(${target} PRIVATE -Wall -Wextra -Wpedantic -Wshadow)
  if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU")
    target_compile_options(${target} PRIVATE -Wno-error=array-bounds -Wno-error=stringop-overflow
                                             -Wno-error=maybe-uninitialized)
  endif()
endfunction()
