// The architecture rule, checked on the source text so that a violation fails CI, not a review:
//   host/, firmware/ and hil/ are wings standing on the floors in common/;
//   the freestanding floor (common/ outside common/hosted/) uses nothing hosted and no wing;
//   the hosted floor (common/hosted/) uses no wing, and only host/, hil/ and firmware/board/linux/
//   may use it;
//   hil/ may use firmware/app/ as its device under test;
//   no other wing uses another.
// tests/ and bench/ may join wings (an integration test does) and are not checked.
#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <regex>
#include <string>
#include <vector>

namespace fs = std::filesystem;

namespace {

bool starts_with(const std::string& s, const std::string& prefix) { return s.rfind(prefix, 0) == 0; }

// May the file at `source` (a path relative to the repository root) include `target`?
bool allowed(const std::string& source, const std::string& target) {
  if (starts_with(target, "common/hosted/")) {
    return starts_with(source, "common/hosted/") || starts_with(source, "host/") || starts_with(source, "hil/") ||
           starts_with(source, "firmware/board/linux/");
  }
  if (starts_with(target, "common/")) return true;
  if (starts_with(target, "host/")) return starts_with(source, "host/");
  if (starts_with(target, "hil/")) return starts_with(source, "hil/");
  if (starts_with(target, "firmware/app/")) return starts_with(source, "firmware/") || starts_with(source, "hil/");
  if (starts_with(target, "firmware/")) return starts_with(source, "firmware/");
  return true;  // not a folder of the rule (a system or library header written with quotes)
}

std::vector<std::string> violations_in(const fs::path& root) {
  std::vector<std::string> found;
  const std::regex include_re(R"re(^\s*#\s*include\s*"((common|host|firmware|hil)/[^"]+)")re");
  for (const char* top : {"common", "host", "firmware", "hil"}) {
    if (!fs::exists(root / top)) continue;
    for (const auto& entry : fs::recursive_directory_iterator(root / top)) {
      if (!entry.is_regular_file()) continue;
      const auto ext = entry.path().extension().string();
      if (ext != ".hpp" && ext != ".cpp" && ext != ".h" && ext != ".c" && ext != ".cc") continue;
      const std::string source = fs::relative(entry.path(), root).generic_string();
      std::ifstream in(entry.path());
      std::string line;
      int line_no = 0;
      while (std::getline(in, line)) {
        ++line_no;
        std::smatch m;
        if (std::regex_search(line, m, include_re) && !allowed(source, m[1])) {
          found.push_back(source + ":" + std::to_string(line_no) + ": " + line);
        }
      }
    }
  }
  return found;
}

std::string listing(const std::vector<std::string>& v) {
  std::string out;
  for (const auto& s : v) out += s + "\n";
  return out;
}

TEST(WingIncludes, TheTreeKeepsTheRule) {
  const auto v = violations_in(FOPID_SOURCE_DIR);
  EXPECT_TRUE(v.empty()) << listing(v);
}

TEST(WingIncludes, RuleAsStated) {
  // Floors.
  EXPECT_TRUE(allowed("common/hosted/coeff_file.cpp", "common/runtime/table.hpp"));
  EXPECT_FALSE(allowed("common/runtime/controller.hpp", "common/hosted/coeff_file.hpp"));
  EXPECT_FALSE(allowed("common/can/codec.hpp", "firmware/app/hal.hpp"));
  EXPECT_FALSE(allowed("common/hosted/coeff_file.cpp", "firmware/app/law_set.hpp"));
  EXPECT_FALSE(allowed("common/hosted/plant_json.cpp", "host/design/plant.hpp"));
  // Who may use the hosted floor.
  EXPECT_TRUE(allowed("host/design/plant.cpp", "common/hosted/plant_json.hpp"));
  EXPECT_TRUE(allowed("hil/runner/scenario.cpp", "common/hosted/plant_json.hpp"));
  EXPECT_TRUE(allowed("firmware/board/linux/main.cpp", "common/hosted/socketcan.hpp"));
  EXPECT_FALSE(allowed("firmware/app/control_app.hpp", "common/hosted/socketcan.hpp"));
  EXPECT_FALSE(allowed("firmware/board/stm32-common/bxcan.cpp", "common/hosted/atomic_file.hpp"));
  // hil's device under test, and nothing else across wings.
  EXPECT_TRUE(allowed("hil/runner/device_under_test.hpp", "firmware/app/control_app.hpp"));
  EXPECT_FALSE(allowed("hil/runner/reference_sim.cpp", "firmware/board/linux/runner.hpp"));
  EXPECT_FALSE(allowed("host/cli/cmd_emit.cpp", "firmware/app/control_app.hpp"));
  EXPECT_FALSE(allowed("host/cli/cmd_emit.cpp", "hil/runner/scenario.hpp"));
  EXPECT_FALSE(allowed("firmware/board/linux/main.cpp", "hil/runner/scenario.hpp"));
  EXPECT_FALSE(allowed("firmware/app/control_app.hpp", "host/realize/emit.hpp"));
  EXPECT_FALSE(allowed("hil/runner/run_main.cpp", "host/design/plant.hpp"));
  EXPECT_TRUE(allowed("firmware/board/linux/main.cpp", "firmware/app/control_app.hpp"));
}

TEST(WingIncludes, DetectorFindsPlantedViolations) {
  // Guards the scanner itself: one that matches nothing would pass the test above forever.
  const fs::path probe = fs::temp_directory_path() / ("fopid_arch_probe_" + std::to_string(::getpid()));
  fs::create_directories(probe / "host");
  fs::create_directories(probe / "firmware" / "app");
  fs::create_directories(probe / "hil");
  { std::ofstream(probe / "host" / "a.cpp") << "#include \"common/x.hpp\"\n#include \"hil/plant/plant.hpp\"\n"; }
  { std::ofstream(probe / "firmware" / "app" / "b.hpp") << "#include \"common/hosted/atomic_file.hpp\"\n"; }
  { std::ofstream(probe / "hil" / "c.cpp") << "#include \"firmware/app/control_app.hpp\"\n#include \"firmware/board/linux/runner.hpp\"\n"; }
  const auto v = violations_in(probe);
  fs::remove_all(probe);
  ASSERT_EQ(v.size(), 3u) << listing(v);
  EXPECT_NE(listing(v).find("host/a.cpp:2"), std::string::npos) << listing(v);
  EXPECT_NE(listing(v).find("firmware/app/b.hpp:1"), std::string::npos) << listing(v);
  EXPECT_NE(listing(v).find("hil/c.cpp:2"), std::string::npos) << listing(v);
}

}  // namespace
