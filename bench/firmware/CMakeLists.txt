add_executable(bench_control_app bench_control_app.cpp)
target_link_libraries(bench_control_app PRIVATE fopid_fw_app fopid_common benchmark::benchmark)
fopid_warnings(bench_control_app)

# Instruction counts of the PIL images under QEMU (not a Google Benchmark: QEMU counts
# instructions, it does not time them); run by scripts/bench.sh.
if(FOPID_FIRMWARE_IMAGES AND EXISTS "${FOPID_SOURCE_ROOT}/firmware/app/q31_law.hpp")
  find_program(FOPID_QEMU_ARM qemu-system-arm REQUIRED)
  add_executable(fopid-bench-pil-counts pil_counts.cpp)
  fopid_warnings(fopid-bench-pil-counts)
  target_link_libraries(fopid-bench-pil-counts PRIVATE fopid_common fopid_fw_app nlohmann_json::nlohmann_json)
  target_compile_definitions(fopid-bench-pil-counts PRIVATE
    FOPID_QEMU_ARM="${FOPID_QEMU_ARM}" FOPID_FIRMWARE_IMAGES_DIR="${FOPID_FIRMWARE_IMAGES_DIR}"
    "FOPID_FW_DESIGNS_HEADER=\"${FOPID_PIL_DESIGNS_DIR}/pil_b1_n5_f32.h\"" "FOPID_FW_DESIGNS_NAME=pil_b1_n5_f32"
    "FOPID_FW_NUMERIC_FLOAT32=1")
  target_compile_options(fopid-bench-pil-counts PRIVATE -ffp-contract=off)
  add_dependencies(fopid-bench-pil-counts firmware-mps2-an386 firmware-mps2-an385 fopid-pil-designs-headers)
endif()
