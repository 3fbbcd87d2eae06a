#pragma once
// The one table from the libraries' field names to fopid-tune's flags. The libraries report the
// field that is wrong (hosted::InputError::field) and name fields in their messages between
// backquotes; the command line speaks in its flags.
#include <string>

#include "common/hosted/input_error.hpp"

namespace fopid::cli {

// The flag that sets `field`, or "" when no flag does.
std::string flag_of(const std::string& field);

// The error's message with every `field` replaced by its flag (or by the bare field name when no
// flag sets it), prefixed by "FLAG: " when the message does not already name the error's flag.
std::string in_flag_terms(const hosted::InputError& error);

}  // namespace fopid::cli
