# The AVR plant simulator: exact ZOH state space, noise, set-point and load profiles.
add_library(fopid_hil_plant STATIC
  avr_plant_sim.cpp signal_profile.cpp)
target_link_libraries(fopid_hil_plant PUBLIC fopid_common fopid_hosted Eigen3::Eigen nlohmann_json::nlohmann_json)
fopid_warnings(fopid_hil_plant)
