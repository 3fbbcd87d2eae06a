#pragma once
// The one error type for bad user input anywhere in the design library (plant files, gains,
// approximation options): the hosted floor's, so that the CLI maps every library's input errors to
// exit code 2 the same way. Every throw site names the offending field or value.
#include "common/hosted/input_error.hpp"

namespace fopid::design {

using InputError = hosted::InputError;

}  // namespace fopid::design
