#pragma once
// The laws of a set of designs, for either numeric, in the shape ControlApp takes them: with the
// derivative on the error each design's whole C(s); on the measurement the law without its
// derivative and the derivative alone (common/runtime/derivative_split.hpp). Float32 designs run
// runtime::Controller<Float32> as they are; Q31 designs run Controller<Q31> behind Q31Law.
// Every host that runs the application from a coefficient file at run time (fopid-ctrl, the
// harness's in-process reference) builds its laws here. No heap: storage for kMaxDesigns.
#include <cstdint>
#include <optional>

#include "common/runtime/controller.hpp"
#include "common/runtime/derivative_split.hpp"
#include "common/runtime/table.hpp"
#include "firmware/app/app_config.hpp"
#include "firmware/app/control_app.hpp"
#include "firmware/app/q31_law.hpp"

namespace fopid::fw {

namespace detail {
// One runtime controller as the application calls it: itself for the float realisations; for
// Q31 behind a Q31Law that refers to it (a slot never moves once constructed).
template <class R>
struct LawSlot {
  using Law = runtime::Controller<R>;
  LawSlot(const runtime::Design<R>& d, float, float) : law(d) {}
  Law law;
};
template <>
struct LawSlot<runtime::Q31> {
  using Law = Q31Law<runtime::Controller<runtime::Q31>>;
  LawSlot(const runtime::Design<runtime::Q31>& d, float error_full_scale, float command_full_scale)
      : inner(d), law(inner, error_full_scale, command_full_scale) {}
  LawSlot(const LawSlot&) = delete;
  LawSlot& operator=(const LawSlot&) = delete;
  runtime::Controller<runtime::Q31> inner;
  Law law;
};
}  // namespace detail

template <class R>
class LawSet {
 public:
  using Law = typename detail::LawSlot<R>::Law;

  // designs[0..count): the table's designs (count in 1..kMaxDesigns); the full scales are the
  // table's (only Q31 uses them). The designs are copied: the set does not refer to the caller's.
  LawSet(const runtime::Design<R>* designs, std::uint8_t count, DerivativeOn on, float error_full_scale,
         float command_full_scale)
      : count_(count > kMaxDesigns ? kMaxDesigns : count) {
    const bool split = on == DerivativeOn::measurement;
    for (std::uint8_t i = 0; i < count_; ++i) {
      law_designs_[i] = split ? runtime::without_derivative(designs[i]) : designs[i];
      laws_[i].emplace(law_designs_[i], error_full_scale, command_full_scale);
      items_[i].law = &laws_[i]->law;
      if (split) {
        derivative_designs_[i] = runtime::derivative_only(designs[i]);
        derivatives_[i].emplace(derivative_designs_[i], error_full_scale, command_full_scale);
        items_[i].derivative = &derivatives_[i]->law;
      }
    }
  }
  LawSet(const LawSet&) = delete;
  LawSet& operator=(const LawSet&) = delete;

  const Design<Law>* designs() const { return items_; }
  std::uint8_t count() const { return count_; }

 private:
  std::uint8_t count_;
  runtime::Design<R> law_designs_[kMaxDesigns]{};
  runtime::Design<R> derivative_designs_[kMaxDesigns]{};
  std::optional<detail::LawSlot<R>> laws_[kMaxDesigns];
  std::optional<detail::LawSlot<R>> derivatives_[kMaxDesigns];
  Design<Law> items_[kMaxDesigns]{};
};

}  // namespace fopid::fw
