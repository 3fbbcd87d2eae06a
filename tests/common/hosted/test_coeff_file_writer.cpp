// The coefficient file's writer against its reader: what is written reads back field by field,
// for float32 and Q31, and a file whose checksum no longer matches its content is refused.
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include <string>

#include "common/hosted/coeff_file.hpp"
#include "common/hosted/coeff_file_writer.hpp"
#include "tests/common/runtime/design_builder.hpp"

namespace {

using namespace fopid::hosted;
namespace rt = fopid::runtime;

// A P + I + D design with one roll-off section on the derivative, in the realisation's units.
template <class R>
rt::Design<R> pid_design(typename R::Gain kp, typename R::Gain gi, typename R::Gain kd, typename R::Section roll_off,
                         typename R::signal_type out_min, typename R::signal_type out_max) {
  return rt::test::DesignBuilder<R>(out_min, out_max).p(kp).i(gi).d(kd, {roll_off}).design;
}

CoeffTable<rt::Float32> float32_table() {
  CoeffTable<rt::Float32> t{.name = "rt_f32", .ts_s = 0.001, .error_full_scale = 1.0, .command_full_scale = 1.0,
                            .designs = {}};
  t.designs.push_back({.label = "first", .out_min_pu = -5.0, .out_max_pu = 5.0,
                       .stored = pid_design<rt::Float32>(0.5f, 0.01f, 0.2f, {0.5f, -1.0f}, -5.0f, 5.0f)});
  t.designs.push_back({.label = "second", .out_min_pu = -2.0, .out_max_pu = 3.0,
                       .stored = pid_design<rt::Float32>(0.96f, 1.8e-4f, 0.28f, {0.25f, -1.0f}, -2.0f, 3.0f)});
  return t;
}

CoeffTable<rt::Q31> q31_table() {
  CoeffTable<rt::Q31> t{.name = "rt_q31", .ts_s = 0.001, .error_full_scale = 2.0, .command_full_scale = 16.0,
                        .designs = {}};
  t.designs.push_back({.label = "only", .out_min_pu = -5.0, .out_max_pu = 5.0,
                       .stored = pid_design<rt::Q31>({1073741824, -2}, {1288490189, -40}, {1717986918, 3},
                                                     {1073741824, 1, -2147483647 - 1, 0}, -671088640, 671088640)});
  return t;
}

template <class R>
void expect_same_branches(const rt::Design<R>& got, const rt::Design<R>& want);

template <>
void expect_same_branches(const rt::Design<rt::Float32>& got, const rt::Design<rt::Float32>& want) {
  ASSERT_EQ(got.n_branches, want.n_branches);
  for (std::uint32_t b = 0; b < want.n_branches; ++b) {
    EXPECT_EQ(got.branches[b].kind, want.branches[b].kind) << b;
    EXPECT_EQ(got.branches[b].gain, want.branches[b].gain) << b;
    ASSERT_EQ(got.branches[b].n_sections, want.branches[b].n_sections) << b;
    for (std::uint32_t s = 0; s < want.branches[b].n_sections; ++s) {
      EXPECT_EQ(got.branches[b].sections[s].dp, want.branches[b].sections[s].dp);
      EXPECT_EQ(got.branches[b].sections[s].c, want.branches[b].sections[s].c);
    }
  }
  EXPECT_EQ(got.out_min, want.out_min);
  EXPECT_EQ(got.out_max, want.out_max);
}

template <>
void expect_same_branches(const rt::Design<rt::Q31>& got, const rt::Design<rt::Q31>& want) {
  ASSERT_EQ(got.n_branches, want.n_branches);
  for (std::uint32_t b = 0; b < want.n_branches; ++b) {
    EXPECT_EQ(got.branches[b].kind, want.branches[b].kind) << b;
    EXPECT_EQ(got.branches[b].gain.q, want.branches[b].gain.q) << b;
    EXPECT_EQ(got.branches[b].gain.exp, want.branches[b].gain.exp) << b;
    ASSERT_EQ(got.branches[b].n_sections, want.branches[b].n_sections) << b;
    for (std::uint32_t s = 0; s < want.branches[b].n_sections; ++s) {
      const auto& g = got.branches[b].sections[s];
      const auto& w = want.branches[b].sections[s];
      EXPECT_EQ(g.dp_q, w.dp_q);
      EXPECT_EQ(g.dp_sh, w.dp_sh);
      EXPECT_EQ(g.c_q, w.c_q);
      EXPECT_EQ(g.c_exp, w.c_exp);
    }
  }
  EXPECT_EQ(got.out_min, want.out_min);
  EXPECT_EQ(got.out_max, want.out_max);
}

template <class R>
void expect_round_trip(const CoeffTable<R>& t, const std::vector<rt::Design<R>>& (*designs_of)(const CoeffFile&)) {
  const CoeffFile f = parse_coeff_json(coeff_json(t).dump(2), "written.json");
  EXPECT_EQ(f.name, t.name);
  EXPECT_EQ(f.realization, realization_name<R>());
  EXPECT_EQ(f.ts_s, static_cast<float>(t.ts_s));
  EXPECT_EQ(f.error_full_scale, static_cast<float>(t.error_full_scale));
  EXPECT_EQ(f.command_full_scale, static_cast<float>(t.command_full_scale));
  EXPECT_EQ(f.checksum, coeff_checksum(t));
  const auto& read = designs_of(f);
  ASSERT_EQ(read.size(), t.designs.size());
  for (std::size_t i = 0; i < t.designs.size(); ++i) {
    EXPECT_EQ(f.labels[i], t.designs[i].label);
    EXPECT_EQ(f.out_min_pu[i], static_cast<float>(t.designs[i].out_min_pu));
    EXPECT_EQ(f.out_max_pu[i], static_cast<float>(t.designs[i].out_max_pu));
    expect_same_branches(read[i], t.designs[i].stored);
  }
}

TEST(CoeffFileWriter, Float32TableReadsBackFieldByField) {
  expect_round_trip<rt::Float32>(float32_table(), [](const CoeffFile& f) -> const auto& { return f.f32; });
}

TEST(CoeffFileWriter, Q31TableReadsBackFieldByField) {
  expect_round_trip<rt::Q31>(q31_table(), [](const CoeffFile& f) -> const auto& { return f.q31; });
}

TEST(CoeffFileWriter, IntegralBranchListsItsIntegratorLast) {
  const auto doc = coeff_json(float32_table());
  const auto& sections = doc["designs"][0]["branches"][1]["sections"];
  ASSERT_EQ(sections.size(), 1u);
  EXPECT_EQ(sections[0]["type"], "integrator");
  EXPECT_EQ(doc["designs"][0]["branches"][2]["sections"][0]["type"], "delta");
}

TEST(CoeffFileWriter, CorruptedChecksumIsRejected) {
  auto doc = coeff_json(float32_table());
  char other[16];
  std::snprintf(other, sizeof other, "0x%08x", coeff_checksum(float32_table()) ^ 1u);
  doc["checksum"] = other;
  try {
    parse_coeff_json(doc.dump(), "corrupt.json");
    FAIL() << "a wrong checksum was accepted";
  } catch (const CoeffError& e) {
    EXPECT_EQ(e.field(), "table");
    EXPECT_NE(std::string(e.what()).find("checksum"), std::string::npos) << e.what();
  }
}

TEST(CoeffFileWriter, CoefficientChangedAfterWritingIsRejected) {
  auto doc = coeff_json(float32_table());
  doc["designs"][1]["branches"][0]["stored_gain"] = 0.97;
  EXPECT_THROW(parse_coeff_json(doc.dump(), "edited.json"), CoeffError);
}

TEST(CoeffFileWriter, Float64IsWrittenButNotAcceptedByTheController) {
  CoeffTable<rt::Float64> t{.name = "rt_f64", .ts_s = 0.001, .error_full_scale = 1.0, .command_full_scale = 1.0,
                            .designs = {}};
  t.designs.push_back({.label = "f64", .out_min_pu = -5.0, .out_max_pu = 5.0,
                       .stored = pid_design<rt::Float64>(0.5, 0.01, 0.2, {0.5, -1.0}, -5.0, 5.0)});
  const auto doc = coeff_json(t);
  EXPECT_EQ(doc["realization"], "float64");
  EXPECT_EQ(doc["designs"][0]["branches"][2]["sections"][0]["stored"]["dp"], 0.5);
  try {
    parse_coeff_json(doc.dump(), "f64.json");
    FAIL() << "fopid-ctrl runs float32 and q31 only";
  } catch (const CoeffError& e) {
    EXPECT_EQ(e.field(), "realization");
  }
}

}  // namespace
