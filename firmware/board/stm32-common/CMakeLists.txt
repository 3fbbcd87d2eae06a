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
  if(NOT TARGET fopid_fw_app OR NOT FOPID_FW_APP_READY)
    message(STATUS "${board}: no firmware/app, building the board objects only")
    return()
  endif()
  # Without a design of the user's, the image runs the committed default (default-design/: the
  # paper's PID D2), so that the preset alone gives a flashable image.
  set(_designs "${FOPID_FW_DESIGNS_HEADER}")
  if(NOT _designs)
    if(FOPID_TARGET_NUMERIC STREQUAL "float32")
      set(_designs "${FOPID_SOURCE_ROOT}/firmware/board/default-design/avr_default_f32.h")
    else()
      set(_designs "${FOPID_SOURCE_ROOT}/firmware/board/default-design/avr_default_q31.h")
    endif()
    message(STATUS "${board}: no FOPID_FW_DESIGNS_HEADER given; the image runs the default design ${_designs} "
                   "(PID D2 of Pan & Das 2013). Set -DFOPID_FW_DESIGNS_HEADER=<NAME.h from fopid-tune emit> for yours.")
  endif()
  fopid_firmware_image(${board}
    LINKER_SCRIPT "${CMAKE_CURRENT_SOURCE_DIR}/${board}.ld"
    SOURCES "${FOPID_STM32_COMMON_DIR}/app_main.cpp"
    LIBS fopid_${board}_chip fopid_stm32 fopid_fw_app
    ${_budget})
  fopid_app_designs(${board} "${_designs}")
endfunction()
set(FOPID_STM32_COMMON_DIR "${CMAKE_CURRENT_LIST_DIR}")
