// Loading emitted coefficient JSON at run time: a valid file gives a table the runtime accepts
// and whose controller follows the documented difference equations; every kind of damage is
// rejected with a message that names the field.
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include <string>

#include "common/runtime/controller.hpp"
#include "common/hosted/coeff_file.hpp"
#include "tests/common/hosted/coeff_fixture.hpp"

namespace {

using namespace fopid::hosted;
using namespace fopid::hosted::test;
namespace rt = fopid::runtime;

std::string error_of(const nlohmann::json& doc) {
  try {
    parse_coeff_json(doc.dump(), "fixture.json");
  } catch (const CoeffError& e) {
    return e.what();
  }
  return "";
}

TEST(CoeffFile, LoadsAFloat32TableTheRuntimeAccepts) {
  const PidFixture p;
  const CoeffFile f = parse_coeff_json(fixture_json(p).dump(), "fixture.json");
  EXPECT_EQ(f.realization, "float32");
  EXPECT_FLOAT_EQ(f.ts_s, 0.001f);
  ASSERT_EQ(f.f32.size(), 1u);
  EXPECT_EQ(f.labels[0], "fixture");
  EXPECT_EQ(f.f32[0].n_branches, 3u);
  EXPECT_EQ(f.f32[0].branches[1].n_sections, 0u) << "the integrator is implicit in the runtime";
  EXPECT_EQ(f.f32[0].branches[2].n_sections, 1u);
  EXPECT_FLOAT_EQ(f.out_max_pu[0], 5.0f);
}

TEST(CoeffFile, LoadedDesignFollowsTheDocumentedDifferenceEquations) {
  // Constant error e = 1 from rest: P gives kp; the trapezoidal integrator adds gi (x[n] + x[n-1])
  // per step, i.e. gi (2n + 1) after step n; the derivative section y = x + c v with c = -1 and
  // v[n+1] = v[n] + dp (x - v) gives kd (1 - dp)^n.
  const PidFixture p;
  const CoeffFile f = parse_coeff_json(fixture_json(p).dump(), "fixture.json");
  rt::Controller<rt::Float32> c(f.f32[0]);
  for (int n = 0; n < 20; ++n) {
    const float u = c.step(1.0f);
    const double expected = 0.5 + 0.01 * (2.0 * n + 1.0) + 0.2 * std::pow(0.5, n);
    ASSERT_NEAR(u, expected, 1e-5) << n;
  }
}

TEST(CoeffFile, DamageIsRejectedNamingTheField) {
  const PidFixture p;
  auto doc = fixture_json(p);
  auto with = [&](auto edit) {
    auto d = doc;
    edit(d);
    return error_of(d);
  };
  EXPECT_NE(with([](auto& d) { d["checksum"] = "0x00000001"; }).find("checksum does not match"), std::string::npos);
  EXPECT_NE(with([](auto& d) { d["designs"][0]["branches"][0]["stored_gain"] = 0.6; }).find("checksum"), std::string::npos)
      << "a changed coefficient breaks the checksum";
  EXPECT_NE(with([](auto& d) { d.erase("ts_s"); }).find("ts_s: missing"), std::string::npos);
  EXPECT_NE(with([](auto& d) { d["realization"] = "float16"; }).find("realization"), std::string::npos);
  EXPECT_NE(with([](auto& d) { d["format_version"] = 99; }).find("format_version"), std::string::npos);
  EXPECT_NE(with([](auto& d) { d["designs"][0]["branches"][2]["kind"] = "lead"; }).find("designs[0].branches[2].kind"),
            std::string::npos);
  EXPECT_NE(with([](auto& d) { d["designs"][0]["branches"][2]["sections"][0]["stored"].erase("dp"); })
                .find("designs[0].branches[2].sections[0].stored.dp: missing"),
            std::string::npos);
  EXPECT_NE(with([](auto& d) { d["designs"][0]["branches"][2]["sections"][0]["stored"]["dp"] = "x"; })
                .find("not a number"),
            std::string::npos);
  EXPECT_NE(with([](auto& d) { d["checksum"] = "zz"; }).find("hexadecimal"), std::string::npos);
  EXPECT_NE(with([](auto& d) { d["designs"] = nlohmann::json::array(); }).find("designs"), std::string::npos);
  EXPECT_NE(error_of(nlohmann::json("not an object")).find("format_version: missing"), std::string::npos);
  try {
    parse_coeff_json("{ broken", "x.json");
    ADD_FAILURE() << "no error for broken JSON";
  } catch (const CoeffError& e) {
    EXPECT_NE(std::string(e.what()).find("not valid JSON"), std::string::npos);
  }
  try {
    load_coeff_file("/nonexistent/coeffs.json");
    ADD_FAILURE() << "no error for a missing file";
  } catch (const CoeffError& e) {
    EXPECT_NE(std::string(e.what()).find("cannot open"), std::string::npos);
  }
}

TEST(CoeffFile, ErrorsCarryTheFieldApartFromTheMessage) {
  auto doc = fixture_json(PidFixture{});
  doc["designs"][0]["branches"][2]["kind"] = "lead";
  try {
    parse_coeff_json(doc.dump(), "fixture.json");
    ADD_FAILURE() << "no error for an unknown branch kind";
  } catch (const CoeffError& e) {
    EXPECT_EQ(e.field(), "designs[0].branches[2].kind");
  }
  doc = fixture_json(PidFixture{});
  doc.erase("ts_s");
  try {
    parse_coeff_json(doc.dump(), "fixture.json");
    ADD_FAILURE() << "no error for a missing ts_s";
  } catch (const fopid::hosted::InputError& e) {
    EXPECT_EQ(e.field(), "ts_s") << "a CoeffError is an InputError";
  }
}

TEST(CoeffFile, BranchKindNamesAreTheOnesTheReaderAccepts) {
  EXPECT_STREQ(branch_kind_name(rt::BranchKind::proportional), "proportional");
  EXPECT_STREQ(branch_kind_name(rt::BranchKind::integral), "integral");
  EXPECT_STREQ(branch_kind_name(rt::BranchKind::derivative), "derivative");
}

}  // namespace
