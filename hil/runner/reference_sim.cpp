#include "hil/runner/reference_sim.hpp"

#include <algorithm>
#include <memory>

#include "firmware/app/app_flags.hpp"
#include "firmware/app/app_options.hpp"
#include "hil/runner/device_under_test.hpp"

namespace fopid::hil {

namespace {

PlantRunResult refused(const std::string& why) {
  PlantRunResult r;
  r.ok = false;
  r.error = why;
  return r;
}

template <class R>
PlantRunResult run_against(const Scenario& s, const std::vector<runtime::Design<R>>& designs, const fw::AppConfig& cfg,
                           const hosted::CoeffFile& coeffs) {
  const auto device =
      std::make_unique<DeviceUnderTest<R>>(designs, cfg, coeffs.error_full_scale, coeffs.command_full_scale);
  PlantLoopOptions opt;
  opt.iface = "in-process";
  return run_plant_loop(s, *device, opt);
}

}  // namespace

PlantRunResult reference_run(const Scenario& s, const hosted::CoeffFile& coeffs) {
  if (s.realtime) return refused("the reference simulation reproduces lockstep runs only");
  const bool silent = std::any_of(s.faults.begin(), s.faults.end(),
                                  [](const FaultSpec& f) { return f.type == FaultType::silent; });
  if (silent) return refused("the reference simulation has no wall clock for the 'silent' fault");
  const fw::AppOptions& o = s.controller.app;
  if (static_cast<std::size_t>(o.design) >= coeffs.labels.size()) {
    return refused("--design " + std::to_string(o.design) + " is not in the coefficient file");
  }
  const std::uint32_t period_us = fw::period_us_of(coeffs.ts_s);
  if (period_us == 0) return refused(coeffs.path + ": ts_s is not a whole number of microseconds in [50 us, 1 s]");
  const auto d = static_cast<std::size_t>(o.design);
  const fw::AppConfig cfg = fw::make_app_config(o, period_us, coeffs.out_min_pu[d], coeffs.out_max_pu[d]);
  if (const char* bad = fw::first_invalid_field(cfg)) {
    return refused("invalid controller configuration: " + fw::app_flag_of(bad) + " (" + bad + ")");
  }
  return coeffs.realization == "float32" ? run_against<runtime::Float32>(s, coeffs.f32, cfg, coeffs)
                                         : run_against<runtime::Q31>(s, coeffs.q31, cfg, coeffs);
}

bool reference_simulation(const Scenario& s, const hosted::CoeffFile& coeffs, std::vector<TraceRow>& out, std::string& error) {
  PlantRunResult r = reference_run(s, coeffs);
  if (!r.ok) {
    error = r.error;
    return false;
  }
  out = std::move(r.trace);
  return true;
}

}  // namespace fopid::hil
