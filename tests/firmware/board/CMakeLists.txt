# Tests of the firmware boards: portable driver logic on the host (unit), the image guards
# (heap, budgets) on the cross builds, and the QEMU PIL runs (pil).
if(EXISTS "${CMAKE_CURRENT_SOURCE_DIR}/linux/CMakeLists.txt")
  add_subdirectory(linux)
endif()

fopid_add_gtest(test_bxcan_timing unit test_bxcan_timing.cpp LIBS fopid_common)
fopid_add_gtest(test_bxcan_filters unit test_bxcan_filters.cpp LIBS fopid_common)
fopid_add_gtest(test_frame_record unit test_frame_record.cpp LIBS fopid_common)
fopid_add_gtest(test_rx_queues unit test_rx_queues.cpp LIBS fopid_common)

# The coefficient tables of the firmware images and PIL tests (see pil_designs.cpp).
add_executable(fopid-pil-designs pil_designs.cpp)
fopid_warnings(fopid-pil-designs)
target_link_libraries(fopid-pil-designs PRIVATE fopid_design fopid_realize)
set(_pil_headers "")
foreach(n 2 5)
  foreach(r f32 q31)
    list(APPEND _pil_headers "${FOPID_PIL_DESIGNS_DIR}/pil_b1_n${n}_${r}.h")
  endforeach()
endforeach()
add_custom_command(OUTPUT ${_pil_headers}
  COMMAND fopid-pil-designs "${FOPID_PIL_DESIGNS_DIR}"
  DEPENDS fopid-pil-designs
  COMMENT "Emitting the firmware and PIL coefficient tables (B1, N = 2 and 5, float32 and Q31)")
add_custom_target(fopid-pil-designs-headers ALL DEPENDS ${_pil_headers})

# The committed default design of the STM32 presets is exactly what fopid-tune emit writes now.
add_test(NAME default_design_is_what_emit_writes
  COMMAND sh -c "rm -rf \"$1\" && \"$2\" \"$3\" \"$1\" && diff -r -x regenerate.sh \"$1\" \"$4\""
          sh "${CMAKE_BINARY_DIR}/test-results/default-design" "${FOPID_SOURCE_ROOT}/firmware/board/default-design/regenerate.sh"
          "$<TARGET_FILE:fopid-tune>" "${FOPID_SOURCE_ROOT}/firmware/board/default-design")
set_tests_properties(default_design_is_what_emit_writes PROPERTIES LABELS cli)

# The STM32 presets alone (no design given) give flashable images of the default design. RUN_SERIAL:
# two firmware builds at once would slow the rest of the suite.
foreach(board stm32f407 stm32f103)
  add_test(NAME preset_${board}_builds_an_image
    COMMAND sh -c "rm -rf \"$2\" && cmake --preset fw-$1 -B \"$2\" >/dev/null && cmake --build \"$2\" -j2 >/dev/null && ls \"$2\"/images/$1.elf \"$2\"/images/$1.bin \"$2\"/images/$1.hex"
            sh ${board} "${CMAKE_BINARY_DIR}/test-results/preset-${board}")
  set_tests_properties(preset_${board}_builds_an_image PROPERTIES LABELS cli WORKING_DIRECTORY "${FOPID_SOURCE_ROOT}"
                       TIMEOUT 900 RUN_SERIAL TRUE)
endforeach()


if(NOT FOPID_FIRMWARE_IMAGES)
  return()
endif()

find_program(FOPID_QEMU_ARM qemu-system-arm REQUIRED)
find_package(Python3 REQUIRED COMPONENTS Interpreter)
set(_images "${FOPID_FIRMWARE_IMAGES_DIR}")

fopid_add_gtest(test_pil_selftest pil test_pil_selftest.cpp LIBS fopid_common)
target_compile_definitions(test_pil_selftest PRIVATE
  FOPID_QEMU_ARM="${FOPID_QEMU_ARM}" FOPID_FIRMWARE_IMAGES_DIR="${_images}")
add_dependencies(test_pil_selftest firmware-mps2-an386 firmware-mps2-an385)

# The fault record across a reset (test_pil_fault_report.cpp): forced fault, SYSRESETREQ, the
# report frames on the next boot only; facts from the image's symbol table and disassembly.
find_program(FOPID_ARM_NM arm-none-eabi-nm REQUIRED)
find_program(FOPID_ARM_OBJDUMP arm-none-eabi-objdump REQUIRED)
fopid_add_gtest(test_pil_fault_report pil test_pil_fault_report.cpp LIBS fopid_common)
target_compile_definitions(test_pil_fault_report PRIVATE
  FOPID_QEMU_ARM="${FOPID_QEMU_ARM}" FOPID_FIRMWARE_IMAGES_DIR="${_images}"
  FOPID_ARM_NM="${FOPID_ARM_NM}" FOPID_ARM_OBJDUMP="${FOPID_ARM_OBJDUMP}")
add_dependencies(test_pil_fault_report firmware-mps2-an386 firmware-mps2-an385)

# Heap guard: a file calling malloc (or operator new) must fail to link with the image options,
# naming the allocator; the same file without the call must link (so the failure is the guard's).
foreach(board mps2-an386 mps2-an385)
  add_test(NAME heap_guard_rejects_malloc_${board}
           COMMAND "${CMAKE_COMMAND}" --build "${_images}/${board}" --target heap_probe_malloc)
  set_tests_properties(heap_guard_rejects_malloc_${board} PROPERTIES
    PASS_REGULAR_EXPRESSION "undefined reference to `__wrap_malloc'" LABELS unit RESOURCE_LOCK fw_${board})
  add_test(NAME heap_guard_rejects_operator_new_${board}
           COMMAND "${CMAKE_COMMAND}" --build "${_images}/${board}" --target heap_probe_new)
  set_tests_properties(heap_guard_rejects_operator_new_${board} PROPERTIES
    PASS_REGULAR_EXPRESSION "undefined reference to `__wrap__Znwj'" LABELS unit RESOURCE_LOCK fw_${board})
  add_test(NAME heap_guard_links_without_allocation_${board}
           COMMAND "${CMAKE_COMMAND}" --build "${_images}/${board}" --target heap_probe_clean)
  set_tests_properties(heap_guard_links_without_allocation_${board} PROPERTIES LABELS unit RESOURCE_LOCK fw_${board})
endforeach()

# The budget check fails the build when an image is too big: shown on a real image with a budget
# it cannot meet.
add_test(NAME image_check_rejects_flash_over_budget
  COMMAND "${Python3_EXECUTABLE}" "${FOPID_SOURCE_ROOT}/scripts/firmware/image_check.py"
          --elf "${_images}/mps2-an386/images/mps2-an386-selftest.elf"
          --ci-root "${_images}/mps2-an386" --json "${CMAKE_CURRENT_BINARY_DIR}/over_budget.json"
          --flash-budget 1024)
set_tests_properties(image_check_rejects_flash_over_budget PROPERTIES
  PASS_REGULAR_EXPRESSION "error: flash [0-9]+ B exceeds the budget of 1024 B" LABELS unit)

# PIL of the real application: the host build of the same app records a closed-loop scenario,
# each MPS2 image replays it in QEMU and must send the same frames. One test per image (board x
# table of FOPID_PIL_TABLES_*).
foreach(board mps2-an386 mps2-an385)
  if(board STREQUAL "mps2-an386")
    set(_numeric FLOAT32)
    set(_tables ${FOPID_PIL_TABLES_FLOAT32})
  else()
    set(_numeric Q31)
    set(_tables ${FOPID_PIL_TABLES_Q31})
  endif()
  if(_numeric STREQUAL "Q31" AND NOT EXISTS "${FOPID_SOURCE_ROOT}/firmware/app/q31_law.hpp")
    continue()
  endif()
  foreach(table ${_tables})
    get_filename_component(_ns "${table}" NAME_WE)
    string(REGEX REPLACE "^pil_" "" _stem "${_ns}")
    set(_t test_pil_app_${board}_${_stem})
    fopid_add_gtest(${_t} pil test_pil_app.cpp LIBS fopid_common fopid_fw_app)
    target_compile_definitions(${_t} PRIVATE
      FOPID_QEMU_ARM="${FOPID_QEMU_ARM}" FOPID_FIRMWARE_IMAGES_DIR="${_images}" FOPID_PIL_BOARD="${board}"
      FOPID_PIL_IMAGE="${board}-pil-${_stem}"
      "FOPID_FW_DESIGNS_HEADER=\"${table}\"" "FOPID_FW_DESIGNS_NAME=${_ns}" "FOPID_FW_NUMERIC_${_numeric}=1")
    # Same IEEE-754 operation sequence as the target (toolchains/cpu/cortex-m4f.cmake).
    target_compile_options(${_t} PRIVATE -ffp-contract=off)
    add_dependencies(${_t} firmware-${board} fopid-pil-designs-headers)
  endforeach()
endforeach()

# PIL replay of a SIL golden scenario (test_pil_sil_replay.cpp). The golden is recorded at test
# time by the fixture (fopid-ctrl with the PIL image's table against the plant over vcan, lockstep),
# so it always follows the current DBC, codec and application; nothing binary is committed.
if(TARGET fopid-hil-run AND TARGET fopid-ctrl AND TARGET fopid-hil-plant)
  set(_golden "${CMAKE_BINARY_DIR}/test-results/pil/sil-golden")
  add_test(NAME pil_sil_golden_record
    COMMAND fopid-hil-run --no-plot --out "${_golden}" --coeffs-dir "${FOPID_PIL_DESIGNS_DIR}"
            "${CMAKE_CURRENT_SOURCE_DIR}/pil_golden_f32.json" "${CMAKE_CURRENT_SOURCE_DIR}/pil_golden_q31.json")
  set_tests_properties(pil_sil_golden_record PROPERTIES LABELS pil TIMEOUT 900 FIXTURES_SETUP pil_sil_golden)
  foreach(spec "mps2-an386:f32:FLOAT32" "mps2-an385:q31:Q31")
    string(REPLACE ":" ";" spec "${spec}")
    list(GET spec 0 board)
    list(GET spec 1 r)
    list(GET spec 2 numeric)
    if(numeric STREQUAL "Q31" AND NOT EXISTS "${FOPID_SOURCE_ROOT}/firmware/app/q31_law.hpp")
      continue()
    endif()
    set(_t test_pil_sil_replay_${board})
    add_executable(${_t} test_pil_sil_replay.cpp)
    fopid_warnings(${_t})
    target_link_libraries(${_t} PRIVATE GTest::gtest_main fopid_common fopid_fw_app nlohmann_json::nlohmann_json)
    target_compile_definitions(${_t} PRIVATE
      FOPID_SOURCE_DIR="${FOPID_SOURCE_ROOT}" FOPID_QEMU_ARM="${FOPID_QEMU_ARM}"
      FOPID_FIRMWARE_IMAGES_DIR="${_images}" FOPID_PIL_BOARD="${board}" FOPID_PIL_IMAGE="${board}-pil-b1_n5_${r}"
      FOPID_SIL_GOLDEN_DIR="${_golden}" FOPID_SIL_GOLDEN_NAME="pil_golden_${r}"
      "FOPID_FW_DESIGNS_HEADER=\"${FOPID_PIL_DESIGNS_DIR}/pil_b1_n5_${r}.h\"" "FOPID_FW_DESIGNS_NAME=pil_b1_n5_${r}"
      "FOPID_FW_NUMERIC_${numeric}=1")
    # Same IEEE-754 operation sequence as the target (toolchains/cpu/cortex-m4f.cmake).
    target_compile_options(${_t} PRIVATE -ffp-contract=off)
    add_dependencies(${_t} firmware-${board} fopid-pil-designs-headers fopid-hil-run fopid-hil-plant fopid-ctrl)
    gtest_discover_tests(${_t} TEST_PREFIX "${board}." PROPERTIES LABELS pil FIXTURES_REQUIRED pil_sil_golden
      DISCOVERY_TIMEOUT 60)
  endforeach()
endif()

