#include "host/tune/study.hpp"

#include <fmt/format.h>

#include "common/hosted/input_error.hpp"
#include "host/optim/statistics.hpp"
#include "host/tune/run_budget.hpp"
#include "host/tune/tune_run.hpp"

namespace fopid::tune {

std::string arm_label(const StudyArm& arm) { return fmt::format("{} Cr={}", arm.rng, arm.cr); }

StudyResult run_study(const TuneConfig& base, const std::vector<std::string>& rngs,
                      const std::vector<double>& crs, std::size_t seeds,
                      const StudyProgressFn& progress) {
  if (seeds < 2) throw hosted::InputError("seeds", "`seeds` must be >= 2 (a rank test needs samples)");
  check_run_budget(base, static_cast<double>(rngs.size() * crs.size()) * static_cast<double>(seeds));
  StudyResult result;
  result.seeds = seeds;
  const std::size_t total = rngs.size() * crs.size() * seeds;
  std::size_t done = 0;
  for (const double cr : crs) {
    for (const auto& rng : rngs) {
      StudyArm arm{rng, cr, {}, {}};
      for (std::size_t s = 1; s <= seeds; ++s) {
        TuneConfig c = base;
        c.rng = rng;
        c.seed = s;
        c.nsga2.gamultiobj.crossover_fraction = cr;
        c.archive_size = 0;  // the study compares final populations (its hypervolume convention)
        const TuneResult r = run_tune(c);
        arm.hypervolume.push_back(r.hypervolume_per_generation.back());
        arm.wall_time_s.push_back(r.wall_time_s);
        if (progress) progress(++done, total);
      }
      result.arms.push_back(std::move(arm));
    }
  }
  return result;
}

std::string study_csv(const StudyResult& r) {
  std::string s = "arm,rng,cr,seed,hypervolume\n";
  for (std::size_t a = 0; a < r.arms.size(); ++a) {
    for (std::size_t k = 0; k < r.arms[a].hypervolume.size(); ++k) {
      s += fmt::format("{},{},{},{},{}\n", a, r.arms[a].rng, r.arms[a].cr, k + 1,
                       r.arms[a].hypervolume[k]);
    }
  }
  return s;
}

nlohmann::json study_json(const TuneConfig& base, const StudyResult& r) {
  using nlohmann::json;
  json arms = json::array();
  for (const auto& a : r.arms) {
    const double q1 = optim::quantile(a.hypervolume, 0.25);
    const double q3 = optim::quantile(a.hypervolume, 0.75);
    double wall = 0.0;
    for (double w : a.wall_time_s) wall += w;
    arms.push_back({{"label", arm_label(a)},
                    {"rng", a.rng},
                    {"cr", a.cr},
                    {"runs", a.hypervolume.size()},
                    {"median", optim::quantile(a.hypervolume, 0.5)},
                    {"q1", q1},
                    {"q3", q3},
                    {"iqr", q3 - q1},
                    {"min", optim::quantile(a.hypervolume, 0.0)},
                    {"max", optim::quantile(a.hypervolume, 1.0)},
                    {"total_wall_time_s", wall}});
  }
  json tests = json::array();
  for (std::size_t i = 0; i < r.arms.size(); ++i) {
    for (std::size_t j = i + 1; j < r.arms.size(); ++j) {
      const auto mw = optim::mann_whitney_u(r.arms[i].hypervolume, r.arms[j].hypervolume);
      tests.push_back({{"a", arm_label(r.arms[i])},
                       {"b", arm_label(r.arms[j])},
                       {"u_a", mw.u1},
                       {"u_b", mw.u2},
                       {"z", mw.z},
                       {"p_two_sided", mw.p_two_sided}});
    }
  }
  return json{{"tool", "fopid-tune study"},
              {"controller", controller_name(base.controller)},
              {"operators", optim::operator_set_name(base.nsga2.operators)},
              {"pop", base.nsga2.population},
              {"gen", base.nsga2.generations},
              {"seeds", r.seeds},
              {"approx", base.discrete ? "discrete" : design::to_string(base.eval.approx.method)},
              {"profile", hosted::to_json(base.profile)},
              {"hypervolume_convention",
               "final feasible first front in the (wgc_rad_s, pm_deg) plane, both maximised, "
               "reference (0, 0)"},
              {"test", "Mann-Whitney U, two-sided, normal approximation with tie correction, "
                       "no continuity correction"},
              {"arms", arms},
              {"pairwise", tests}};
}

std::string study_box_data(const StudyResult& r) {
  std::string s;
  for (std::size_t a = 0; a < r.arms.size(); ++a) {
    if (a > 0) s += "\n\n";  // gnuplot data blocks, addressed by `index`
    s += fmt::format("# {}\n", arm_label(r.arms[a]));
    for (double hv : r.arms[a].hypervolume) s += fmt::format("{}\n", hv);
  }
  return s;
}

std::string study_box_script(const StudyResult& r, const std::string& data_file,
                             const std::string& png_file) {
  std::string tics;
  for (std::size_t a = 0; a < r.arms.size(); ++a) {
    tics += fmt::format("{}\"{}\" {}", a ? ", " : "", arm_label(r.arms[a]), a + 1);
  }
  std::string s;
  s += "set terminal pngcairo size 1000,600 enhanced font 'DejaVu Sans,11'\n";
  s += "if (!exists(\"outfile\")) outfile = '" + png_file + "'\n";
  s += "set output outfile\n";
  s += "set style data boxplot\nset style boxplot outliers pointtype 7\n";
  s += "set style fill solid 0.3 border -1\nset boxwidth 0.5\nset grid ytics\nunset key\n";
  s += fmt::format("set xtics ({}) rotate by -30\n", tics);
  s += fmt::format("set xrange [0.3:{}]\n", static_cast<double>(r.arms.size()) + 0.7);
  s += "set ylabel 'hypervolume (rad/s deg)'\n";
  s += fmt::format("set title 'Final hypervolume over {} seeds per arm'\n", r.seeds);
  s += fmt::format("plot for [i=0:{}] '{}' index i using (i+1):1\n", r.arms.size() - 1, data_file);
  return s;
}

}  // namespace fopid::tune
