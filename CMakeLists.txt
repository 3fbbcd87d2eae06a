cmake_minimum_required(VERSION 3.25)
project(fopid-avr VERSION 0.1.0 LANGUAGES C CXX)

# Firmware images are separate configurations (toolchains/*.cmake set FOPID_TARGET_BOARD);
# the host configuration builds the tuner, the SIL harness, the Linux controller and the tests.
set(FOPID_TARGET_BOARD "host" CACHE STRING "host, or a firmware board name (stm32f407, stm32f103, mps2-an386, mps2-an385)")

set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
list(APPEND CMAKE_MODULE_PATH "${CMAKE_CURRENT_SOURCE_DIR}/cmake")
include(Warnings)

# Every include names its wing ("common/...", "host/...", ...), so the architecture rule
# "a wing never includes another wing" is visible in each file and checked by a test.
set(FOPID_SOURCE_ROOT "${CMAKE_CURRENT_SOURCE_DIR}")

add_subdirectory(common)

if(FOPID_TARGET_BOARD STREQUAL "host")
  set(CMAKE_CXX_STANDARD 20)
  set(CMAKE_CXX_STANDARD_REQUIRED ON)
  set(CMAKE_CXX_EXTENSIONS OFF)
  set(CMAKE_RUNTIME_OUTPUT_DIRECTORY "${CMAKE_BINARY_DIR}/bin")

  find_package(Eigen3 3.4 REQUIRED NO_MODULE)
  find_package(CLI11 REQUIRED)
  find_package(nlohmann_json 3.10 REQUIRED)
  find_package(fmt REQUIRED)
  find_package(Threads REQUIRED)

  enable_testing()
  add_subdirectory(common/hosted)
  add_subdirectory(host)
  add_subdirectory(firmware)
  add_subdirectory(hil)
  add_subdirectory(tests)
  add_subdirectory(bench)
  include(cmake/install/Programs.cmake)
else()
  add_subdirectory(firmware)
endif()
