#include "common/hosted/input_file.hpp"

#include <gtest/gtest.h>
#include <sys/stat.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <functional>

#include "common/hosted/input_error.hpp"
#include "tests/common/hosted/scratch_dir.hpp"

namespace fs = std::filesystem;
using fopid::hosted::InputError;
using fopid::hosted::parse_json_input;
using fopid::hosted::read_input_file;

namespace {

struct Refusal {
  std::string field, message;
};

Refusal refusal(const std::function<void()>& f) {
  try {
    f();
  } catch (const InputError& e) {
    return {e.field(), e.what()};
  }
  return {"", "(accepted)"};
}

fs::path scratch() { return fopid::test::process_scratch("fopid_input_file"); }

}  // namespace

TEST(InputFile, ReadsARegularFileWhole) {
  const fs::path p = scratch() / "a.json";
  std::ofstream(p) << "{\"ts_s\": 0.001}\n";
  EXPECT_EQ(read_input_file(p.string(), "scenario"), "{\"ts_s\": 0.001}\n");
}

TEST(InputFile, ADirectoryADeviceAndAFifoAreRefusedWithoutReadingThem) {
  const Refusal dir = refusal([] { read_input_file(fs::temp_directory_path().string(), "coeffs"); });
  EXPECT_NE(dir.message.find("is a directory"), std::string::npos) << dir.message;
  EXPECT_EQ(dir.field, "coeffs");
  // /dev/zero never ends: reading it would hang or exhaust memory.
  const Refusal zero = refusal([] { read_input_file("/dev/zero", "coeffs"); });
  EXPECT_NE(zero.message.find("'/dev/zero': it is a character device"), std::string::npos) << zero.message;
  const fs::path fifo = scratch() / "fifo";
  fs::remove(fifo);
  ASSERT_EQ(::mkfifo(fifo.c_str(), 0600), 0);
  const Refusal f = refusal([&] { read_input_file(fifo.string(), "plant.file"); });
  EXPECT_NE(f.message.find("is a FIFO"), std::string::npos) << f.message;
  EXPECT_EQ(f.field, "plant.file");
}

TEST(InputFile, AFileAboveTheLimitIsRefusedBeforeItIsRead) {
  const fs::path p = scratch() / "huge.json";
  std::ofstream(p) << "{}";
  fs::resize_file(p, fopid::hosted::kMaxInputFileBytes + 1);  // sparse: no disk used
  const Refusal r = refusal([&] { read_input_file(p.string(), "scenario", "scenario"); });
  EXPECT_NE(r.message.find("cannot read scenario '" + p.string() + "': it is 16777217 bytes, more than the 16777216"),
            std::string::npos)
      << r.message;
  fs::remove(p);
}

TEST(InputFile, AMissingFileNamesThePathAndTheReason) {
  const Refusal r = refusal([] { read_input_file("/nonexistent_fopid/x.json", "coeffs"); });
  EXPECT_NE(r.message.find("cannot read input file '/nonexistent_fopid/x.json': No such file"), std::string::npos)
      << r.message;
}

TEST(InputFile, ANumberBeyondDoubleAndMalformedTextAreInputErrors) {
  const Refusal big = refusal([] { parse_json_input("{\"kp\": 1e999}", "c.json", "coeffs"); });
  EXPECT_NE(big.message.find("c.json: not valid JSON"), std::string::npos) << big.message;
  EXPECT_NE(big.message.find("number overflow"), std::string::npos) << big.message;
  const Refusal bad = refusal([] { parse_json_input("{\"kp\": ", "c.json", "coeffs"); });
  EXPECT_NE(bad.message.find("c.json: not valid JSON"), std::string::npos) << bad.message;
  EXPECT_EQ(parse_json_input("{\"kp\": 1e308}", "c.json", "coeffs")["kp"].get<double>(), 1e308);
}
