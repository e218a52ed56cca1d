// `pab analyze` and its subcommand `uncertainty` (lip and landing: their own
// files). `pab analyze uncertainty`: the paper's uncertainty analysis of the LIP
// planner (Sec. IV-B, Eq. 19-30, Fig. 5) for any parameters. Prints the step
// map's eigenvalues and, per error setting, a, b, c, the Eq. 30 radius and
// whether the ball fits in the feasible set; writes uncertainty.json, run.json
// and Fig. 5 (data, gnuplot script, PNGs) into a new run directory.
#include <algorithm>
#include <chrono>
#include <cmath>
#include <complex>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <memory>
#include <nlohmann/json.hpp>
#include <optional>
#include <sstream>
#include <string>
#include <tuple>
#include <vector>

#include "analyze_subcommands.hpp"
#include "analyze_uncertainty_figures.hpp"
#include "command_registry.hpp"
#include "common/input_error.hpp"
#include "experiment.hpp"
#include "experiment_loader.hpp"
#include "planner/uncertainty.hpp"
#include "run_directory.hpp"

namespace {

using pab::InputError;
using pab::cli::number;
using pab::cli::require;
namespace planner = pab::planner;

struct UncertaintyOptions {
  std::string axis = "y";  // the paper's Fig. 5 / Fig. 7 axis (planner/uncertainty.hpp)
  // Paper Sec. IV-B: before (0.03 / 0.045) and after (0.002 / 0.015) MoCap and swing adjustment.
  std::vector<double> delta{planner::kPaperErrorsBefore.delta_max,
                            planner::kPaperErrorsAfter.delta_max};
  std::vector<double> eta{planner::kPaperErrorsBefore.eta_max, planner::kPaperErrorsAfter.eta_max};
  planner::UncertaintyParams params;  // Table I / facts-file defaults
  std::optional<double> kappa;        // default: Table I for the axis
  std::optional<std::string> out;
  bool figures = true;
  // Experiments (names or files) whose planner and noise settings drive the
  // analysis instead of the flags: one error setting per experiment.
  std::vector<std::string> experiments;
  // The planner and error flags given on the command line, "--delta", ...
  std::vector<std::string> given;
  bool isGiven(const std::string& flag) const { return std::find(given.begin(), given.end(), flag) != given.end(); }
};

bool sameParams(const planner::UncertaintyParams& a, const planner::UncertaintyParams& b) {
  return a.gravity == b.gravity && a.height == b.height && a.t_prime == b.t_prime &&
         a.kappa == b.kappa && a.step_period == b.step_period && a.step_limit == b.step_limit;
}

// Replaces the flag values by those of the experiments (lateral axis, as the
// experiments' LIP backend reports). All must share one planner: the analysis
// compares error settings on one step map.
UncertaintyOptions fromExperiments(const UncertaintyOptions& flags) {
  if (!flags.given.empty()) {
    std::string named;
    for (const std::string& flag : flags.given) named += (named.empty() ? "" : ", ") + flag;
    throw InputError({"--experiment", 0, 0},
                     "takes the planner and error bounds from the experiments; drop " + named);
  }
  UncertaintyOptions o = flags;
  o.axis = "y";
  o.delta.clear();
  o.eta.clear();
  std::optional<planner::UncertaintyParams> first;
  for (const std::string& name : flags.experiments) {
    const auto resolved = pab::runner::resolveExperiment(name);
    // Only a lip experiment states error bounds (its noise section); a closed
    // loop measures its errors, and its run's summary feeds them to Eq. 30.
    if (resolved.config.backend != "lip")
      throw InputError({name, 0, 0}, "runs backend " + resolved.config.backend +
                                         ", which has no error bounds to analyse (its noise section is unused); "
                                         "its run's summary.json holds Eq. 30 fed with its measured errors "
                                         "(analysis_ball_radius)");
    const planner::UncertaintyParams p = pab::runner::uncertaintyParams(resolved.config);
    if (first && !sameParams(*first, p))
      throw InputError({name, 0, 0}, "planner parameters differ from those of '" +
                                         flags.experiments.front() +
                                         "'; the analysis needs one planner");
    first = p;
    const planner::ErrorBounds e = pab::runner::errorBounds(resolved.config);
    o.delta.push_back(e.delta_max);
    o.eta.push_back(e.eta_max);
  }
  o.params = *first;
  o.kappa = first->kappa;
  return o;
}

// Table I: kappa = (0.12, 0.09) for (x, y).
constexpr double kTableIKappaX = 0.12;
constexpr double kTableIKappaY = 0.09;


// Checks every flag before anything is computed or written.
planner::UncertaintyParams resolve(const UncertaintyOptions& o,
                                   std::vector<planner::ErrorBounds>& settings) {
  require(o.axis == "x" || o.axis == "y", "--axis", "must be x or y (got '" + o.axis + "')");
  for (double d : o.delta)
    require(std::isfinite(d) && d >= 0.0, "--delta",
            "error bounds must be >= 0 (got " + number(d) + ")");
  for (double e : o.eta)
    require(std::isfinite(e) && e >= 0.0, "--eta", "error bounds must be >= 0 m (got " + number(e) + ")");
  // The defaults are the paper's two settings, in pairs: a flag's own values
  // do not pair with the other's defaults.
  const UncertaintyOptions defaults;
  for (const auto& [alone, missing, missing_default] :
       {std::tuple{"--delta", "--eta", &defaults.eta}, std::tuple{"--eta", "--delta", &defaults.delta}}) {
    std::string paper;
    for (double v : *missing_default) paper += (paper.empty() ? "" : ",") + number(v);
    require(!o.isGiven(alone) || o.isGiven(missing), missing,
            std::string("not given, but ") + alone + " is: give one " + missing + " value per " + alone +
                " value (the default " + missing + " " + paper + " goes with the default " + alone + " only)");
  }
  require(o.delta.size() == o.eta.size(), "--eta",
          "needs one value per --delta value (got " + std::to_string(o.delta.size()) +
              " delta, " + std::to_string(o.eta.size()) + " eta)");
  for (std::size_t i = 0; i < o.delta.size(); ++i) settings.push_back({o.delta[i], o.eta[i]});
  planner::UncertaintyParams p = o.params;
  p.kappa = o.kappa.value_or(o.axis == "x" ? kTableIKappaX : kTableIKappaY);
  require(std::isfinite(p.height) && p.height > 0.0, "--height",
          "CoM height must be > 0 m (got " + number(p.height) + ")");
  require(std::isfinite(p.gravity) && p.gravity > 0.0, "--gravity",
          "gravity must be > 0 m/s^2 (got " + number(p.gravity) + ")");
  require(std::isfinite(p.t_prime) && p.t_prime > 0.0, "--t-prime",
          "t' must be > 0 s (got " + number(p.t_prime) + ")");
  require(std::isfinite(p.kappa), "--kappa", "must be finite");
  require(std::isfinite(p.step_period) && p.step_period > 0.0, "--step-period",
          "step period must be > 0 s (got " + number(p.step_period) + ")");
  require(std::isfinite(p.step_limit) && p.step_limit > 0.0, "--step-limit",
          "step limit must be > 0 m (got " + number(p.step_limit) + ")");
  planner::validate(p, {"command line", 0, 0});  // the library's own checks, same ranges
  return p;
}

std::string complexText(const std::complex<double>& z) {
  if (z.imag() == 0.0) return number(z.real());
  return number(z.real()) + (z.imag() < 0 ? " - " : " + ") + number(std::abs(z.imag())) + "i";
}

nlohmann::ordered_json matrixJson(const Eigen::MatrixXd& m) {
  nlohmann::ordered_json rows = nlohmann::ordered_json::array();
  for (Eigen::Index i = 0; i < m.rows(); ++i) {
    nlohmann::ordered_json row = nlohmann::ordered_json::array();
    for (Eigen::Index j = 0; j < m.cols(); ++j) row.push_back(m(i, j));
    rows.push_back(row);
  }
  return rows;
}

std::string canonicalCommandLine(const UncertaintyOptions& o, const planner::UncertaintyParams& p) {
  std::ostringstream cmd;
  cmd << "pab analyze uncertainty --axis " << o.axis;
  for (double d : o.delta) cmd << " --delta " << d;
  for (double e : o.eta) cmd << " --eta " << e;
  cmd << " --t-prime " << p.t_prime << " --kappa " << p.kappa << " --height " << p.height
      << " --gravity " << p.gravity << " --step-period " << p.step_period << " --step-limit "
      << p.step_limit;
  for (const std::string& e : o.experiments) cmd << " --experiment " << e;
  if (o.out) cmd << " --out " << *o.out;
  if (!o.figures) cmd << " --no-figures";
  return cmd.str();
}

void runUncertainty(const UncertaintyOptions& flags) {
  const auto start = std::chrono::system_clock::now();
  const UncertaintyOptions o = flags.experiments.empty() ? flags : fromExperiments(flags);
  std::vector<planner::ErrorBounds> errors;
  const planner::UncertaintyParams p = resolve(o, errors);
  const planner::UncertaintyAnalysis an = planner::analyzeUncertainty(p);

  std::ostringstream eig;
  eig << complexText(an.eigenvalues(0)) << ", " << complexText(an.eigenvalues(1)) << " (|.| "
      << number(std::abs(an.eigenvalues(0))) << ", " << number(std::abs(an.eigenvalues(1)))
      << ")";
  if (!an.stable()) {
    // Eq. 23-30 only hold for a Schur-stable step map: refuse rather than draw.
    throw InputError({"parameters", 0, 0},
                     "unstable planner: step map A_c = A + BK has eigenvalues " + eig.str() +
                         ", spectral radius " + number(an.spectral_radius) +
                         (an.P_positive_definite ? "" : ", P not positive definite") +
                         "; the analysis needs all |eigenvalues| < 1" +
                         (p.step_period >= 2.0 * p.t_prime
                              ? " (the step period must be < 2 t' = " + number(2.0 * p.t_prime) + " s)"
                              : std::string()));
  }

  std::vector<pab::runner::UncertaintySetting> settings;
  for (const planner::ErrorBounds& e : errors) {
    const planner::BallBounds ball = planner::ballBounds(an, e);
    settings.push_back({e, ball, planner::ballInsideFeasibleSet(an, ball)});
  }

  // Everything is computed; only now touch the disk.
  const std::optional<std::filesystem::path> out =
      o.out ? std::optional<std::filesystem::path>(*o.out) : std::nullopt;
  const pab::runner::RunDirectory run =
      pab::runner::RunDirectory::create("results/runs", "uncertainty", 0, start, out);

  nlohmann::ordered_json j;
  j["analysis"] = "uncertainty (paper Sec. IV-B, Eq. 19-30)";
  j["axis"] = o.axis;
  j["parameters"] = {{"gravity_m_s2", p.gravity},   {"height_m", p.height},
                     {"t_prime_s", p.t_prime},      {"kappa", p.kappa},
                     {"step_period_s", p.step_period}, {"step_limit_m", p.step_limit}};
  j["step_map"] = {{"A", matrixJson(an.map.A)},
                   {"B", matrixJson(an.map.B)},
                   {"K", matrixJson(an.map.K)},
                   {"A_c", matrixJson(an.map.A_c)},
                   {"A_cc", matrixJson(an.map.A_cc)}};
  nlohmann::ordered_json ev = nlohmann::ordered_json::array();
  for (int i = 0; i < 2; ++i)
    ev.push_back({{"re", an.eigenvalues(i).real()},
                  {"im", an.eigenvalues(i).imag()},
                  {"abs", std::abs(an.eigenvalues(i))}});
  j["eigenvalues_A_c"] = ev;
  j["spectral_radius"] = an.spectral_radius;
  j["lyapunov"] = {{"equation", "A_cc' P A_cc - P = -I"}, {"P", matrixJson(an.P)}};
  j["feasible_set"] = {{"definition", "|kappa x + coth(omega t')/omega xdot| <= step_limit (Eq. 16)"},
                       {"step_row", matrixJson(an.feasible.step_row)},
                       {"inscribed_radius", an.feasible.inscribedRadius()},
                       {"recursive_inscribed_radius", an.feasible.recursive_inscribed_radius},
                       // the same limit read as the foot-to-foot step (lib/planner/uncertainty.hpp)
                       {"foot_to_foot_step_row", matrixJson(an.feasible.foot_to_foot_row)},
                       {"foot_to_foot_inscribed_radius", an.feasible.foot_to_foot_inscribed_radius}};
  nlohmann::ordered_json sj = nlohmann::ordered_json::array();
  for (const auto& s : settings)
    sj.push_back({{"delta_max", s.errors.delta_max},
                  {"eta_max_m", s.errors.eta_max},
                  {"a", s.ball.a},
                  {"b", s.ball.b},
                  {"c", s.ball.c},
                  {"radius", s.ball.radius},
                  {"inside_feasible_set", s.inside_feasible}});
  j["settings"] = sj;

  pab::runner::FigureOutcome figures;
  if (o.figures) {
    figures = pab::runner::writeUncertaintyFigures(run, an, settings, o.axis[0]);
    nlohmann::ordered_json files = nlohmann::ordered_json::array();
    for (const std::string& f : figures.pngs) files.push_back(f);
    j["figures"] = files;
  }
  run.writeJson("uncertainty.json", j);
  pab::runner::RunRecord record;
  record.experiment = "analyze uncertainty";
  // With --experiment the parameters come from the experiments: what was typed
  // runs again; with flags, every resolved parameter written out does.
  record.command_line = flags.experiments.empty() ? canonicalCommandLine(o, p) : pab::cli::invocation();
  record.start = start;
  record.end = std::chrono::system_clock::now();
  record.status = pab::runner::RunStatus::completed;
  run.writeRecord(record);

  std::printf("uncertainty analysis, %s axis: h %g m, g %g m/s^2, t' %g s, kappa %g, T %g s, "
              "step limit %g m\n",
              o.axis.c_str(), p.height, p.gravity, p.t_prime, p.kappa, p.step_period,
              p.step_limit);
  std::printf("step map A_c = A + BK eigenvalues: %s (paper: magnitude 0.8)\n", eig.str().c_str());
  std::printf("P (A_cc' P A_cc - P = -I): [[%.6g, %.6g], [%.6g, %.6g]]\n", an.P(0, 0), an.P(0, 1),
              an.P(1, 0), an.P(1, 1));
  std::printf("feasible set |%g x + %.6g xdot| <= %g m: largest ball inside r = %.6g\n",
              an.feasible.step_row(0), an.feasible.step_row(1), p.step_limit,
              an.feasible.recursive_inscribed_radius);
  std::printf("(read as the foot-to-foot step instead, |%.6g x + %.6g xdot| <= %g m: r = %.6g; PAB judges\n"
              " on the reach above, the reading under which the paper's Fig. 5(b) holds: lib/planner/uncertainty.hpp)\n",
              an.feasible.foot_to_foot_row(0), an.feasible.foot_to_foot_row(1), p.step_limit,
              an.feasible.foot_to_foot_inscribed_radius);
  std::printf("%10s %10s %10s %10s %10s %10s  %s\n", "delta_M", "eta_M [m]", "a", "b", "c",
              "radius", "ball inside feasible set");
  for (const auto& s : settings)
    std::printf("%10.4g %10.4g %10.4g %10.4g %10.4g %10.4g  %s\n", s.errors.delta_max,
                s.errors.eta_max, s.ball.a, s.ball.b, s.ball.c, s.ball.radius,
                s.inside_feasible ? "yes" : "no");
  std::printf("wrote %s\n", run.path().string().c_str());
  std::fflush(stdout);
  if (o.figures && !figures.rendered) std::cerr << "pab: warning: " << figures.message << "\n";
}

void addAnalyzeCommand(CLI::App& app) {
  auto* analyze = app.add_subcommand("analyze", "Analyses that need no simulation (of the planner, or of a finished run)");
  analyze->require_subcommand(1);
  auto* cmd = analyze->add_subcommand(
      "uncertainty", "Uncertainty analysis of the LIP planner (paper Sec. IV-B, Fig. 5)");
  auto o = std::make_shared<UncertaintyOptions>();
  cmd->add_option("--axis", o->axis, "planner axis x or y (kappa from Table I)")
      ->capture_default_str();
  cmd->add_option("--delta", o->delta,
                  "observation error bounds delta_M [m, m/s], one per setting (repeat or a,b)")
      ->delimiter(',')
      ->capture_default_str();
  cmd->add_option("--eta", o->eta, "landing error bounds eta_M [m], one per --delta (give both or neither)")
      ->delimiter(',')
      ->capture_default_str();
  cmd->add_option("--t-prime", o->params.t_prime, "velocity-reversal time t' [s] (Table I)")
      ->capture_default_str();
  cmd->add_option_function<double>(
      "--kappa", [o](double k) { o->kappa = k; },
      "bias toward the origin [-] (default Table I: 0.12 for x, 0.09 for y)");
  cmd->add_option("--height", o->params.height, "CoM height h [m] (facts file)")
      ->capture_default_str();
  cmd->add_option("--gravity", o->params.gravity, "gravity [m/s^2]")->capture_default_str();
  cmd->add_option("--step-period", o->params.step_period,
                  "time between foot switches T [s] (swing duration, facts file)")
      ->capture_default_str();
  cmd->add_option("--step-limit", o->params.step_limit, "step size limit [m] (paper: 0.4)")
      ->capture_default_str();
  cmd->add_option_function<std::string>(
      "--out", [o](const std::string& d) { o->out = d; },
      "run directory to create (default results/runs/uncertainty-<UTC>-s0; never overwritten)");
  cmd->add_flag_callback("--no-figures", [o] { o->figures = false; },
                         "skip the data files, gnuplot script and PNGs");
  cmd->add_option("--experiment", o->experiments,
                  "take planner and error bounds from experiments (names or files, e.g. "
                  "lip-case1 lip-case2): one error setting each, lateral axis");
  cmd->callback([o, cmd] {
    for (const char* flag : {"--axis", "--delta", "--eta", "--t-prime", "--kappa", "--height", "--gravity",
                             "--step-period", "--step-limit"})
      if (cmd->count(flag) > 0) o->given.emplace_back(flag);
    runUncertainty(*o);
  });
  pab::cli::addAnalyzeLipCommand(*analyze);
  pab::cli::addAnalyzeLandingCommand(*analyze);
}

pab::cli::CommandRegistration analyze_registration{"analyze", 40, &addAnalyzeCommand};

}  // namespace
