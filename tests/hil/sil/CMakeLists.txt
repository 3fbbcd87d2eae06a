# The SIL suite: the real controller (fopid-ctrl) against the plant process over vcan (UML guest
# on kernels without CAN). One sandbox run serves every scenario; the checks read its outputs.
if(NOT TARGET fopid-ctrl OR NOT TARGET fopid_realize)
  return()
endif()

add_executable(fopid_test_emit_coeffs ../support/emit_paper_coeffs.cpp)
target_link_libraries(fopid_test_emit_coeffs PRIVATE fopid_realize)
fopid_warnings(fopid_test_emit_coeffs)

set(_sil "${CMAKE_BINARY_DIR}/test-results/hil/sil")
set(_scen "${FOPID_SOURCE_ROOT}/hil/scenarios")
file(GLOB _fault_scenarios "${_scen}/faults/*.json")
list(SORT _fault_scenarios)

# fopid_add_sil_gtest(NAME FIXTURE sources... LIBS libs... [TIMEOUT S]): checks on the outputs of
# the run that sets up FIXTURE, found under FOPID_SIL_DIR.
function(fopid_add_sil_gtest name fixture)
  cmake_parse_arguments(ARG "" "TIMEOUT" "LIBS" ${ARGN})
  add_executable(${name} ${ARG_UNPARSED_ARGUMENTS})
  fopid_warnings(${name})
  target_link_libraries(${name} PRIVATE GTest::gtest_main ${ARG_LIBS})
  target_compile_definitions(${name} PRIVATE FOPID_SOURCE_DIR="${FOPID_SOURCE_ROOT}"
    FOPID_BINARY_DIR="${CMAKE_BINARY_DIR}" FOPID_SIL_DIR="${_sil}")
  set(_properties LABELS sil FIXTURES_REQUIRED ${fixture} DISCOVERY_TIMEOUT 60)
  if(ARG_TIMEOUT)
    list(APPEND _properties TIMEOUT ${ARG_TIMEOUT})
  endif()
  gtest_discover_tests(${name} PROPERTIES ${_properties})
endfunction()

add_test(NAME sil_emit_coefficients COMMAND fopid_test_emit_coeffs "${_sil}/coeffs")
set_tests_properties(sil_emit_coefficients PROPERTIES LABELS sil FIXTURES_SETUP sil_coeffs)

add_test(NAME sil_scenarios_over_vcan
  COMMAND fopid-hil-run --out "${_sil}/runs" --coeffs-dir "${_sil}/coeffs"
          "${_scen}/b1_step.json" "${_scen}/b2_step.json" "${_scen}/b2_step_noise.json" "${_scen}/b1_step_dmeas.json"
          "${_scen}/b2_step_dmeas.json" ${_fault_scenarios} "${_scen}/realtime_b2_1s.json")
set_tests_properties(sil_scenarios_over_vcan PROPERTIES LABELS sil TIMEOUT 900
  FIXTURES_REQUIRED sil_coeffs FIXTURES_SETUP sil_results)
add_dependencies(fopid_test_emit_coeffs fopid-ctrl fopid-hil-run fopid-hil-plant)

fopid_add_sil_gtest(test_sil_results sil_results test_sil_results.cpp LIBS fopid_hil_runner fopid_hil_test_support)

# Determinism: three of those scenarios again, in a second sandbox boot, must give the same bytes.
add_test(NAME sil_repeat_over_vcan
  COMMAND fopid-hil-run --out "${_sil}/repeat" --coeffs-dir "${_sil}/coeffs" --no-plot --bus-log none
          "${_scen}/b1_step.json" "${_scen}/faults/loss.json" "${_scen}/faults/bad_crc.json")
# It also requires the first run, so that requiring sil_repeat brings both (gtest_discover_tests
# splits a list-valued FIXTURES_REQUIRED and keeps only its first entry).
set_tests_properties(sil_repeat_over_vcan PROPERTIES LABELS sil TIMEOUT 600
  FIXTURES_REQUIRED "sil_coeffs;sil_results" FIXTURES_SETUP sil_repeat)
# Across backends: the same three through the QEMU guest (wherever the first two used UML or a
# host vcan, this compares backends; under FOPID_SANDBOX_MODE=qemu it is QEMU three times).
add_test(NAME sil_repeat_qemu_over_vcan
  COMMAND fopid-hil-run --out "${_sil}/repeat-qemu" --coeffs-dir "${_sil}/coeffs" --no-plot --bus-log none
          --sandbox qemu
          "${_scen}/b1_step.json" "${_scen}/faults/loss.json" "${_scen}/faults/bad_crc.json")
set_tests_properties(sil_repeat_qemu_over_vcan PROPERTIES LABELS sil TIMEOUT 600
  FIXTURES_REQUIRED "sil_coeffs;sil_results;sil_repeat" FIXTURES_SETUP sil_repeat_qemu)
fopid_add_sil_gtest(test_sil_determinism sil_repeat_qemu test_sil_determinism.cpp
  LIBS fopid_hil_runner fopid_hil_test_support nlohmann_json::nlohmann_json)

# The same runs against the design core's in-process simulation (fopid-tune simulate).
fopid_add_sil_gtest(test_sil_vs_design_core sil_results test_sil_vs_design_core.cpp
  LIBS fopid_hil_test_support nlohmann_json::nlohmann_json)
add_dependencies(test_sil_vs_design_core fopid-tune)

# One LSB of the measured voltage against the command: the DBC scaling must not let the FOPID
# derivative (high-frequency gain near 1e5) turn quantisation into chatter.
fopid_add_sil_gtest(test_quantisation_noise sil_coeffs test_quantisation_noise.cpp LIBS fopid_hil_runner fopid_realize)

# Step metrics of the derivative-on-measurement runs against the design core's continuous loop.
fopid_add_sil_gtest(test_sil_prediction sil_results test_sil_prediction.cpp LIBS fopid_design fopid_hil_test_support)

# Robustness study (paper Table 2 pair D1/D2 at loop-gain x1, 3, 5, 8, 12, 17) over vcan, its
# table and plots (fopid-hil-study), and the checks on them.
file(GLOB _robust_scenarios "${_scen}/robustness/*.json")
list(SORT _robust_scenarios)
add_test(NAME sil_robustness_over_vcan
  COMMAND fopid-hil-run --out "${_sil}/robust-runs" --coeffs-dir "${_sil}/coeffs" --no-plot --bus-log none
          ${_robust_scenarios})
set_tests_properties(sil_robustness_over_vcan PROPERTIES LABELS sil TIMEOUT 900
  FIXTURES_REQUIRED sil_coeffs FIXTURES_SETUP sil_robust_runs)
add_test(NAME sil_robustness_table
  COMMAND fopid-hil-study --runs "${_sil}/robust-runs" --out "${_sil}/robustness" ${_robust_scenarios})
set_tests_properties(sil_robustness_table PROPERTIES LABELS sil FIXTURES_REQUIRED sil_robust_runs
  FIXTURES_SETUP sil_robustness)
add_dependencies(fopid_test_emit_coeffs fopid-hil-study)

fopid_add_sil_gtest(test_sil_robustness sil_robustness test_sil_robustness.cpp LIBS fopid_hil_runner fopid_hil_test_support)

# cansend / canplayer / candump -L against fopid-ctrl in its own sandbox.
fopid_add_sil_gtest(test_sil_interop sil_coeffs test_sil_interop.cpp LIBS fopid_hil_runner fopid_hil_test_support
  TIMEOUT 300)
add_dependencies(test_sil_interop fopid-ctrl)
