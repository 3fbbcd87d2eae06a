fopid_add_gtest(test_scenario unit test_scenario.cpp LIBS fopid_hil_runner)
fopid_add_gtest(test_plant_loop unit test_plant_loop.cpp LIBS fopid_hil_runner)
fopid_add_gtest(test_runner_cli cli test_runner_cli.cpp LIBS fopid_hil_test_support)
add_dependencies(test_runner_cli fopid-hil-run fopid-hil-plant fopid-hil-study fopid-ctrl fopid_test_emit_coeffs)
