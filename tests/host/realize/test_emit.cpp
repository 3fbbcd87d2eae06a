// The emitted header: compiles warning-free (-Wall -Wextra -Wconversion -Werror) as C++17 and
// C++20 with the host compiler and with arm-none-eabi-g++ into a tiny program; the host program
// reproduces the in-process Q31 controller bit for bit; a corrupted table does not compile.
#include "host/realize/emit.hpp"

#include <gtest/gtest.h>

#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include "common/runtime/controller.hpp"
#include "paper_designs.hpp"
#include "tests/common/hosted/scratch_dir.hpp"

namespace fr = fopid::realize;
namespace rt = fopid::runtime;
namespace fs = std::filesystem;

namespace {

const char* kProgram = R"(#include "emitted.h"
#include "common/runtime/controller.hpp"
#include <cstdio>
int main() {
  static_assert(emitted::table.n_designs == 2, "two designs");
  fopid::runtime::Controller<fopid::runtime::Q31> ctl(emitted::table.designs[1]);
  std::int32_t e = 0;
  for (int n = 0; n < 3000; ++n) {
    e = (n < 1000) ? 0 : (n < 2000 ? (1 << 27) : -(1 << 26));
    std::printf("%ld\n", static_cast<long>(ctl.step(e)));
  }
  return 0;
}
)";

const char* kArmProgram = R"(#include "emitted.h"
#include "common/runtime/controller.hpp"
int main() {
  fopid::runtime::Controller<fopid::runtime::Q31> ctl(emitted::table.designs[0]);
  volatile std::int32_t sink = 0;
  for (int n = 0; n < 100; ++n) sink = ctl.step(n < 50 ? (1 << 27) : 0);
  return static_cast<int>(sink & 1);
}
)";

const char* kArmFloatProgram = R"(#include "emitted.h"
#include "common/runtime/controller.hpp"
int main() {
  fopid::runtime::Controller<fopid::runtime::Float32> ctl(emitted::table.designs[1]);
  volatile float sink = 0.0f;
  for (int n = 0; n < 100; ++n) sink = ctl.step(n < 50 ? 0.1f : 0.0f);
  return sink > 0.0f ? 1 : 0;
}
)";

std::vector<fr::EmitItem> items(fr::Realization r) {
  std::vector<fr::EmitItem> out;
  for (const auto& pd : {fr::test::b1(), fr::test::c1()}) {
    const auto rz = fr::test::realise(pd, 1e-3);
    fr::EmitItem it;
    it.label = pd.id;
    it.quantized = fr::quantize(rz.float64, r, {2.0, 10.0}, {-9.0, 9.0});
    out.push_back(it);
  }
  return out;
}

struct Workdir {
  fopid::test::ScratchDir scratch{"fopid_emit"};
  fs::path dir = scratch.path();
  void write(const std::string& name, const std::string& text) const { std::ofstream(dir / name) << text; }
};

int run(const std::string& cmd) { return std::system((cmd + " 2>&1").c_str()); }

std::string flags() {
  return std::string(" -Wall -Wextra -Wconversion -Wsign-conversion -Wpedantic -Werror -fno-exceptions -fno-rtti -I") +
         FOPID_SOURCE_DIR;
}

// arm-none-eabi-g++ with the target's flags on the work folder's prog.cpp (bare metal, nosys).
std::string arm_command(const Workdir& w, const std::string& target_flags) {
  return "arm-none-eabi-g++ " + target_flags + flags() + " -I" + w.dir.string() + " " + (w.dir / "prog.cpp").string() +
         " --specs=nosys.specs -o " + (w.dir / "prog.elf").string();
}

// Options of a header named `emitted` written by tool version "test".
fr::EmitOptions emitted_options(fr::Realization r) {
  fr::EmitOptions opt;
  opt.name = "emitted";
  opt.realization = r;
  opt.tool_version = "test";
  return opt;
}

}  // namespace

TEST(Emit, HeaderCompilesAsCxx17AndCxx20AndReproducesTheController) {
  const Workdir w;
  auto opt = emitted_options(fr::Realization::q31);
  const auto its = items(fr::Realization::q31);
  w.write("emitted.h", fr::header_text(opt, its));
  w.write("prog.cpp", kProgram);
  // In-process reference: the same coefficients through the runtime.
  const auto design = fr::to_runtime_q31(its[1].quantized);
  rt::Controller<rt::Q31> ctl(design);
  std::ostringstream expect;
  for (int n = 0; n < 3000; ++n) {
    const std::int32_t e = (n < 1000) ? 0 : (n < 2000 ? (1 << 27) : -(1 << 26));
    expect << static_cast<long>(ctl.step(e)) << "\n";
  }
  for (const char* std : {"c++17", "c++20"}) {
    const std::string exe = (w.dir / (std::string("prog_") + std)).string();
    const std::string cmd = std::string(FOPID_CXX) + " -std=" + std + flags() + " -I" + w.dir.string() + " " +
                            (w.dir / "prog.cpp").string() + " -o " + exe;
    ASSERT_EQ(run(cmd), 0) << cmd;
    ASSERT_EQ(run(exe + " > " + exe + ".out"), 0);
    std::ifstream in(exe + ".out");
    std::stringstream got;
    got << in.rdbuf();
    EXPECT_EQ(got.str(), expect.str()) << std;
  }
}

TEST(Emit, Float32HeaderCompilesForCortexM) {
  const Workdir w;
  auto opt = emitted_options(fr::Realization::float32);
  w.write("emitted.h", fr::header_text(opt, items(fr::Realization::float32)));
  w.write("prog.cpp", kArmFloatProgram);
  const std::string cmd = arm_command(w, "-std=c++17 -mcpu=cortex-m4 -mthumb -mfloat-abi=hard -mfpu=fpv4-sp-d16 -Os");
  EXPECT_EQ(run(cmd), 0) << cmd;
}

TEST(Emit, Q31HeaderCompilesForCortexM3WithoutFpu) {
  const Workdir w;
  auto opt = emitted_options(fr::Realization::q31);
  w.write("emitted.h", fr::header_text(opt, items(fr::Realization::q31)));
  w.write("prog.cpp", kArmProgram);
  for (const char* std : {"c++17", "c++20"}) {
    const std::string cmd = arm_command(w, std::string("-std=") + std + " -mcpu=cortex-m3 -mthumb -Os");
    EXPECT_EQ(run(cmd), 0) << cmd;
  }
}

TEST(Emit, CorruptedTableDoesNotCompile) {
  const Workdir w;
  auto opt = emitted_options(fr::Realization::q31);
  std::string h = fr::header_text(opt, items(fr::Realization::q31));
  // Edit the first section's dp mantissa by one (as a stray hand edit would).
  const auto pos = h.find("{{", h.find("BranchKind::integral"));
  ASSERT_NE(pos, std::string::npos);
  const auto digit = h.find_first_of("0123456789", pos);
  h[digit] = h[digit] == '9' ? '8' : static_cast<char>(h[digit] + 1);
  w.write("emitted.h", h);
  w.write("prog.cpp", "#include \"emitted.h\"\nint main() { return 0; }\n");
  const std::string cmd = std::string(FOPID_CXX) + " -std=c++17 -fsyntax-only -I" + std::string(FOPID_SOURCE_DIR) +
                          " -I" + w.dir.string() + " " + (w.dir / "prog.cpp").string();
  EXPECT_NE(run(cmd + " > /dev/null"), 0);
}

TEST(Emit, JsonCarriesChecksumAndForceWarning) {
  auto opt = emitted_options(fr::Realization::q31);
  opt.warnings = {"sampled loop unstable"};
  const auto its = items(fr::Realization::q31);
  const auto j = fr::json_document(opt, its);
  const std::string h = fr::header_text(opt, its);
  EXPECT_NE(h.find("WARNING: sampled loop unstable"), std::string::npos);
  EXPECT_EQ(j["warnings"][0], "sampled loop unstable");
  char buf[16];
  std::snprintf(buf, sizeof buf, "0x%08x", fr::table_checksum(opt, its));
  EXPECT_EQ(j["checksum"], buf);
  EXPECT_NE(h.find(std::string(buf) + "u"), std::string::npos);
  EXPECT_EQ(j["designs"].size(), 2u);
  EXPECT_EQ(j["designs"][1]["label"], "C1");
  EXPECT_FALSE(fr::is_valid_identifier("9lives"));
  EXPECT_FALSE(fr::is_valid_identifier("namespace"));
  EXPECT_TRUE(fr::is_valid_identifier("avr_b1"));
}
