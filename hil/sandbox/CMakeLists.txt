# The sandbox is a shell script: it only starts processes (ip, linux.uml) and moves files.
configure_file(fopid-vcan-sandbox.sh "${CMAKE_BINARY_DIR}/bin/fopid-vcan-sandbox"
  COPYONLY FILE_PERMISSIONS OWNER_READ OWNER_WRITE OWNER_EXECUTE GROUP_READ GROUP_EXECUTE WORLD_READ WORLD_EXECUTE)

# Inside the UML guest one process provisions CAN and runs the script (fopid-uml-init).
find_package(PkgConfig REQUIRED)
pkg_check_modules(LIBMNL REQUIRED IMPORTED_TARGET libmnl)
add_library(fopid_hil_sandbox STATIC kernel_module.cpp net_link.cpp)
target_include_directories(fopid_hil_sandbox PUBLIC "${FOPID_SOURCE_ROOT}")
target_link_libraries(fopid_hil_sandbox PUBLIC PkgConfig::LIBMNL)
fopid_warnings(fopid_hil_sandbox)
add_executable(fopid-uml-init guest_init_main.cpp)
target_link_libraries(fopid-uml-init PRIVATE fopid_hil_sandbox CLI11::CLI11)
fopid_warnings(fopid-uml-init)
# PID 1 of the guest stays uninstrumented in sanitizer builds: ASan cannot reserve its shadow
# memory in a UML process's address space (mmap of 0xdfff0001000 bytes fails with ENOMEM), and
# a dead init panics the guest kernel.
foreach(t fopid_hil_sandbox fopid-uml-init)
  target_compile_options(${t} PRIVATE -fno-sanitize=all)
  target_link_options(${t} PRIVATE -fno-sanitize=all)
endforeach()
