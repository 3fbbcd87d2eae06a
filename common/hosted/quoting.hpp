#pragma once
// Quoting for the two languages the host programs write text in: a POSIX shell command line
// (std::system, sandbox scripts) and a gnuplot script. They differ: the shell cannot escape a
// quote inside single quotes (it closes, escapes and reopens), gnuplot doubles it.
#include <string>

namespace fopid::hosted {

inline std::string shell_quoted(const std::string& s) {
  std::string q = "'";
  for (char ch : s) q += ch == '\'' ? std::string("'\\''") : std::string(1, ch);
  return q + "'";
}

inline std::string gnuplot_quoted(const std::string& s) {
  std::string q = "'";
  for (char ch : s) q += ch == '\'' ? std::string("''") : std::string(1, ch);
  return q + "'";
}

}  // namespace fopid::hosted
