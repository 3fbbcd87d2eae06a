# Shared by stm32f407 and stm32f103: bxCAN driver, control timer, watchdog, the board program
# (board_runtime.cpp over the chip seam chip.hpp), application glue.
include_guard(GLOBAL)
add_subdirectory("${CMAKE_CURRENT_LIST_DIR}/../cortex-m" "${CMAKE_BINARY_DIR}/board-cortex-m")

add_library(fopid_stm32 OBJECT "${CMAKE_CURRENT_LIST_DIR}/bxcan.cpp" "${CMAKE_CURRENT_LIST_DIR}/board_runtime.cpp")
target_link_libraries(fopid_stm32 PUBLIC fopid_cortex_m fopid_common)
fopid_warnings(fopid_stm32)

# fopid_stm32_image(<board> <chip sources...>): the flash image of the control application.
function(fopid_stm32_image board)
  set(_budget "")
  if(FOPID_TARGET_NUMERIC STREQUAL "float32")
    # Project budget for the float build (issue: flash <= 32 KiB, RAM <= 8 KiB).
    set(_budget FLASH_BUDGET 32768 RAM_BUDGET 8192)
  endif()
  add_library(fopid_${board}_chip OBJECT ${ARGN})
  target_link_libraries(fopid_${board}_chip PUBLIC fopid_stm32)
  fopid_warnings(fopid_${board}_chip)
  if(NOT TARGET fopid_fw_app OR NOT FOPID_FW_APP_READY OR NOT FOPID_FW_DESIGNS_HEADER)
    message(STATUS "${board}: no firmware/app or no FOPID_FW_DESIGNS_HEADER, building the board objects only")
    return()
  endif()
  fopid_firmware_image(${board}
    LINKER_SCRIPT "${CMAKE_CURRENT_SOURCE_DIR}/${board}.ld"
    SOURCES "${FOPID_STM32_COMMON_DIR}/app_main.cpp"
    LIBS fopid_${board}_chip fopid_stm32 fopid_fw_app
    ${_budget})
  fopid_app_designs(${board} "${FOPID_FW_DESIGNS_HEADER}")
endfunction()
set(FOPID_STM32_COMMON_DIR "${CMAKE_CURRENT_LIST_DIR}")
