# A model compiled outside gaitcont: the compass-gait biped as a plugin, built against the
# installed package (docs/plugins.md).
#
#   cmake -S examples/own_model -B build/own_model -G Ninja -DCMAKE_PREFIX_PATH=<prefix>
#   cmake --build build/own_model
#   gaitcont --plugin build/own_model/libcompass_gait.so gait --model compass_gait
cmake_minimum_required(VERSION 3.25)
project(own_model LANGUAGES CXX)

if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

find_package(gaitcont 0.2 CONFIG REQUIRED)

# MODULE: a library to dlopen, not to link. It links gaitcont::gaitcont, the shared library
# the command line and the Python module use too: the plugin registers into their registry.
add_library(compass_gait MODULE compass_gait_plugin.cc)
target_link_libraries(compass_gait PRIVATE gaitcont::gaitcont)
target_compile_options(compass_gait PRIVATE -Wall -Wextra)
