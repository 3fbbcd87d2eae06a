#pragma once
// The deployment profile (common/hosted/deployment_profile.hpp) on a command line: --profile FILE
// and one flag per field, with the profile's defaults shown in --help. Every subcommand that
// realises a controller (evaluate, tune, study, emit, simulate) adds the same flags, so the same
// gains give the same controller everywhere. A flag given on the command line overrides the file.
#include <CLI/CLI.hpp>
#include <string>

#include "common/hosted/deployment_profile.hpp"
#include "host/design/fractional.hpp"

namespace fopid::cli {

struct ProfileArgs {
  ProfileArgs();
  std::string file;
  double ts_s;
  std::string realization;
  std::string method;
  double prewarp_rad_s;
  int order;
  std::string band;
  double rolloff_rad_s;
  int delay_samples;
  std::string limits;
  double error_fs;
  double command_fs;
  std::string derivative;
  const CLI::App* cmd = nullptr;
};

void add_profile_options(CLI::App* cmd, ProfileArgs& args);

// The profile file (or the defaults), then every flag given. Throws UsageError / InputError.
hosted::DeploymentProfile resolve_profile(const ProfileArgs& args);

// The design core's approximation of the fractional operators under `profile` (order and band).
design::ApproxOptions approx_from_profile(const hosted::DeploymentProfile& profile, design::Approx method,
                                          bool split_integer = true);

}  // namespace fopid::cli
