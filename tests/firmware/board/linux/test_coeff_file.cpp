// Loading emitted coefficient JSON at run time: a valid file gives a table the runtime accepts
// and whose controller follows the documented difference equations; every kind of damage is
// rejected with a message that names the field.
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include <string>

#include "common/runtime/controller.hpp"
#include "firmware/board/linux/coeff_file.hpp"
#include "tests/firmware/board/linux/coeff_fixture.hpp"

namespace {

using namespace fopid::board::linux_can;
using namespace fopid::board::linux_can::test;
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

TEST(CoeffFile, DerivativeOnlyDesignKeepsJustTheDerivativeBranch) {
  const PidFixture p;
  const CoeffFile f = parse_coeff_json(fixture_json(p).dump(), "fixture.json");
  const auto d = derivative_only(f.f32[0]);
  ASSERT_EQ(d.n_branches, 1u);
  EXPECT_EQ(d.branches[0].kind, rt::BranchKind::derivative);
  rt::Controller<rt::Float32> c(d);
  EXPECT_NEAR(c.step(1.0f), 0.2f, 1e-6f);
  EXPECT_NEAR(c.step(1.0f), 0.1f, 1e-6f);
  rt::Design<rt::Float32> no_d = f.f32[0];
  no_d.n_branches = 2;
  rt::Controller<rt::Float32> z(derivative_only(no_d));
  EXPECT_EQ(z.step(1.0f), 0.0f);
}

TEST(CoeffFile, WithoutDerivativeKeepsPAndIAndTheLimits) {
  // The sum of the two parts is the whole law while nothing saturates.
  const PidFixture p;
  const CoeffFile f = parse_coeff_json(fixture_json(p).dump(), "fixture.json");
  const auto pi = without_derivative(f.f32[0]);
  ASSERT_EQ(pi.n_branches, 2u);
  for (std::size_t b = 0; b < pi.n_branches; ++b) EXPECT_NE(pi.branches[b].kind, rt::BranchKind::derivative);
  EXPECT_EQ(pi.out_min, f.f32[0].out_min);
  EXPECT_EQ(pi.out_max, f.f32[0].out_max);
  const auto d = derivative_only(f.f32[0]);
  rt::Controller<rt::Float32> whole(f.f32[0]), a(pi), b(d);
  for (int n = 0; n < 5; ++n) {
    const float e = 0.3f * static_cast<float>(n % 3) - 0.1f;
    EXPECT_NEAR(whole.step(e), a.step(e) + b.step(e), 1e-6f) << n;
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

}  // namespace
