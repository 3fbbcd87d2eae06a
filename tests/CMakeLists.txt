# Tests mirror the source tree. Labels: unit, cli, sil, pil, fuzz, arch, deps.
find_package(GTest REQUIRED)
include(GoogleTest)

# fopid_add_gtest(NAME LABEL sources... [LIBS libs...])
function(fopid_add_gtest name label)
  cmake_parse_arguments(ARG "" "" "LIBS" ${ARGN})
  add_executable(${name} ${ARG_UNPARSED_ARGUMENTS})
  fopid_warnings(${name})
  target_link_libraries(${name} PRIVATE GTest::gtest_main ${ARG_LIBS})
  target_compile_definitions(${name} PRIVATE
    FOPID_SOURCE_DIR="${FOPID_SOURCE_ROOT}"
    FOPID_BINARY_DIR="${CMAKE_BINARY_DIR}")
  gtest_discover_tests(${name} PROPERTIES LABELS "${label}" DISCOVERY_TIMEOUT 60)
endfunction()

foreach(sub arch deps common host firmware hil fuzz install docs)
  if(EXISTS "${CMAKE_CURRENT_SOURCE_DIR}/${sub}/CMakeLists.txt")
    add_subdirectory(${sub})
  endif()
endforeach()
