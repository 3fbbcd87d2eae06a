# The packages a fresh Debian 12 gets from scripts/lib/deps.sh cover everything the build reads
# and every program the scripts and tests start (see check_deps_closure.py). It reads the
# compilers' dependency files, so it runs after the whole build, firmware images included.
find_package(Python3 REQUIRED COMPONENTS Interpreter)
set(_check "${CMAKE_CURRENT_SOURCE_DIR}/check_deps_closure.py")
add_test(NAME deps_closure
  COMMAND "${Python3_EXECUTABLE}" "${_check}" --source "${FOPID_SOURCE_ROOT}" --build "${CMAKE_BINARY_DIR}")
set_tests_properties(deps_closure PROPERTIES LABELS deps TIMEOUT 300)

# The check can fail: without libstdc++-arm-none-eabi-newlib (a Recommends of gcc-arm-none-eabi,
# so never installed by an install without recommends) the firmware's C++ headers are outside
# the closure, and the check names the package that holds them (libstdc++-arm-none-eabi-dev,
# which -newlib depends on).
set(_without "${CMAKE_CURRENT_BINARY_DIR}/deps-without-libstdcxx-arm.sh")
add_test(NAME deps_closure_names_a_missing_package
  COMMAND sh -c "sed 's/libstdc++-arm-none-eabi-newlib//' '${FOPID_SOURCE_ROOT}/scripts/lib/deps.sh' > '${_without}' && '${Python3_EXECUTABLE}' '${_check}' --source '${FOPID_SOURCE_ROOT}' --build '${CMAKE_BINARY_DIR}' --deps-file '${_without}'")
set_tests_properties(deps_closure_names_a_missing_package PROPERTIES LABELS deps TIMEOUT 300
  PASS_REGULAR_EXPRESSION "NOT INSTALLED ON A FRESH ROOT: libstdc\\+\\+-arm-none-eabi-(newlib|dev): [^\n]*/include/newlib/c\\+\\+/")
