# Shared by mps2-an386 (Cortex-M4F, float32) and mps2-an385 (Cortex-M3, Q31): QEMU's MPS2
# machines, frames over semihosting. Included by both board folders.
include_guard(GLOBAL)
add_subdirectory("${CMAKE_CURRENT_LIST_DIR}/../cortex-m" "${CMAKE_BINARY_DIR}/board-cortex-m")

add_library(fopid_mps2 OBJECT
  "${CMAKE_CURRENT_LIST_DIR}/vectors.cpp"
  "${CMAKE_CURRENT_LIST_DIR}/semihosting.cpp"
  "${CMAKE_CURRENT_LIST_DIR}/stream_io.cpp"
  "${CMAKE_CURRENT_LIST_DIR}/safe_state.cpp")
target_link_libraries(fopid_mps2 PUBLIC fopid_cortex_m fopid_common)
fopid_warnings(fopid_mps2)

set(FOPID_MPS2_LD "${CMAKE_CURRENT_LIST_DIR}/mps2.ld")

# Board bring-up self-check (tests/firmware/board: pil label).
fopid_firmware_image(${FOPID_TARGET_BOARD}-selftest
  LINKER_SCRIPT "${FOPID_MPS2_LD}"
  SOURCES "${CMAKE_CURRENT_LIST_DIR}/selftest_main.cpp"
  LIBS fopid_mps2)

# The PIL images: the real application, one image per configured table.
string(REPLACE "|" ";" _tables "${FOPID_FW_PIL_TABLES}")
if(NOT _tables AND FOPID_FW_DESIGNS_HEADER)
  set(_tables "${FOPID_FW_DESIGNS_HEADER}")
endif()
if(TARGET fopid_fw_app AND FOPID_FW_APP_READY AND _tables)
  foreach(table ${_tables})
    get_filename_component(_stem "${table}" NAME_WE)
    string(REGEX REPLACE "^pil_" "" _stem "${_stem}")
    set(_image ${FOPID_TARGET_BOARD}-pil-${_stem})
    fopid_firmware_image(${_image}
      LINKER_SCRIPT "${FOPID_MPS2_LD}"
      SOURCES "${CMAKE_CURRENT_LIST_DIR}/pil_main.cpp" "${CMAKE_CURRENT_LIST_DIR}/forced_fault.cpp"
              "${CMAKE_CURRENT_LIST_DIR}/boot_count.cpp"
      LIBS fopid_mps2 fopid_fw_app)
    fopid_app_designs(${_image} "${table}")
  endforeach()
else()
  message(STATUS "${FOPID_TARGET_BOARD}: no firmware/app or no coefficient table, PIL images not built")
endif()

# The heap guard's demonstration: the first must fail to link, the second (same file without the
# allocation) must link.
foreach(kind malloc new clean)
  fopid_heap_probe(heap_probe_${kind} "${CMAKE_CURRENT_LIST_DIR}/../cortex-m/heap_probe.cpp" "${FOPID_MPS2_LD}")
  target_link_libraries(heap_probe_${kind} PRIVATE fopid_mps2)
endforeach()
target_compile_definitions(heap_probe_malloc PRIVATE FOPID_PROBE_MALLOC=1)
target_compile_definitions(heap_probe_new PRIVATE FOPID_PROBE_NEW=1)
