# The installed product, used as a user would (check_install.sh says what is checked).
add_test(NAME install_and_use COMMAND bash "${CMAKE_CURRENT_SOURCE_DIR}/check_install.sh"
         "${CMAKE_BINARY_DIR}" "${FOPID_SOURCE_ROOT}" "${CMAKE_BINARY_DIR}/test-results/install")
set_tests_properties(install_and_use PROPERTIES LABELS cli TIMEOUT 600)
add_test(NAME every_program_help_has_no_side_effects COMMAND bash "${CMAKE_CURRENT_SOURCE_DIR}/check_help.sh"
         "${CMAKE_BINARY_DIR}/bin" "${CMAKE_BINARY_DIR}/test-results/help")
set_tests_properties(every_program_help_has_no_side_effects PROPERTIES LABELS cli TIMEOUT 300)
