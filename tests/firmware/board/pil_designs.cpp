// fopid-pil-designs: writes the coefficient tables the firmware images and the PIL tests run,
// through the project's own chain (host/design Oustaloup realisation, host/realize matched
// discretisation, quantisation and header emitter), so the images run exactly what the tool
// would emit. Design: B1 of Pan & Das (2013, Table 1), Kp 0.963224, Ki 0.359946, Kd 0.281638,
// lambda 0.549116, mu 1.830795; FOMCON's Oustaloup convention (order N: 2N+1 pole/zero pairs per
// operator, integer part of each exponent split off), band [1e-2, 1e2] rad/s, derivative roll-off
// at 1000 rad/s, Ts = 1 ms. Scaling for Q31: error full scale 2 pu, command full scale 16 pu,
// command limits +-10 pu (the application's field limits).
//   fopid-pil-designs <output dir>   writes pil_b1_n{2,5}_{f32,q31}.h and the same tables as
//   .json (the coefficient files fopid-ctrl loads: the SIL golden runs of the PIL replay test)
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <stdexcept>
#include <string>
#include <vector>

#include "host/design/controller.hpp"
#include "host/design/fractional.hpp"
#include "host/realize/discretize.hpp"
#include "host/realize/emit.hpp"
#include "host/realize/from_design.hpp"
#include "host/realize/quantize.hpp"

namespace {

using namespace fopid;

realize::ContinuousController b1(int order) {
  design::FopidGains g{0.963224, 0.359946, 0.281638, 0.549116, 1.830795};
  design::ApproxOptions o;
  o.method = design::Approx::oustaloup;
  o.order = order;
  o.wb_rad_s = 1e-2;
  o.wh_rad_s = 1e2;
  o.split_integer = true;
  const design::ControllerModel m = design::build_controller(g, o);
  // The same adapter `fopid-tune emit` uses, so the PIL tables are the tables a user emits.
  return realize::from_design(m, 1000.0, 1e-3);
}

void write_atomic(const std::filesystem::path& path, const std::string& text) {
  const auto tmp = path.string() + ".tmp";
  {
    std::ofstream f(tmp, std::ios::binary);
    f << text;
    if (!f) throw std::runtime_error("cannot write " + tmp);
  }
  std::filesystem::rename(tmp, path);
}

}  // namespace

int main(int argc, char** argv) {
  const char* const usage = "usage: fopid-pil-designs OUTPUT_DIR  (writes the PIL and firmware tables of B1 there)\n";
  if (argc == 2 && (std::strcmp(argv[1], "-h") == 0 || std::strcmp(argv[1], "--help") == 0)) {
    std::fputs(usage, stdout);
    return 0;
  }
  // An option is never a folder name: "--help" must not become a directory.
  if (argc != 2 || argv[1][0] == '-') {
    std::fputs(usage, stderr);
    return 2;
  }
  try {
    const std::filesystem::path dir = argv[1];
    std::filesystem::create_directories(dir);
    realize::DiscretizeOptions dopt;
    dopt.ts_s = 1e-3;
    dopt.method = realize::Method::matched;
    const realize::Scaling sc{2.0, 16.0};
    const realize::Limits lim{-10.0, 10.0};
    for (int order : {2, 5}) {
      const realize::DiscreteController dc = realize::discretize(b1(order), dopt);
      for (auto r : {realize::Realization::float32, realize::Realization::q31}) {
        const std::string name =
            "pil_b1_n" + std::to_string(order) + (r == realize::Realization::float32 ? "_f32" : "_q31");
        realize::EmitItem item;
        item.label = "B1 N=" + std::to_string(order);
        item.design = {{"id", "B1"}, {"order", order}, {"band_rad_s", {1e-2, 1e2}}, {"rolloff_rad_s", 1000.0}};
        item.quantized = realize::quantize(dc, r, sc, lim);
        realize::EmitOptions opt;
        opt.name = name;
        opt.realization = r;
        opt.tool_version = "pil-designs";
        write_atomic(dir / (name + ".h"), realize::header_text(opt, {item}));
        write_atomic(dir / (name + ".json"), realize::json_document(opt, {item}).dump(2) + "\n");
      }
    }
  } catch (const std::exception& e) {
    std::fprintf(stderr, "fopid-pil-designs: %s\n", e.what());
    return 1;
  }
  return 0;
}
