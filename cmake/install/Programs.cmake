# What `cmake --install` and `cpack -G DEB` give a user: the programs in bin/, the vcan sandbox's
# internals in libexec/fopid-avr/ (fopid-vcan-sandbox finds them there), the runtime headers and
# their CMake package and pkg-config file (common/CMakeLists.txt). Tests, benchmarks and build
# helpers stay in the build tree.
include(GNUInstallDirs)
install(TARGETS fopid-tune fopid-ctrl fopid-hil-run fopid-hil-plant fopid-hil-study fopid-bus-record fopid-can-probe
        RUNTIME DESTINATION "${CMAKE_INSTALL_BINDIR}" COMPONENT programs)
install(PROGRAMS "${CMAKE_BINARY_DIR}/bin/fopid-vcan-sandbox" DESTINATION "${CMAKE_INSTALL_BINDIR}" COMPONENT programs)
set(_libexec "${CMAKE_INSTALL_LIBEXECDIR}/fopid-avr")
install(TARGETS fopid-guest-init fopid-xsave-probe RUNTIME DESTINATION "${_libexec}" COMPONENT programs)
install(PROGRAMS "${CMAKE_BINARY_DIR}/bin/fopid-guest-kernel" DESTINATION "${_libexec}" COMPONENT programs)
install(FILES "${CMAKE_BINARY_DIR}/bin/fopid-guest-initramfs.cpio" DESTINATION "${_libexec}" COMPONENT programs)

set(CPACK_PACKAGE_NAME "fopid-avr")
set(CPACK_PACKAGE_VERSION "${PROJECT_VERSION}")
set(CPACK_PACKAGE_CONTACT "fopid-avr developers <fopid-avr@localhost>")
set(CPACK_PACKAGE_DESCRIPTION_SUMMARY "FOPID/PID design for generator voltage regulators, controller and SIL over CAN")
set(CPACK_PACKAGING_INSTALL_PREFIX "/usr")
set(CPACK_DEBIAN_PACKAGE_ARCHITECTURE "amd64")
# The shared libraries the programs link (ldd of each) and what the sandbox starts.
set(CPACK_DEBIAN_PACKAGE_DEPENDS "libc6, libstdc++6, libgcc-s1, libfmt9, libmnl0, iproute2, kmod")
set(CPACK_DEBIAN_PACKAGE_RECOMMENDS "qemu-system-x86, user-mode-linux, can-utils, gnuplot-nox, cpio")
set(CPACK_DEBIAN_FILE_NAME "DEB-DEFAULT")
set(CPACK_GENERATOR "DEB")
include(CPack)
