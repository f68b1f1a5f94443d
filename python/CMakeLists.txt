# The Python module `gaitcont`: the package python/gaitcont/ (result types, re-exports) and the
# pybind11 extension gaitcont._gaitcont built against the shared library. Both land in
# ${CMAKE_CURRENT_BINARY_DIR}/gaitcont, so that PYTHONPATH=<build>/python imports the package
# (docs/python.md). The interpreter defaults to Debian's /usr/bin/python3, which carries
# numpy, pytest and matplotlib (a pyenv python3 on PATH would not); -DPython_EXECUTABLE=...
# chooses another.
set(PYBIND11_FINDPYTHON ON)
set(Python_EXECUTABLE /usr/bin/python3 CACHE FILEPATH "The Python interpreter of the module")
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
  src/analysis.cc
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

# Installed into the interpreter's dist-packages under CMAKE_INSTALL_PREFIX, where Debian's
# python3 looks: /usr/lib/python3/dist-packages for the prefix /usr, else
# <prefix>/lib/python3.X/dist-packages (/usr/local/lib/python3.X/dist-packages by default).
if(CMAKE_INSTALL_PREFIX STREQUAL "/usr")
  set(gaitcont_python_dir lib/python3/dist-packages)
else()
  set(gaitcont_python_dir lib/python${Python_VERSION_MAJOR}.${Python_VERSION_MINOR}/dist-packages)
endif()
set(GAITCONT_PYTHON_INSTALL_DIR ${gaitcont_python_dir} CACHE STRING
    "Where the Python package is installed, relative to CMAKE_INSTALL_PREFIX")
# The library through a relative RPATH, right for any prefix given at install time.
file(RELATIVE_PATH gaitcont_python_to_lib /prefix/${GAITCONT_PYTHON_INSTALL_DIR}/gaitcont
     /prefix/${CMAKE_INSTALL_LIBDIR})
set_target_properties(gaitcont_python PROPERTIES INSTALL_RPATH "$ORIGIN/${gaitcont_python_to_lib}")
install(TARGETS gaitcont_python LIBRARY DESTINATION ${GAITCONT_PYTHON_INSTALL_DIR}/gaitcont)
install(FILES gaitcont/__init__.py gaitcont/_types.py
        DESTINATION ${GAITCONT_PYTHON_INSTALL_DIR}/gaitcont)
