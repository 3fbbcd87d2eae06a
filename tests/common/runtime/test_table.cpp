// Table validation and checksum: each corruption is caught, by name, at compile time and run time.
#include "common/runtime/table.hpp"

#include <gtest/gtest.h>

#include "tests/common/runtime/design_builder.hpp"

namespace rt = fopid::runtime;

namespace {

constexpr rt::Table<rt::Float32, 2> make_table() {
  auto t = rt::test::table_of<rt::Float32, 2>(1e-3f, 1.0f, 10.0f);
  for (auto& d : t.designs) {
    d = rt::test::DesignBuilder<rt::Float32>(-5.0f, 5.0f).p(1.5f).i(2e-4f, {{1e-5f, -0.4f}}).design;
  }
  t.checksum = rt::content_checksum(t);
  return t;
}

constexpr auto kGood = make_table();
static_assert(rt::validate(kGood) == rt::TableStatus::ok, "a well-formed table validates at compile time");

template <class F>
rt::TableStatus status_after(F corrupt) {
  auto t = kGood;
  corrupt(t);
  t.checksum = rt::content_checksum(t);  // isolate the field check from the checksum check
  return rt::validate(t);
}

}  // namespace

TEST(Fnv1a, MatchesPublishedValue) {
  // FNV-1a 32-bit of the bytes "abcd" is 0xce3479bd (reference value of the FNV specification).
  rt::Fnv1a f;
  f.word(0x64636261u);
  EXPECT_EQ(f.h, 0xce3479bdu);
}

TEST(TableValidation, DetectsEachCorruption) {
  using S = rt::TableStatus;
  EXPECT_EQ(status_after([](auto& t) { t.format = 99; }), S::bad_format);
  EXPECT_EQ(status_after([](auto& t) { t.realization = rt::Q31::id; }), S::wrong_realization);
  EXPECT_EQ(status_after([](auto& t) { t.ts_s = 0.0f; }), S::bad_ts);
  EXPECT_EQ(status_after([](auto& t) { t.command_full_scale = -1.0f; }), S::bad_full_scale);
  EXPECT_EQ(status_after([](auto& t) { t.n_designs = 1; }), S::bad_design_count);
  EXPECT_EQ(status_after([](auto& t) { t.designs[1].n_branches = 0; }), S::bad_branch_count);
  EXPECT_EQ(status_after([](auto& t) { t.designs[0].branches[0].kind = rt::BranchKind::integral; }),
            S::two_integrators);
  EXPECT_EQ(status_after([](auto& t) { t.designs[0].branches[1].n_sections = 25; }), S::too_many_sections);
  // dp = 0 puts the pole on z = 1 (an unintended integrator); dp > 1 a negative pole.
  EXPECT_EQ(status_after([](auto& t) { t.designs[1].branches[1].sections[0].dp = 0.0f; }), S::bad_section);
  EXPECT_EQ(status_after([](auto& t) { t.designs[1].branches[1].sections[0].dp = 1.5f; }), S::bad_section);
  EXPECT_EQ(status_after([](auto& t) { t.designs[0].branches[0].gain = 1.0f / 0.0f; }), S::bad_gain);
  EXPECT_EQ(status_after([](auto& t) { t.designs[0].out_max = -6.0f; }), S::bad_limits);
}

TEST(TableValidation, ChecksumCoversEveryCoefficient) {
  auto t = kGood;
  t.designs[1].branches[1].sections[0].c = -0.40001f;  // a one-ulp-scale edit without re-checksumming
  EXPECT_EQ(rt::validate(t), rt::TableStatus::bad_checksum);
  t = kGood;
  t.designs[0].out_min = -5.0001f;
  EXPECT_EQ(rt::validate(t), rt::TableStatus::bad_checksum);
}

TEST(TableValidation, Q31RangesAreChecked) {
  auto t = rt::test::table_of<rt::Q31, 1>(1e-4f, 1.0f, 1.0f);
  t.designs[0].n_branches = 1;
  t.designs[0].out_min = -1000;
  t.designs[0].out_max = 1000;
  t.designs[0].branches[0].kind = rt::BranchKind::integral;
  t.designs[0].branches[0].gain = {1 << 30, -1};
  t.checksum = rt::content_checksum(t);
  EXPECT_EQ(rt::validate(t), rt::TableStatus::ok);
  t.designs[0].branches[0].gain = {1 << 30, 0};  // |gain| >= 1/2 could overflow the Q62 integrator
  t.checksum = rt::content_checksum(t);
  EXPECT_EQ(rt::validate(t), rt::TableStatus::bad_gain);
  t.designs[0].branches[0].gain = {1 << 30, -1};
  t.designs[0].branches[0].n_sections = 1;
  t.designs[0].branches[0].sections[0] = {0, 3, 0, 0};  // dp = 0
  t.checksum = rt::content_checksum(t);
  EXPECT_EQ(rt::validate(t), rt::TableStatus::bad_section);
  // |c| < 2^15 (c_exp <= 15): the runtime forms c v in Q47 with int64 headroom for exactly that.
  t.designs[0].branches[0].sections[0] = {1 << 30, 3, 1 << 30, 15};
  t.checksum = rt::content_checksum(t);
  EXPECT_EQ(rt::validate(t), rt::TableStatus::ok);
  t.designs[0].branches[0].sections[0] = {1 << 30, 3, 1 << 30, 16};
  t.checksum = rt::content_checksum(t);
  EXPECT_EQ(rt::validate(t), rt::TableStatus::bad_section);
}
