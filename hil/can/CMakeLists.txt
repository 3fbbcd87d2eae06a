add_library(fopid_hil_can STATIC candump_log.cpp recording_tool.cpp)
target_link_libraries(fopid_hil_can PUBLIC fopid_hosted fopid_common PRIVATE fmt::fmt)
fopid_warnings(fopid_hil_can)

add_executable(fopid-can-probe probe_main.cpp)
target_link_libraries(fopid-can-probe PRIVATE fopid_hosted fopid_hil_can CLI11::CLI11 fmt::fmt)
fopid_warnings(fopid-can-probe)

add_library(fopid_hil_bus_recorder STATIC bus_recorder.cpp)
target_link_libraries(fopid_hil_bus_recorder PUBLIC fopid_hil_can)
fopid_warnings(fopid_hil_bus_recorder)
add_executable(fopid-bus-record record_main.cpp)
target_link_libraries(fopid-bus-record PRIVATE fopid_hosted fopid_hil_bus_recorder CLI11::CLI11)
fopid_warnings(fopid-bus-record)
