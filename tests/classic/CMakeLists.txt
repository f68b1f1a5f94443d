# Validation against published walkers: the rimless wheel, the simplest walking
# model and the compass gait (the seed model in its compass-gait limit), each checked against
# data/benchmarks/*.yaml; the kneed walker (two phases per step) by its physics; plus the
# command line over the registered models.
gaitcont_add_test(rimless_wheel_test rimless_wheel_test.cc)
target_link_libraries(rimless_wheel_test PRIVATE yaml-cpp)
gaitcont_add_test(simplest_walker_test simplest_walker_test.cc)
target_link_libraries(simplest_walker_test PRIVATE yaml-cpp)
gaitcont_add_test(compass_gait_test compass_gait_test.cc)
target_link_libraries(compass_gait_test PRIVATE yaml-cpp)
gaitcont_add_test(kneed_walker_test kneed_walker_test.cc)
target_link_libraries(kneed_walker_test PRIVATE yaml-cpp)
gaitcont_add_test(classic_cli_test classic_cli_test.cc)
target_link_libraries(classic_cli_test PRIVATE yaml-cpp)
# The compass gait's model is the plugin example's (examples/own_model/compass_gait.h).
target_include_directories(compass_gait_test PRIVATE ${PROJECT_SOURCE_DIR})
