#pragma once
// For callers that report failures as text (false and a message) rather than by exception: runs
// `f` and turns an `Error` it throws into its message.
#include <string>
#include <utility>

namespace fopid::hosted {

template <class Error, class F>
bool as_error_text(std::string& error, F&& f) {
  try {
    std::forward<F>(f)();
    return true;
  } catch (const Error& e) {
    error = e.what();
    return false;
  }
}

}  // namespace fopid::hosted
