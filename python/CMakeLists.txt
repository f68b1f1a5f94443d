# The Python module `gaitcont`: the package python/gaitcont/ (result types, re-exports) and the
# pybind11 extension gaitcont._gaitcont built against the static library. Both land in
# ${CMAKE_CURRENT_BINARY_DIR}/gaitcont, so that PYTHONPATH=<build>/python imports the package
# (docs/python.md). The interpreter is pinned to Debian's /usr/bin/python3, which carries
# numpy, pytest and matplotlib (a pyenv python3 on PATH would not).
set(PYBIND11_FINDPYTHON ON)
set(Python_EXECUTABLE /usr/bin/python3)
find_package(Python 3 REQUIRED COMPONENTS Interpreter Development.Module)
find_package(pybind11 CONFIG REQUIRED)

set(GAITCONT_PYTHON_PACKAGE_DIR ${CMAKE_CURRENT_BINARY_DIR}/gaitcont)

# NO_EXTRAS: no link-time optimisation (the library is not built with it, and the serial LTO
# link costs a minute on a shared machine) and no stripping.
pybind11_add_module(gaitcont_python MODULE NO_EXTRAS
  src/module.cc
  src/common.cc
  src/params.cc
  src/simulate.cc
  src/gait.cc
  src/branch.cc
  src/optimize.cc
  src/curve.cc
)
set_target_properties(gaitcont_python PROPERTIES
  OUTPUT_NAME _gaitcont
  LIBRARY_OUTPUT_DIRECTORY ${GAITCONT_PYTHON_PACKAGE_DIR})
target_link_libraries(gaitcont_python PRIVATE gaitcont::gaitcont)
# pybind11's own headers come from /usr/include via pybind11::headers as SYSTEM includes, so
# the project's warnings apply to our sources only.
gaitcont_set_warnings(gaitcont_python)
gaitcont_pch(gaitcont_python python ${GAITCONT_PCH_COMMON} <pybind11/pybind11.h> <pybind11/stl.h> <pybind11/complex.h>
             <pybind11/numpy.h> <nlohmann/json.hpp>)

# The pure-Python part of the package, copied next to the extension (re-copied when changed).
foreach(file __init__.py _types.py)
  configure_file(gaitcont/${file} ${GAITCONT_PYTHON_PACKAGE_DIR}/${file} COPYONLY)
endforeach()
