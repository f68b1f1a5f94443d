# optimisation tests
gaitcont_add_test(optimizer_test optimizer_test.cc)
gaitcont_add_test(gait_optimizer_test gait_optimizer_test.cc)
if(TARGET gaitcont_cli)
  gaitcont_add_test(optimize_cli_test optimize_cli_test.cc)
endif()
