// The loader against the real emitter: a design discretised, quantised and written by
// host/realize (the code behind `fopid-tune emit`) loads into exactly the runtime table that
// the emitter's own conversion gives, for float32 and Q31, and runs identically.
#include <gtest/gtest.h>

#include <cstdint>

#include "common/runtime/controller.hpp"
#include "common/hosted/coeff_file.hpp"
#include "host/realize/discretize.hpp"
#include "host/realize/emit.hpp"
#include "host/realize/quantize.hpp"

namespace {

namespace rt = fopid::runtime;
namespace rz = fopid::realize;
using namespace fopid::hosted;

rz::ContinuousController pid_with_lead() {
  rz::ContinuousController c;
  rz::ContinuousBranch p;
  p.name = "proportional";
  p.kind = rt::BranchKind::proportional;
  p.gain = 0.96;
  rz::ContinuousBranch i;
  i.name = "integral";
  i.kind = rt::BranchKind::integral;
  i.gain = 0.36;
  i.s_power = -1;
  i.zero_corners_rad_s = {0.5};
  i.pole_corners_rad_s = {0.05};
  rz::ContinuousBranch d;
  d.name = "derivative";
  d.kind = rt::BranchKind::derivative;
  d.gain = 0.28;
  d.s_power = 1;
  d.zero_corners_rad_s = {2.0};
  d.pole_corners_rad_s = {40.0};
  d.rolloff_rad_s = 300.0;
  c.branches = {p, i, d};
  return c;
}

rz::QuantizedDesign quantized(rz::Realization r) {
  rz::DiscretizeOptions o;
  o.ts_s = 1e-3;
  const auto dc = rz::discretize(pid_with_lead(), o);
  return rz::quantize(dc, r, rz::Scaling{2.0, 16.0}, rz::Limits{-5.0, 5.0});
}

std::string emitted(rz::Realization r, const rz::QuantizedDesign& q) {
  rz::EmitOptions opt;
  opt.name = "itest";
  opt.realization = r;
  opt.tool_version = "test";
  rz::EmitItem item;
  item.label = "pid_lead";
  item.design = nlohmann::json::object();
  item.margins = nlohmann::json::object();
  item.accuracy = nlohmann::json::object();
  item.quantized = q;
  return rz::json_document(opt, {item, item}).dump(2);
}

TEST(CoeffFileEmitted, Float32LoadsTheEmittersTableAndRunsIdentically) {
  const auto q = quantized(rz::Realization::float32);
  const CoeffFile f = parse_coeff_json(emitted(rz::Realization::float32, q), "itest.json");
  const rt::Design<rt::Float32> want = rz::to_runtime_f32(q);
  ASSERT_EQ(f.f32.size(), 2u);
  const auto& got = f.f32[1];
  ASSERT_EQ(got.n_branches, want.n_branches);
  EXPECT_EQ(got.out_min, want.out_min);
  EXPECT_EQ(got.out_max, want.out_max);
  for (std::size_t b = 0; b < want.n_branches; ++b) {
    EXPECT_EQ(got.branches[b].kind, want.branches[b].kind);
    EXPECT_EQ(got.branches[b].gain, want.branches[b].gain) << b;
    ASSERT_EQ(got.branches[b].n_sections, want.branches[b].n_sections) << b;
    for (std::size_t s = 0; s < want.branches[b].n_sections; ++s) {
      EXPECT_EQ(got.branches[b].sections[s].dp, want.branches[b].sections[s].dp);
      EXPECT_EQ(got.branches[b].sections[s].c, want.branches[b].sections[s].c);
    }
  }
  rt::Controller<rt::Float32> a(got);
  rt::Controller<rt::Float32> b(want);
  for (int n = 0; n < 500; ++n) {
    const float e = 0.01f * static_cast<float>((n * 37) % 11 - 5);
    ASSERT_EQ(a.step(e), b.step(e)) << n;
  }
}

TEST(CoeffFileEmitted, Q31LoadsTheEmittersTableAndRunsIdentically) {
  const auto q = quantized(rz::Realization::q31);
  const CoeffFile f = parse_coeff_json(emitted(rz::Realization::q31, q), "itest.json");
  const rt::Design<rt::Q31> want = rz::to_runtime_q31(q);
  ASSERT_EQ(f.q31.size(), 2u);
  EXPECT_FLOAT_EQ(f.error_full_scale, 2.0f);
  EXPECT_FLOAT_EQ(f.command_full_scale, 16.0f);
  const auto& got = f.q31[0];
  EXPECT_EQ(got.out_min, want.out_min);
  EXPECT_EQ(got.out_max, want.out_max);
  rt::Controller<rt::Q31> a(got);
  rt::Controller<rt::Q31> b(want);
  for (int n = 0; n < 500; ++n) {
    const std::int32_t e = ((n * 7919) % 2001 - 1000) * 100000;
    ASSERT_EQ(a.step(e), b.step(e)) << n;
  }
}

// A JSON integer beyond int64 (nlohmann keeps it unsigned) must not wrap into range: 2^64 - 6
// once loaded as the exponent -6.
TEST(CoeffFileEmitted, AnIntegerBeyondInt64IsOutOfRangeNotWrapped) {
  const auto q = quantized(rz::Realization::q31);
  auto doc = nlohmann::json::parse(emitted(rz::Realization::q31, q));
  auto& gain = doc["designs"][0]["branches"][0]["stored_gain"];
  ASSERT_TRUE(gain.contains("exp")) << gain.dump();
  gain["exp"] = std::uint64_t{18446744073709551610u};
  try {
    parse_coeff_json(doc.dump(), "itest.json");
    FAIL() << "accepted an exponent of 2^64 - 6";
  } catch (const CoeffError& e) {
    EXPECT_NE(std::string(e.what()).find("exp: out of range [-128, 127]"), std::string::npos) << e.what();
  }
}

// A float32 file's coefficient beyond float's range must not become inf.
TEST(CoeffFileEmitted, ANumberBeyondFloat32IsOutOfRange) {
  const auto q = quantized(rz::Realization::float32);
  auto doc = nlohmann::json::parse(emitted(rz::Realization::float32, q));
  auto& branch = doc["designs"][0]["branches"][0];
  ASSERT_TRUE(branch.contains("stored_gain")) << branch.dump();
  branch["stored_gain"] = 1e39;
  try {
    parse_coeff_json(doc.dump(), "itest.json");
    FAIL() << "accepted a gain of 1e39 in float32";
  } catch (const CoeffError& e) {
    EXPECT_NE(std::string(e.what()).find("stored_gain: beyond float32"), std::string::npos) << e.what();
  }
}

}  // namespace
