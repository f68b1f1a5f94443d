# cmake -P install_test.cmake -DBUILD_DIR=... -DSOURCE_DIR=... -DWORK_DIR=... -DCXX=...
#       -DGENERATOR=... [-DPYTHON_DIR=lib/python3.X/dist-packages]
# Installs BUILD_DIR into WORK_DIR/prefix, builds examples/own_model against it, and runs the
# installed gaitcont (and python3 with the installed package) on the example's plugin.
cmake_minimum_required(VERSION 3.25)

set(prefix ${WORK_DIR}/prefix)
set(example ${WORK_DIR}/own_model)
file(REMOVE_RECURSE ${WORK_DIR})
file(MAKE_DIRECTORY ${WORK_DIR})

# run(NAME OUT COMMAND...): runs the command, fails the test unless it exits 0; its stdout
# and stderr together in OUT.
function(run name out)
  execute_process(COMMAND ${ARGN} RESULT_VARIABLE rc OUTPUT_VARIABLE text ERROR_VARIABLE text
                  WORKING_DIRECTORY ${WORK_DIR})
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "${name} failed (${rc}): ${ARGN}\n${text}")
  endif()
  message(STATUS "${name}: ok")
  set(${out} "${text}" PARENT_SCOPE)
endfunction()

function(expect name text regex)
  if(NOT text MATCHES "${regex}")
    message(FATAL_ERROR "${name}: no match for '${regex}' in\n${text}")
  endif()
endfunction()

run("install" out ${CMAKE_COMMAND} --install ${BUILD_DIR} --prefix ${prefix})
foreach(f bin/gaitcont include/gaitcont/version.h include/gaitcont/register_model.h)
  if(NOT EXISTS ${prefix}/${f})
    message(FATAL_ERROR "install: ${prefix}/${f} is missing")
  endif()
endforeach()
file(GLOB config ${prefix}/lib*/cmake/gaitcont/gaitcontConfigVersion.cmake
                 ${prefix}/lib/*/cmake/gaitcont/gaitcontConfigVersion.cmake)
if(NOT config)
  message(FATAL_ERROR "install: no gaitcontConfigVersion.cmake under ${prefix}")
endif()

run("configure the example" out ${CMAKE_COMMAND} -S ${SOURCE_DIR}/examples/own_model
    -B ${example} -G ${GENERATOR} -DCMAKE_CXX_COMPILER=${CXX} -DCMAKE_BUILD_TYPE=Release
    -DCMAKE_PREFIX_PATH=${prefix})
run("build the example" out ${CMAKE_COMMAND} --build ${example})
set(plugin ${example}/libcompass_gait.so)
set(gaitcont ${prefix}/bin/gaitcont)

run("models" out ${gaitcont} --plugin ${plugin} models)
expect("models" "${out}" "compass_gait\n  compass-gait biped")
expect("models" "${out}" "\n    m_H +kg +default 10 ")
expect("models" "${out}" "\n    phi +rad ")
# What the model declares of itself, unknown to the library: its monitor and failure kind.
expect("models" "${out}" "monitor: stance_rate \\(-theta1dot, rad/s\\)")
expect("models" "${out}" "failures: leg_down \\(physical")

set(number "[-+]?[0-9]+\\.[0-9]+(e[-+]?[0-9]+)?")
run("gait" out ${gaitcont} --plugin ${plugin} gait --model compass_gait)
expect("gait" "${out}" "Floquet multipliers")
expect("gait" "${out}" "max \\|multiplier\\| = ${number}")

run("continue" out ${gaitcont} --plugin ${plugin} continue --model compass_gait --param phi
    --from 0.05 --to 0.06 --step 0.005 --threads 1 --csv ${WORK_DIR}/branch.csv)
expect("continue" "${out}" "branch phi: [0-9]+ points")
# Every point of the branch has a finite largest multiplier.
file(STRINGS ${WORK_DIR}/branch.csv rows)
list(POP_FRONT rows header)
string(REPLACE "," ";" columns "${header}")
list(FIND columns max_multiplier_abs column)
if(column LESS 0 OR NOT rows)
  message(FATAL_ERROR "continue: no max_multiplier_abs column or no points in\n${header}")
endif()
foreach(row IN LISTS rows)
  string(REPLACE "," ";" fields "${row}")
  list(GET fields ${column} mu)
  if(NOT mu MATCHES "^[0-9]+(\\.[0-9]+)?(e[-+]?[0-9]+)?$")
    message(FATAL_ERROR "continue: max_multiplier_abs '${mu}' is not a finite number: ${row}")
  endif()
endforeach()
list(LENGTH rows points)
message(STATUS "continue: ${points} points, multipliers finite")
# The branch's monitor column is named for the model's monitor.
if(NOT header MATCHES ",stance_rate_min,")
  message(FATAL_ERROR "continue: no stance_rate_min column in\n${header}")
endif()

if(PYTHON_DIR)
  set(script "import math, sys, gaitcont
names = gaitcont.load_plugin(sys.argv[1])
assert names == ['compass_gait'], names
assert any(m['name'] == 'compass_gait' and 'm_H' in m['parameters'] for m in gaitcont.models())
g = gaitcont.gait(model='compass_gait')
mu = [float(m) for m in g.multipliers_abs]
assert mu and all(math.isfinite(m) for m in mu), mu
print('python: multipliers', mu)")
  run("python" out ${CMAKE_COMMAND} -E env PYTHONPATH=${prefix}/${PYTHON_DIR}
      PYTHONDONTWRITEBYTECODE=1 /usr/bin/python3 -c "${script}" ${plugin})
  message(STATUS "${out}")
endif()
