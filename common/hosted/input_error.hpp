#pragma once
// The error for bad input in every hosted library: it carries the field that is wrong (a dotted
// path such as "plant.exciter.tau_s" or "ts_s") so that a command line can map it to its own flag
// names, and a message that already names it for callers that just print. A message names other
// fields it speaks of between backquotes (`population`), so that a command line can put its flag
// names in their place (host/cli/field_flags.hpp); a caller that just prints shows them as they are.
// An invalid_argument: what was passed in is wrong, not the machine.
#include <stdexcept>
#include <string>
#include <utility>

namespace fopid::hosted {

class InputError : public std::invalid_argument {
 public:
  explicit InputError(const std::string& what) : std::invalid_argument(what) {}
  InputError(std::string field, const std::string& what) : std::invalid_argument(what), field_(std::move(field)) {}
  // Empty when the input as a whole is wrong (an unreadable file, invalid JSON).
  const std::string& field() const { return field_; }

 private:
  std::string field_;
};

}  // namespace fopid::hosted
