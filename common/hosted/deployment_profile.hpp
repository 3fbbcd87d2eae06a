#pragma once
// The deployment profile: how a design is turned into the controller that runs. It is defined
// here once, with one set of defaults, for every fopid-tune subcommand and for fopid-ctrl, and it
// is a file (`--profile FILE`) read and written only here:
//   {"ts_s": 0.001, "realization": "float32", "method": "tustin", "prewarp_rad_s": 0,
//    "order": 5, "band_rad_s": [0.01, 1000], "rolloff_rad_s": 0, "delay_samples": 1,
//    "limits_pu": [-5, 5], "error_full_scale_pu": 1, "command_full_scale_pu": 5,
//    "derivative": "error"}
// Every key is optional (a key left out keeps the default below); an unknown key is an error, so a
// typo cannot fall back to a default silently. Outputs record the profile they were computed
// under as `to_json` (run.json, emitted JSON) or `one_line` (a comment line of a CSV).
//
// Why these defaults: 1 ms is the period of the CAN protocol's measurement frame; float32 is the
// F407 board's arithmetic; the Oustaloup band [0.01, 1000] rad/s reaches about a decade above the
// highest crossover of the paper's Table 1 (C1, 111 rad/s) and ends below Nyquist (pi/Ts = 3142
// rad/s). The paper approximates on [0.01, 100], which ends near B1's crossover (48.9 rad/s) and
// below C1's, where its upper corner bends the phase (`--band 0.01,100` reproduces the paper's
// figures). Order 5 is the paper's ("5th order" Oustaloup). One sample of computation delay is
// what a controller that sends its command at the next period edge has. +-5 pu are the
// field-voltage limits of the SIL plant, and the Q31 full scales (1 pu error, 5 pu command) match
// a unit step's error and that command range.
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

namespace fopid::hosted {

struct DeploymentProfile {
  double ts_s = 1e-3;
  std::string realization = "float32";  // float32 | q31 | float64
  std::string method = "tustin";        // tustin | matched
  double prewarp_rad_s = 0.0;           // 0: no pre-warping
  int order = 5;                        // Oustaloup order N: 2N+1 zero/pole pairs
  double band_wb_rad_s = 0.01;
  double band_wh_rad_s = 1000.0;
  double rolloff_rad_s = 0.0;           // 0: min(wh, 1/Ts)
  int delay_samples = 1;
  double limit_min_pu = -5.0;
  double limit_max_pu = 5.0;
  double error_full_scale_pu = 1.0;     // Q31: the error represented by 2^31
  double command_full_scale_pu = 5.0;   // Q31: the command represented by 2^31
  std::string derivative = "error";     // error | measurement: what the derivative acts on

  bool operator==(const DeploymentProfile& other) const;
  bool operator!=(const DeploymentProfile& other) const { return !(*this == other); }
};

// The file's keys, in the order `to_json` writes them.
const std::vector<std::string>& profile_keys();

nlohmann::json to_json(const DeploymentProfile& profile);
// The same as one line of compact JSON, for a comment line of a CSV ("# profile: ...").
std::string one_line(const DeploymentProfile& profile);
// Pretty JSON with a trailing newline: the profile file.
std::string profile_file_text(const DeploymentProfile& profile);

// Throws InputError whose field() is "profile.KEY" (or "profile" for a non-object): an unknown key,
// a value of the wrong type, a number that is not finite, an enumeration value outside its set, or
// a pair that is not two increasing numbers. The ranges of the numbers are judged by whoever
// deploys (host/realize validate, the coefficient reader), which name the same fields.
DeploymentProfile profile_from_json(const nlohmann::json& j, const std::string& where = "profile");
// Reads a profile file whole; InputError names the file.
DeploymentProfile read_profile_file(const std::string& path);

// The keys on which two profiles differ, in profile_keys() order.
std::vector<std::string> profile_differences(const DeploymentProfile& a, const DeploymentProfile& b);

// A profile recorded as "# profile: {...}" in a CSV's comment line; false when `line` is not one.
// Throws InputError as profile_from_json for a recorded profile that does not parse.
bool profile_from_comment_line(const std::string& line, DeploymentProfile& out);
inline constexpr const char* kProfileCommentPrefix = "# profile: ";

}  // namespace fopid::hosted
