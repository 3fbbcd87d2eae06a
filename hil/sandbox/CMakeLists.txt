# The sandbox is a shell script: it only starts processes (ip, linux.uml, qemu) and moves files.
foreach(script fopid-vcan-sandbox fopid-guest-kernel)
  configure_file(${script}.sh "${CMAKE_BINARY_DIR}/bin/${script}"
    COPYONLY FILE_PERMISSIONS OWNER_READ OWNER_WRITE OWNER_EXECUTE GROUP_READ GROUP_EXECUTE WORLD_READ WORLD_EXECUTE)
endforeach()

# Inside the guest one process provisions CAN and runs the script (fopid-guest-init).
find_package(PkgConfig REQUIRED)
pkg_check_modules(LIBMNL REQUIRED IMPORTED_TARGET libmnl)
add_library(fopid_hil_sandbox_module STATIC kernel_module.cpp)
target_include_directories(fopid_hil_sandbox_module PUBLIC "${FOPID_SOURCE_ROOT}")
fopid_warnings(fopid_hil_sandbox_module)
add_library(fopid_hil_sandbox STATIC net_link.cpp)
target_link_libraries(fopid_hil_sandbox PUBLIC fopid_hil_sandbox_module PkgConfig::LIBMNL)
fopid_warnings(fopid_hil_sandbox)
add_executable(fopid-guest-init guest_init_main.cpp)
target_link_libraries(fopid-guest-init PRIVATE fopid_hil_sandbox CLI11::CLI11)
fopid_warnings(fopid-guest-init)

# /init of the QEMU guest: static, since nothing of the host is mounted when it starts.
add_executable(fopid-guest-boot guest_boot_main.cpp)
target_link_libraries(fopid-guest-boot PRIVATE fopid_hil_sandbox_module)
target_link_options(fopid-guest-boot PRIVATE -static)
fopid_warnings(fopid-guest-boot)

# The build's part of the QEMU guest's initramfs: a newc archive holding /init. The sandbox
# appends the boot modules of the guest kernel (fopid-guest-kernel) to it; the kernel unpacks
# concatenated archives in order.
find_program(FOPID_CPIO cpio REQUIRED)
set(_stage "${CMAKE_CURRENT_BINARY_DIR}/initramfs")
set(_initramfs "${CMAKE_BINARY_DIR}/bin/fopid-guest-initramfs.cpio")
add_custom_command(OUTPUT "${_initramfs}"
  COMMAND ${CMAKE_COMMAND} -E rm -rf "${_stage}"
  COMMAND ${CMAKE_COMMAND} -E make_directory "${_stage}"
  COMMAND ${CMAKE_COMMAND} -E copy "$<TARGET_FILE:fopid-guest-boot>" "${_stage}/init"
  COMMAND sh -c "cd '${_stage}' && echo init | '${FOPID_CPIO}' -o -H newc -R 0:0 --quiet > '${_initramfs}'"
  DEPENDS fopid-guest-boot
  COMMENT "initramfs of the QEMU sandbox guest"
  VERBATIM)
add_custom_target(fopid-guest-initramfs ALL DEPENDS "${_initramfs}")

# Tells before booting whether Debian's UML kernel can run on this CPU (see the program).
add_executable(fopid-xsave-probe xsave_probe_main.cpp)
fopid_warnings(fopid-xsave-probe)

# PID 1 of the guest stays uninstrumented in sanitizer builds: ASan cannot reserve its shadow
# memory in a UML process's address space (mmap of 0xdfff0001000 bytes fails with ENOMEM), and
# a dead init panics the guest kernel. The static /init cannot link the sanitizer runtimes.
foreach(t fopid_hil_sandbox_module fopid_hil_sandbox fopid-guest-init fopid-guest-boot)
  target_compile_options(${t} PRIVATE -fno-sanitize=all)
  target_link_options(${t} PRIVATE -fno-sanitize=all)
endforeach()
