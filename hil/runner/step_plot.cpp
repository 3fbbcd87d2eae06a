#include "hil/runner/step_plot.hpp"

#include <fmt/format.h>

#include <cstdlib>

#include "common/hosted/atomic_file.hpp"
#include "common/hosted/error_text.hpp"
#include "common/hosted/quoting.hpp"
#include "hil/runner/run_report.hpp"

namespace fopid::hil {

namespace {

bool run_gnuplot(const std::string& script_path, const std::string& png, std::string& error) {
  const std::string cmd = "gnuplot " + hosted::shell_quoted(script_path) + " 2>" + hosted::shell_quoted(script_path + ".err");
  if (std::system(cmd.c_str()) != 0) {
    error = "gnuplot failed on " + script_path + " (see " + script_path + ".err; is gnuplot-nox installed?)";
    return false;
  }
  (void)png;
  return true;
}

bool publish(const std::string& tmp, const std::string& target, std::string& error) {
  return hosted::as_error_text<hosted::FileError>(error, [&] { hosted::publish(tmp, target); });
}

}  // namespace

bool plot_trace(const std::string& dir, const std::string& title, std::string& error) {
  const std::string csv = dir + "/trace.csv";
  const std::string png = dir + "/step.png";
  // noenhanced: titles and labels are printed as written ("demo_step", not demo with a subscript).
  const std::string script = fmt::format(
      "set terminal pngcairo noenhanced size 1000,700 font ',10'\n"
      "set output {png}\n"
      "set datafile separator ','\n"
      "set key autotitle columnhead\n"
      "set multiplot layout 2,1 title {title}\n"
      "set grid\n"
      "set ylabel 'voltage (pu)'\n"
      "plot {csv} using 1:2 with lines lw 1.5 title 'set-point', '' using 1:3 with lines lw 1.5 title 'terminal voltage', "
      "'' using 1:4 with lines lw 0.5 title 'measurement sent'\n"
      "set ylabel 'field command (pu)'\n"
      "set xlabel 'time (s)'\n"
      "plot {csv} using 1:5 with lines lw 1.2 title 'controller command', '' using 1:6 with lines lw 0.8 title 'applied (after limits)'\n"
      "unset multiplot\n",
      fmt::arg("png", hosted::gnuplot_quoted(png + ".tmp")), fmt::arg("title", hosted::gnuplot_quoted(title)), fmt::arg("csv", hosted::gnuplot_quoted(csv)));
  const std::string path = dir + "/step.gp";
  if (!hosted::write_file_atomically(path, script, error)) return false;
  if (!run_gnuplot(path, png, error)) return false;
  return publish(png + ".tmp", png, error);
}

bool plot_overlay(const std::vector<CurveFile>& curves, const std::string& png_path, const std::string& title,
                  std::string& error) {
  std::string plots;
  for (const auto& c : curves) {
    if (!plots.empty()) plots += ", ";
    plots += fmt::format("{} using 1:3 with lines lw 1.2 title {}", hosted::gnuplot_quoted(c.csv), hosted::gnuplot_quoted(c.label));
  }
  if (!curves.empty()) plots += fmt::format(", {} using 1:2 with lines dt 2 lc 'black' title 'set-point'", hosted::gnuplot_quoted(curves.front().csv));
  const std::string script = fmt::format(
      "set terminal pngcairo noenhanced size 1000,600 font ',10'\n"
      "set output {png}\n"
      "set datafile separator ','\n"
      "set grid\n"
      "set title {title}\n"
      "set xlabel 'time (s)'\n"
      "set ylabel 'terminal voltage (pu)'\n"
      "plot {plots}\n",
      fmt::arg("png", hosted::gnuplot_quoted(png_path + ".tmp")), fmt::arg("title", hosted::gnuplot_quoted(title)), fmt::arg("plots", plots));
  const std::string path = png_path + ".gp";
  if (!hosted::write_file_atomically(path, script, error)) return false;
  if (!run_gnuplot(path, png_path, error)) return false;
  return publish(png_path + ".tmp", png_path, error);
}

}  // namespace fopid::hil
