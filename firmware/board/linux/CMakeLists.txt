# Linux board: HAL over the hosted SocketCAN endpoint, receive filters, loop runners and fopid-ctrl.
add_library(fopid_board_linux STATIC rx_filters.cpp linux_hal.cpp jitter_stats.cpp)
target_link_libraries(fopid_board_linux PUBLIC fopid_fw_app fopid_hosted fopid_common)
target_include_directories(fopid_board_linux PUBLIC "${FOPID_SOURCE_ROOT}")
fopid_warnings(fopid_board_linux)

add_executable(fopid-ctrl main.cpp)
target_link_libraries(fopid-ctrl PRIVATE fopid_board_linux fopid_hosted
                      CLI11::CLI11 nlohmann_json::nlohmann_json fmt::fmt)
fopid_warnings(fopid-ctrl)
