# model tests: the seed walker's equations, impact, stance invariants and gait identities,
# its parameters, parameter files / --set, and the stance flow's inlined sincos.
gaitcont_add_test(torso_biped_test torso_biped_test.cc)
gaitcont_add_test(torso_biped_impact_test torso_biped_impact_test.cc)
gaitcont_add_test(torso_biped_stance_test torso_biped_stance_test.cc)
gaitcont_add_test(torso_biped_params_test torso_biped_params_test.cc)
gaitcont_add_test(parameter_settings_test parameter_settings_test.cc)
gaitcont_add_test(sincos_test sincos_test.cc)
