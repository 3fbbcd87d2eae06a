// The deployment profile file: defaults, the round trip, and a refusal naming the key for every
// kind of bad value.
#include "common/hosted/deployment_profile.hpp"

#include <gtest/gtest.h>

#include <cstdio>
#include <fstream>
#include <string>

#include "common/hosted/input_error.hpp"

namespace h = fopid::hosted;
using nlohmann::json;

TEST(DeploymentProfile, DefaultsAreTheDocumentedOnes) {
  const json j = json::parse(h::one_line(h::DeploymentProfile{}));
  EXPECT_EQ(j, json::parse(R"({"ts_s": 0.001, "realization": "float32", "method": "tustin", "prewarp_rad_s": 0.0,
    "order": 5, "band_rad_s": [0.01, 1000.0], "rolloff_rad_s": 0.0, "delay_samples": 1, "limits_pu": [-5.0, 5.0],
    "error_full_scale_pu": 1.0, "command_full_scale_pu": 5.0, "derivative": "error"})"));
  // The one line keeps the documented key order, so a CSV comment reads like the file.
  EXPECT_EQ(h::one_line(h::DeploymentProfile{}).rfind("{\"ts_s\":0.001,\"realization\":\"float32\",\"method\"", 0), 0u);
}

TEST(DeploymentProfile, RoundTripsAndAMissingKeyKeepsItsDefault) {
  h::DeploymentProfile p;
  p.ts_s = 0.002;
  p.realization = "q31";
  p.band_wb_rad_s = 0.1;
  p.band_wh_rad_s = 500.0;
  p.limit_min_pu = -3.0;
  p.derivative = "measurement";
  p.delay_samples = 0;
  EXPECT_EQ(h::profile_from_json(json::parse(h::profile_file_text(p))), p);
  EXPECT_EQ(h::profile_from_json(json::parse(h::one_line(p))), p);
  const h::DeploymentProfile q = h::profile_from_json(json::parse(R"({"ts_s": 0.002})"));
  EXPECT_EQ(q.ts_s, 0.002);
  EXPECT_EQ(h::profile_differences(q, h::DeploymentProfile{}), std::vector<std::string>{"ts_s"});
  EXPECT_EQ(h::profile_differences(p, h::DeploymentProfile{}),
            (std::vector<std::string>{"ts_s", "realization", "band_rad_s", "delay_samples", "limits_pu", "derivative"}));
}

TEST(DeploymentProfile, RefusesEveryBadValueNamingItsKey) {
  const struct {
    const char* text;
    const char* field;
  } cases[] = {
      {R"([1, 2])", "profile"},
      {R"({"ts": 0.001})", "profile.ts"},
      {R"({"ts_s": "0.001"})", "profile.ts_s"},
      {R"({"ts_s": 1e999})", "profile"},  // beyond double: the JSON itself is refused
      {R"({"realization": "q15"})", "profile.realization"},
      {R"({"method": 3})", "profile.method"},
      {R"({"order": 5.5})", "profile.order"},
      {R"({"order": 9223372036854775807})", "profile.order"},
      {R"({"band_rad_s": [100, 0.01]})", "profile.band_rad_s"},
      {R"({"band_rad_s": [0.01]})", "profile.band_rad_s"},
      {R"({"limits_pu": [-5, "5"]})", "profile.limits_pu[1]"},
      {R"({"delay_samples": true})", "profile.delay_samples"},
      {R"({"derivative": "setpoint"})", "profile.derivative"},
      {R"({"error_full_scale_pu": null})", "profile.error_full_scale_pu"},
  };
  const std::string path = testing::TempDir() + "/profile_case.json";
  for (const auto& c : cases) {
    std::ofstream(path) << c.text;
    try {
      (void)h::read_profile_file(path);
      ADD_FAILURE() << c.text << " was accepted";
    } catch (const h::InputError& e) {
      EXPECT_EQ(e.field(), c.field) << c.text << ": " << e.what();
      EXPECT_NE(std::string(e.what()).find(path), std::string::npos) << e.what();
    }
  }
  std::remove(path.c_str());
}

TEST(DeploymentProfile, ReadsItselfBackFromACommentLine) {
  h::DeploymentProfile p;
  p.ts_s = 0.0005;
  h::DeploymentProfile back;
  EXPECT_TRUE(h::profile_from_comment_line(std::string(h::kProfileCommentPrefix) + h::one_line(p) + "\r", back));
  EXPECT_EQ(back, p);
  EXPECT_FALSE(h::profile_from_comment_line("# front: ideal (approx exact)", back));
  EXPECT_THROW(h::profile_from_comment_line("# profile: {\"ts_s\": [", back), h::InputError);
}
