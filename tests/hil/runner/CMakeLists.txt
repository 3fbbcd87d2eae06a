fopid_add_gtest(test_scenario unit test_scenario.cpp LIBS fopid_hil_runner)
fopid_add_gtest(test_plant_loop unit test_plant_loop.cpp LIBS fopid_hil_runner)
