# A firmware engineer's project that uses the installed fopid-avr runtime and a header written by
# `fopid-tune emit --realization float32`. Nothing of the fopid-avr source tree is needed:
#   cmake -S examples/runtime-consumer -B build-example -DCMAKE_PREFIX_PATH=<install prefix> \
#         -DAVR_DESIGN_HEADER=<dir>/avr.h -DAVR_DESIGN_NAMESPACE=avr
#   cmake --build build-example && build-example/avr_step
cmake_minimum_required(VERSION 3.25)
project(avr_runtime_consumer LANGUAGES CXX)

find_package(fopid_runtime 0.1 REQUIRED)
set(AVR_DESIGN_HEADER "" CACHE FILEPATH "controller table written by fopid-tune emit (float32)")
set(AVR_DESIGN_NAMESPACE "" CACHE STRING "its namespace: the --name given to fopid-tune emit")
if(NOT AVR_DESIGN_HEADER OR NOT AVR_DESIGN_NAMESPACE)
  message(FATAL_ERROR "set AVR_DESIGN_HEADER and AVR_DESIGN_NAMESPACE (see the top of this file)")
endif()

# The part that goes into the firmware: freestanding, no heap, no exceptions.
add_library(avr_controller STATIC avr_controller.cpp)
target_link_libraries(avr_controller PUBLIC fopid::runtime)
target_compile_definitions(avr_controller PRIVATE "AVR_DESIGN_HEADER=\"${AVR_DESIGN_HEADER}\""
                                                  "AVR_DESIGN_NAMESPACE=${AVR_DESIGN_NAMESPACE}")
target_compile_options(avr_controller PRIVATE -fno-exceptions -fno-rtti)

# A host program that steps it, to see it work before flashing.
add_executable(avr_step main.cpp)
target_link_libraries(avr_step PRIVATE avr_controller)
