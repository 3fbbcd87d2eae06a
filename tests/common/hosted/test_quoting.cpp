// Quoting for the shell and for gnuplot: what /bin/sh reads back is the text that was quoted,
// quotes and all, and gnuplot's form doubles a quote.
#include "common/hosted/quoting.hpp"

#include <gtest/gtest.h>

#include <cstdio>
#include <string>

namespace {

using fopid::hosted::gnuplot_quoted;
using fopid::hosted::shell_quoted;

// What `printf %s ARG` prints when the shell is given the quoted ARG.
std::string through_the_shell(const std::string& text) {
  const std::string cmd = "printf %s " + shell_quoted(text);
  std::FILE* p = ::popen(cmd.c_str(), "r");
  if (p == nullptr) return "<popen failed>";
  std::string out;
  char buf[256];
  while (const std::size_t n = std::fread(buf, 1, sizeof buf, p)) out.append(buf, n);
  ::pclose(p);
  return out;
}

TEST(Quoting, TheShellReadsBackWhatWasQuoted) {
  for (const std::string text : {"plain", "it's", "a b  c", "$HOME `x` \"y\" \\z", "''", "semi;colon|pipe&"}) {
    EXPECT_EQ(through_the_shell(text), text);
  }
}

TEST(Quoting, GnuplotDoublesAQuote) {
  EXPECT_EQ(gnuplot_quoted("B1 step"), "'B1 step'");
  EXPECT_EQ(gnuplot_quoted("it's"), "'it''s'");
  EXPECT_EQ(shell_quoted("it's"), "'it'\\''s'");
}

}  // namespace
