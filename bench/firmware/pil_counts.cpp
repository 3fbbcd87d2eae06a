// fopid-bench-pil-counts: instruction counts per control step of the MPS2 PIL images under QEMU
// (-icount shift=0, SysTick at 25 MHz: 40 instructions per tick, so every figure is +-40). The
// input is the closed-loop PIL scenario of tests/firmware/board (4 s at 1 kHz, host build of the
// application with B1 N = 5 float32); every image replays the same measurement stream. For each
// image the console's summary gives min / median / max for the runtime controller's step alone
// and for the whole application step. Output: one JSON document on stdout (scripts/bench.sh).
//   fopid-bench-pil-counts <work dir>
#include <unistd.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <regex>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "firmware/board/pil/frame_record.hpp"
#include "tests/firmware/board/pil_scenario.hpp"
#include "tests/firmware/board/qemu_run.hpp"

namespace fs = std::filesystem;

int main(int argc, char** argv) {
  if (argc != 2) {
    std::cerr << "usage: fopid-bench-pil-counts <work dir>\n";
    return 2;
  }
  const fs::path dir = argv[1];
  fs::create_directories(dir);
  const auto sc = fopid::test::record_closed_loop(4000);
  {
    std::ofstream f(dir / "in.bin", std::ios::binary);
    for (const auto& r : sc.input) {
      std::uint8_t b[fopid::board::pil::kRecordBytes];
      fopid::board::pil::encode_record(r, b);
      f.write(reinterpret_cast<const char*>(b), sizeof b);
    }
  }
  struct Image {
    const char* board;
    const char* numeric;
    const char* core;
    int order;
  };
  const Image images[] = {{"mps2-an386", "float32", "Cortex-M4F", 2}, {"mps2-an386", "float32", "Cortex-M4F", 5},
                          {"mps2-an385", "q31", "Cortex-M3", 2}, {"mps2-an385", "q31", "Cortex-M3", 5}};
  const std::regex stats(R"((app|controller) instructions/step min (\d+) median (\d+) max (\d+))");
  nlohmann::json out = nlohmann::json::array();
  int rc = 0;
  for (const auto& im : images) {
    const std::string name = std::string(im.board) + "-pil-b1_n" + std::to_string(im.order) +
                             (std::string(im.numeric) == "q31" ? "_q31" : "_f32");
    const auto r = fopid::test::run_qemu(im.board, fopid::test::image_path(im.board, name),
                                         {"in=" + (dir / "in.bin").string(), "out=" + (dir / (name + ".out")).string()},
                                         300);
    nlohmann::json j = {{"image", name}, {"board", im.board}, {"core", im.core}, {"realization", im.numeric},
                        {"order", im.order}, {"exit_status", r.exit_status}};
    for (std::sregex_iterator it(r.console.begin(), r.console.end(), stats), end; it != end; ++it) {
      const auto& m = *it;
      j[m[1].str()] = {{"min", std::stoul(m[2].str())}, {"median", std::stoul(m[3].str())}, {"max", std::stoul(m[4].str())}};
    }
    if (r.exit_status != 0 || !j.contains("controller")) {
      std::cerr << "fopid-bench-pil-counts: " << name << " failed (exit " << r.exit_status << "): " << r.console << "\n";
      rc = 1;
    }
    out.push_back(j);
  }
  std::cout << out.dump(2) << "\n";
  return rc;
}
