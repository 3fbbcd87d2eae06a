// The command line's one table from library fields to its flags: an error's field and the fields
// its message names come out as the flags a user types.
#include "host/cli/field_flags.hpp"

#include <gtest/gtest.h>

namespace {

using fopid::cli::flag_of;
using fopid::cli::in_flag_terms;
using fopid::hosted::InputError;

TEST(FieldFlags, FieldsNamedInTheMessageBecomeFlags) {
  EXPECT_EQ(in_flag_terms(InputError("population", "`population` must be >= 4 (got 3)")), "--pop must be >= 4 (got 3)");
  EXPECT_EQ(in_flag_terms(InputError("gamultiobj.elite_count",
                                     "`gamultiobj.elite_count` (30) must be smaller than `population` (20)")),
            "--elite (30) must be smaller than --pop (20)");
  EXPECT_EQ(in_flag_terms(InputError("constraints.max_noise_gain", "`constraints.max_noise_gain` needs `discrete`")),
            "--max-noise-gain needs --approx discrete");
}

TEST(FieldFlags, AMessageThatDoesNotNameItsFlagIsPrefixedWithIt) {
  EXPECT_EQ(in_flag_terms(InputError("bounds", "kd bounds are reversed (5 > 1)")), "--bounds: kd bounds are reversed (5 > 1)");
  EXPECT_EQ(in_flag_terms(InputError("ts_s", "sample time is zero")), "--ts: sample time is zero");
}

TEST(FieldFlags, FieldsWithoutAFlagStayAsTheyAre) {
  EXPECT_EQ(flag_of("plant.exciter.tau_s"), "");
  EXPECT_EQ(in_flag_terms(InputError("plant.exciter.tau_s", "`plant.exciter.tau_s` must be > 0")),
            "plant.exciter.tau_s must be > 0");
  EXPECT_EQ(in_flag_terms(InputError("a file that cannot be read")), "a file that cannot be read");
  EXPECT_EQ(in_flag_terms(InputError("name", "an unpaired ` quote")), "--name: an unpaired ` quote");
}

TEST(FieldFlags, EveryTunedOptionHasItsFlag) {
  for (const auto& [field, flag] : std::initializer_list<std::pair<const char*, const char*>>{
           {"population", "--pop"}, {"generations", "--gen"}, {"gamultiobj.crossover_fraction", "--cr"},
           {"rng", "--rng"}, {"threads", "--threads"}, {"bounds", "--bounds"}, {"ts_s", "--ts"},
           {"delay_samples", "--delay"}, {"band", "--band"}, {"order", "--order"}, {"archive_size", "--archive"},
           {"objectives", "--objectives"}, {"restart_operators", "--operators"},
           {"refinement.extension_share", "--refine-extend"}, {"refinement.relative_share", "--refine-relative"},
           {"refinement.ends_share", "--refine-ends"}, {"refinement.gap_share", "--refine-gaps"},
           {"refinement.repair_share", "--refine-repair"}, {"refinement.bisect_share", "--refine-bisect"}, {"log_share", "--log-init"},
           {"refinement.bisect_steps", "--refine-bisect-steps"},
           {"refinement.repair_edge_steps", "--refine-repair-edge"}}) {
    EXPECT_EQ(flag_of(field), flag) << field;
  }
}

}  // namespace
