fopid_add_gtest(test_q31 unit test_q31.cpp LIBS fopid_common)
fopid_add_gtest(test_table unit test_table.cpp LIBS fopid_common)
fopid_add_gtest(test_controller unit test_controller.cpp LIBS fopid_common)
fopid_add_gtest(test_derivative_split unit test_derivative_split.cpp LIBS fopid_common)
