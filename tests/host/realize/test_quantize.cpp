// Coefficient quantisation and acceptance (a) of issue 4 computed from the emitted JSON: the
// float32 and Q31 controllers of B1 and C1 at 1 ms and 0.1 ms within 0.05 dB / 0.5 deg of the
// float64 discrete design over [wb, pi/(2 Ts)]. The JSON response is evaluated here from the
// num/den polynomials (ascending powers of z^-1), independently of the library's delta-form code.
#include "host/realize/quantize.hpp"

#include <gtest/gtest.h>

#include <string>

#include "common/hosted/input_error.hpp"

#include <cmath>
#include <complex>
#include <cstdio>
#include <numbers>

#include "host/realize/accuracy.hpp"
#include "host/realize/emit.hpp"
#include "host/design/input_error.hpp"
#include "paper_designs.hpp"

namespace fr = fopid::realize;
using cd = std::complex<double>;

namespace {

cd poly(const nlohmann::json& c, cd zinv) {
  cd acc = 0.0, p = 1.0;
  for (const auto& v : c) {
    acc += v.get<double>() * p;
    p *= zinv;
  }
  return acc;
}

cd json_response(const nlohmann::json& design, double w, double ts) {
  const cd zinv = std::polar(1.0, -w * ts);
  cd h = 0.0;
  for (const auto& b : design["branches"]) {
    cd hb = b["gain"].get<double>();
    for (const auto& s : b["sections"]) hb *= poly(s["num"], zinv) / poly(s["den"], zinv);
    h += hb;
  }
  return h;
}

}  // namespace

TEST(Quantize, MantissaIsNormalisedAndRoundedToNearest) {
  const auto m = fr::to_mantissa(0.3, -31, 31);
  EXPECT_EQ(m.e, -1);  // 0.3 < 2^-1
  EXPECT_EQ(m.m, static_cast<std::int32_t>(std::nearbyint(0.3 * std::ldexp(1.0, 32))));
  const auto one = fr::to_mantissa(-1.0, -31, 31);
  EXPECT_EQ(one.m, INT32_MIN);
  EXPECT_EQ(one.e, 0);
  const auto big = fr::to_mantissa(1.0, -31, 31);  // +1 needs one more exponent bit than -1
  EXPECT_EQ(big.e, 1);
  EXPECT_EQ(big.m, 1 << 30);
  EXPECT_THROW(fr::to_mantissa(0.75, -62, -1), fopid::design::InputError);
}

TEST(Quantize, UnknownRealizationIsRejected) {
  EXPECT_EQ(fr::parse_realization("q31"), fr::Realization::q31);
  EXPECT_THROW(fr::parse_realization("q15"), fopid::design::InputError);
}

TEST(Quantize, SlowPoleKeepsItsDistanceFromOne) {
  // dp = 1e-6 (0.01 rad/s at 0.1 ms): float32 stores 1 - p with 24 significant bits, Q31 with 31.
  fr::DiscreteController d;
  d.ts_s = 1e-4;
  d.branches.push_back({"b", fr::BranchKind::proportional, 1.0, {{1e-6, -0.4, false}}});
  const auto f = fr::quantize(d, fr::Realization::float32, {}, {-1.0, 1.0});
  EXPECT_NEAR(f.branches[0].stored[0].dp / 1e-6, 1.0, 1e-7);
  const auto q = fr::quantize(d, fr::Realization::q31, {}, {-1.0, 1.0});
  EXPECT_NEAR(q.branches[0].stored[0].dp / 1e-6, 1.0, 1e-9);
  EXPECT_GE(q.branches[0].stored[0].dp_q, 1 << 30);
}

// Acceptance (a), from the JSON sections.
TEST(Quantize, Float32AndQ31MatchFloat64FromJsonSections) {
  for (const auto& pd : {fr::test::b1(), fr::test::c1()}) {
    for (double ts : {1e-3, 1e-4}) {
      const auto r = fr::test::realise(pd, ts);
      for (const auto real : {fr::Realization::float32, fr::Realization::q31}) {
        fr::EmitItem item;
        item.label = pd.id;
        item.quantized = fr::quantize(r.float64, real, {1.0, 1.0}, {-0.999, 0.999});
        fr::EmitOptions opt;
        opt.name = "acc";
        opt.realization = real;
        opt.tool_version = "test";
        const nlohmann::json doc = nlohmann::json::parse(fr::json_document(opt, {item}).dump());
        const auto& jd = doc["designs"][0];
        const fr::FrequencyResponse from_json = [&](double w) { return json_response(jd, w, ts); };
        const fr::FrequencyResponse f64 = [&](double w) { return fr::response(r.float64, w); };
        const fr::Deviation dev = fr::deviation(from_json, f64, 1e-2, std::numbers::pi / (2.0 * ts));
        EXPECT_LE(dev.max_db, 0.05) << pd.id << " " << fr::to_string(real) << " Ts " << ts;
        EXPECT_LE(dev.max_deg, 0.5) << pd.id << " " << fr::to_string(real) << " Ts " << ts;
        std::printf("[ realise  ] %s %-7s Ts=%g s: JSON sections vs float64 on [1e-2, %.4g]: %.2e dB %.2e deg\n",
                    pd.id.c_str(), fr::to_string(real), ts, std::numbers::pi / (2.0 * ts), dev.max_db, dev.max_deg);
      }
    }
  }
}

// float32 ends at 3.4e38: a gain beyond it is refused with the field, never stored as infinity.
TEST(Quantize, Float32OverflowIsRefusedNamingTheGains) {
  fr::DiscreteController d;
  d.ts_s = 1e-3;
  d.branches.push_back(fr::DiscreteBranch{.name = "P", .kind = fr::BranchKind::proportional, .gain = 1e39, .sections = {}});
  try {
    (void)fr::quantize(d, fr::Realization::float32, fr::Scaling{}, fr::Limits{});
    FAIL() << "1e39 accepted as a float32 gain";
  } catch (const fopid::hosted::InputError& e) {
    EXPECT_EQ(e.field(), "gains");
    EXPECT_NE(std::string(e.what()).find("does not fit float32"), std::string::npos) << e.what();
  }
  d.branches[0].gain = 3e38;  // below FLT_MAX: stored
  EXPECT_NO_THROW((void)fr::quantize(d, fr::Realization::float32, fr::Scaling{}, fr::Limits{}));
  try {
    (void)fr::quantize(d, fr::Realization::float32, fr::Scaling{}, fr::Limits{.out_min = -1e300, .out_max = 1e300});
    FAIL() << "limits of 1e300 accepted for float32";
  } catch (const fopid::hosted::InputError& e) {
    EXPECT_EQ(e.field(), "limits");
  }
}
