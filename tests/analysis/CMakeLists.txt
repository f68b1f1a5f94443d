# The gait analyses (analysis/): floor-height steps, the gait sensitivity norm, Lyapunov
# exponents, orbit diagrams, the largest step down and up survived, and their commands.
gaitcont_add_test(floor_step_test floor_step_test.cc)
gaitcont_add_test(gait_sensitivity_test gait_sensitivity_test.cc)
gaitcont_add_test(lyapunov_test lyapunov_test.cc)
gaitcont_add_test(orbit_diagram_test orbit_diagram_test.cc)
gaitcont_add_test(floor_step_limits_test floor_step_limits_test.cc)
if(TARGET gaitcont_cli)
  gaitcont_add_test(analysis_cli_test analysis_cli_test.cc)
endif()
