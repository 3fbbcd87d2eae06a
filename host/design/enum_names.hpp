#pragma once
// The names an enumeration has in files and on command lines, as one table per enumeration: the
// name of a value and the value of a name come from the same list, so they cannot disagree.
#include <array>
#include <cstddef>
#include <string>
#include <utility>

#include "host/design/input_error.hpp"

namespace fopid::design {

template <class E, std::size_t N>
struct EnumNames {
  std::array<std::pair<E, const char*>, N> names;

  const char* name(E value) const {
    for (const auto& [v, n] : names) {
      if (v == value) return n;
    }
    return "?";
  }
  // Throws InputError with field `field` for a name not in the table, listing the known ones.
  E parse(const std::string& text, const std::string& field) const {
    std::string known;
    for (const auto& [v, n] : names) {
      if (text == n) return v;
      known += (known.empty() ? "" : ", ") + std::string(n);
    }
    throw InputError(field, "unknown `" + field + "` '" + text + "' (expected " + known + ")");
  }
};

}  // namespace fopid::design
