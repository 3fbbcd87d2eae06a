# Freestanding code shared by host and firmware: header-only, no heap, no exceptions, no RTTI.
add_library(fopid_common INTERFACE)
target_include_directories(fopid_common INTERFACE "${FOPID_SOURCE_ROOT}")
target_compile_features(fopid_common INTERFACE cxx_std_17)

# The controller runtime as a user's firmware gets it: header-only and freestanding (no heap,
# exceptions or RTTI). Installed under include/fopid/, so that an emitted header's
# #include "common/runtime/table.hpp" resolves there as it does in this tree.
add_library(fopid_runtime INTERFACE)
add_library(fopid::runtime ALIAS fopid_runtime)
set_target_properties(fopid_runtime PROPERTIES EXPORT_NAME runtime)
target_include_directories(fopid_runtime INTERFACE "$<BUILD_INTERFACE:${FOPID_SOURCE_ROOT}>"
                                                   "$<INSTALL_INTERFACE:include/fopid>")
target_compile_features(fopid_runtime INTERFACE cxx_std_17)

include(GNUInstallDirs)
include(CMakePackageConfigHelpers)
file(GLOB _runtime_headers "${CMAKE_CURRENT_SOURCE_DIR}/runtime/*.hpp")
install(FILES ${_runtime_headers} DESTINATION "${CMAKE_INSTALL_INCLUDEDIR}/fopid/common/runtime" COMPONENT runtime)
install(TARGETS fopid_runtime EXPORT fopid_runtime_targets COMPONENT runtime)
install(EXPORT fopid_runtime_targets NAMESPACE fopid:: FILE fopid_runtime-targets.cmake
        DESTINATION "${CMAKE_INSTALL_DATADIR}/fopid_runtime/cmake" COMPONENT runtime)
configure_package_config_file("${FOPID_SOURCE_ROOT}/cmake/install/fopid_runtime-config.cmake.in"
  "${CMAKE_CURRENT_BINARY_DIR}/fopid_runtime-config.cmake"
  INSTALL_DESTINATION "${CMAKE_INSTALL_DATADIR}/fopid_runtime/cmake")
# Header-only: any architecture (a host test or an arm-none-eabi firmware build) may use it.
write_basic_package_version_file("${CMAKE_CURRENT_BINARY_DIR}/fopid_runtime-config-version.cmake"
  VERSION "${PROJECT_VERSION}" COMPATIBILITY SameMajorVersion ARCH_INDEPENDENT)
configure_file("${FOPID_SOURCE_ROOT}/cmake/install/fopid_runtime.pc.in" "${CMAKE_CURRENT_BINARY_DIR}/fopid_runtime.pc" @ONLY)
install(FILES "${CMAKE_CURRENT_BINARY_DIR}/fopid_runtime-config.cmake"
              "${CMAKE_CURRENT_BINARY_DIR}/fopid_runtime-config-version.cmake"
        DESTINATION "${CMAKE_INSTALL_DATADIR}/fopid_runtime/cmake" COMPONENT runtime)
install(FILES "${CMAKE_CURRENT_BINARY_DIR}/fopid_runtime.pc" DESTINATION "${CMAKE_INSTALL_DATADIR}/pkgconfig"
        COMPONENT runtime)
