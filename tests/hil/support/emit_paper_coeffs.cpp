// Writes the coefficient files of the SIL scenarios (b1, b2, d1, d2: float32, Ts = 1 ms, FOMCON
// Oustaloup N = 5 over [1e-2, 1e3] rad/s, Tustin, command limits [-5, 5] pu) with the realisation
// library that `fopid-tune emit` is built on (host/realize: from_design, discretize, quantize,
// json_document). Test support only: the harness itself reads nothing but the JSON files.
//   fopid_test_emit_coeffs OUT_DIR
#include <cstdio>
#include <filesystem>
#include <fstream>

#include "host/design/controller.hpp"
#include "host/realize/discretize.hpp"
#include "host/realize/emit.hpp"
#include "host/realize/from_design.hpp"
#include "host/realize/quantize.hpp"
#include "tests/host/realize/paper_designs.hpp"

namespace fr = fopid::realize;
namespace fd = fopid::design;

int main(int argc, char** argv) {
  if (argc != 2) {
    std::fprintf(stderr, "usage: fopid_test_emit_coeffs OUT_DIR\n");
    return 2;
  }
  struct Paper {
    const char* name;
    const char* label;
    fd::FopidGains gains;
  };
  // Pan & Das (2013), Table 1 (B1, B2) and Table 2 (D1, D2).
  const Paper designs[] = {
      {"b1", "B1", {0.963224, 0.359946, 0.281638, 0.549116, 1.830795}},
      {"b2", "B2", {0.077937, 0.026848, 0.40557, 1.0, 1.0}},
      {"d1", "D1", {1.010187, 0.312872, 0.268934, 0.544849, 1.841675}},
      {"d2", "D2", {0.059836, 0.055538, 0.345352, 1.0, 1.0}},
  };
  std::filesystem::create_directories(argv[1]);
  for (const auto& p : designs) {
    try {
      const auto model = fd::build_controller(p.gains, fr::test::acceptance_approx());
      const auto cont = fr::from_design(model, 0.0, 1e-3);
      fr::DiscretizeOptions o;
      o.ts_s = 1e-3;
      o.method = fr::Method::tustin;
      const auto disc = fr::discretize(cont, o);
      fr::EmitItem it;
      it.label = p.label;
      it.design = {{"kp", p.gains.kp}, {"ki", p.gains.ki}, {"kd", p.gains.kd}, {"lambda", p.gains.lambda},
                   {"mu", p.gains.mu}, {"order", 5}, {"band_rad_s", {1e-2, 1e3}}, {"method", "tustin"}};
      it.quantized = fr::quantize(disc, fr::Realization::float32, {1.0, 5.0}, {-5.0, 5.0});
      fr::EmitOptions eo;
      eo.name = p.name;
      eo.realization = fr::Realization::float32;
      eo.tool_version = "sil-test-support";
      const auto doc = fr::json_document(eo, {it});
      const auto path = std::filesystem::path(argv[1]) / (std::string(p.name) + ".json");
      std::ofstream(path.string() + ".tmp") << doc.dump(2) << "\n";
      std::filesystem::rename(path.string() + ".tmp", path);
    } catch (const std::exception& e) {
      std::fprintf(stderr, "fopid_test_emit_coeffs: %s: %s\n", p.name, e.what());
      return 1;
    }
  }
  return 0;
}
