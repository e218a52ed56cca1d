#include "analyze_uncertainty_figures.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <sstream>

#include "planner/lip_planner.hpp"

namespace pab::runner {

namespace {

// Three switching states for Fig. 5(a) [m, m/s]: at rest off the origin, and
// moving away from / toward it; their planned steps are inside the 0.4 m limit
// for Table I.
const Eigen::Vector2d kPhaseStarts[] = {{0.30, 0.0}, {-0.20, 0.40}, {0.05, -0.50}};
constexpr int kPhaseSteps = 8;             // paper Fig. 5(a)
constexpr int kSamplesPerStep = 40;        // smooth enough at 900 px
constexpr int kCirclePoints = 361;         // one per degree, closed

// Line colours: the paper's orange for the first (large-error) setting and
// blue for the second, then a fixed colour-blind-safe sequence.
const char* const kSettingColours[] = {"#e66100", "#1a3fb0", "#2e8b57", "#b22222", "#7b3294"};
const char* const kTrajectoryColours[] = {"#1a3fb0", "#e66100", "#2e8b57"};

std::string shellQuote(const std::string& s) {
  std::string out = "'";
  for (char c : s) out += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return out + "'";
}

std::string fmt(double value, int digits = 3) {
  char buffer[64];
  std::snprintf(buffer, sizeof buffer, "%.*f", digits, value);
  return buffer;
}

void appendCircle(std::ostringstream& out, double r) {
  for (int i = 0; i < kCirclePoints; ++i) {
    const double angle = 2.0 * M_PI * i / (kCirclePoints - 1);
    out << r * std::cos(angle) << ' ' << r * std::sin(angle) << '\n';
  }
}

}  // namespace

PhaseTrajectory phaseTrajectory(const planner::UncertaintyAnalysis& analysis,
                                const Eigen::Vector2d& start, int steps, int samples_per_step) {
  const double omega = std::sqrt(analysis.params.gravity / analysis.params.height);
  const double T = analysis.params.step_period;
  PhaseTrajectory traj;
  traj.start = start;
  Eigen::Vector2d x = start;
  traj.switches.push_back(x);
  for (int k = 0; k < steps; ++k) {
    const double foot = analysis.map.K.dot(x);  // Eq. 16, target at the origin
    const planner::LipState s0{{x(0), 0.0}, {x(1), 0.0}};
    for (int i = 0; i <= samples_per_step; ++i) {
      const planner::LipState s =
          planner::propagateLip(s0, {foot, 0.0}, omega, T * i / samples_per_step);
      traj.flow.emplace_back(s.position.x(), s.velocity.x());
    }
    x = traj.flow.back();
    traj.switches.push_back(x);
  }
  return traj;
}

FigureOutcome writeUncertaintyFigures(const RunDirectory& run,
                                      const planner::UncertaintyAnalysis& analysis,
                                      const std::vector<UncertaintySetting>& settings,
                                      char axis) {
  const std::filesystem::path dir = run.figures();
  const std::string ax(1, axis);
  const planner::UncertaintyParams& p = analysis.params;

  // Fig. 5(a): flow in index blocks (two blank lines apart), switches likewise.
  std::ostringstream flow, switches;
  flow << "# Fig. 5(a): continuous LIP flow between foot switches, one block per start\n"
       << "# position [m]  velocity [m/s]\n";
  switches << "# Fig. 5(a): CoM state at each foot switch, one block per start\n"
           << "# position [m]  velocity [m/s]\n";
  std::vector<PhaseTrajectory> trajectories;
  for (const Eigen::Vector2d& start : kPhaseStarts) {
    trajectories.push_back(phaseTrajectory(analysis, start, kPhaseSteps, kSamplesPerStep));
    for (std::size_t i = 0; i < trajectories.back().flow.size(); ++i) {
      const Eigen::Vector2d& s = trajectories.back().flow[i];
      flow << s(0) << ' ' << s(1) << '\n';
    }
    for (const Eigen::Vector2d& s : trajectories.back().switches)
      switches << s(0) << ' ' << s(1) << '\n';
    flow << "\n\n";
    switches << "\n\n";
  }
  Eigen::Vector2d phase_extent = Eigen::Vector2d::Zero();
  for (const PhaseTrajectory& t : trajectories)
    for (const Eigen::Vector2d& s : t.flow) phase_extent = phase_extent.cwiseMax(s.cwiseAbs());
  phase_extent *= 1.1;
  run.writeAtomic("figures/phase_flow.dat", flow.str());
  run.writeAtomic("figures/phase_switches.dat", switches.str());

  // Fig. 5(b): the window holds every ball and the feasible strip's waist.
  double extent = analysis.feasible.inscribedRadius();
  for (const UncertaintySetting& s : settings) extent = std::max(extent, s.ball.radius);
  extent *= 1.15;
  const double k = analysis.feasible.step_row(0), s1 = analysis.feasible.step_row(1);
  const double L = analysis.feasible.step_limit;
  std::ostringstream strip;
  strip << "# Fig. 5(b): feasible states |kappa x + coth(w t')/w xdot| <= L (Eq. 16)\n"
        << "# position [m]  velocity lower [m/s]  velocity upper [m/s]\n";
  for (int i = 0; i <= 200; ++i) {
    const double x = -extent + 2.0 * extent * i / 200;
    strip << x << ' ' << (-L - k * x) / s1 << ' ' << (L - k * x) / s1 << '\n';
  }
  run.writeAtomic("figures/feasible_region.dat", strip.str());
  std::ostringstream balls;
  balls << "# Fig. 5(b): Eq. 30 balls, one block per error setting, then the largest\n"
        << "# ball inside the feasible set. position [m]  velocity [m/s]\n";
  for (const UncertaintySetting& s : settings) {
    balls << "# delta_M " << s.errors.delta_max << " eta_M " << s.errors.eta_max
          << " radius " << s.ball.radius << '\n';
    appendCircle(balls, s.ball.radius);
    balls << "\n\n";
  }
  balls << "# largest ball in the feasible set, radius "
        << analysis.feasible.recursive_inscribed_radius << '\n';
  appendCircle(balls, analysis.feasible.recursive_inscribed_radius);
  run.writeAtomic("figures/balls.dat", balls.str());

  // The step map's eigenvalue magnitude is in the title: the paper tuned it
  // to 0.8, Table I's t' and kappa at this T give what the title says.
  const std::string params_line = "h " + fmt(p.height, 2) + " m, t' " + fmt(p.t_prime, 2) +
                                  " s, {/Symbol k} " + fmt(p.kappa, 2) + ", T " +
                                  fmt(p.step_period, 2) + " s: |{/Symbol l}| " +
                                  fmt(analysis.spectral_radius, 2) + " (paper: 0.8)";
  std::ostringstream gp;
  gp << "# Fig. 5 of Kim et al. 2018, regenerated by `pab analyze uncertainty`.\n"
     << "# Run from this directory: gnuplot fig5.gp\n"
     << "set terminal pngcairo size 1000,800 enhanced font 'Sans,13' linewidth 1.5\n"
     << "set grid lc rgb '#d0d0d0'\nset xzeroaxis lt -1 lc rgb '#808080'\n"
     << "set yzeroaxis lt -1 lc rgb '#808080'\n\n"
     << "set output 'fig5a_phase.png'\n"
     << "set title \"Fig. 5(a): phase trajectories of " << kPhaseSteps << " steps\\n" << ax
     << " axis; " << params_line << "\"\n"
     << "set xlabel 'CoM position " << ax << " [m]'\nset ylabel 'CoM velocity d" << ax
     << "/dt [m/s]'\n"
     << "set xrange [" << -phase_extent(0) << ':' << phase_extent(0) << "]\n"
     << "set yrange [" << -phase_extent(1) << ':' << phase_extent(1) << "]\n"
     << "set key at graph 0.02, graph 0.02 left bottom Left reverse box opaque\n"
     << "plot ";
  for (std::size_t i = 0; i < trajectories.size(); ++i) {
    const Eigen::Vector2d& s = trajectories[i].start;
    gp << (i ? ", \\\n     " : "") << "'phase_flow.dat' index " << i
       << " using 1:2 with lines lw 2 lc rgb '" << kTrajectoryColours[i % 3]
       << "' title 'from (" << fmt(s(0), 2) << " m, " << fmt(s(1), 2) << " m/s)'"
       << ", \\\n     'phase_switches.dat' index " << i << " using 1:2 with points pt 7 ps 1.1 lc rgb '"
       << kTrajectoryColours[i % 3] << "' notitle"
       << ", \\\n     'phase_switches.dat' index " << i
       << " every ::0::0 using 1:2 with points pt 6 ps 2.2 lw 2 lc rgb '"
       << kTrajectoryColours[i % 3] << "' notitle";
  }
  gp << ", \\\n     keyentry with points pt 7 ps 1.1 lc rgb 'black' "
        "title 'foot switch'" << ", \\\n     keyentry with points pt 6 ps 2.2 lw 2 lc rgb 'black' "
        "title 'start'"
     << ", \\\n     '+' using (0):(0) every ::0::0 with points pt 3 ps 2.5 lw 2 lc rgb 'black' "
        "title 'origin (target)'\n\n";

  gp << "set output 'fig5b_uncertainty.png'\n"
     << "set title \"Fig. 5(b): feasible states and uncertainty balls (Eq. 30)\\n" << ax
     << " axis; " << params_line << "\"\n"
     << "set terminal pngcairo size 1000,1000 enhanced font 'Sans,13' linewidth 1.5\n"
     << "set size ratio -1\nset bmargin at screen 0.2\nset tmargin at screen 0.92\n"
     << "set xrange [" << -extent << ':' << extent << "]\nset yrange ["
     << -extent << ':' << extent << "]\n"
     << "set key at screen 0.5, screen 0.02 center bottom vertical box opaque\n"
     << "plot 'feasible_region.dat' using 1:2:3 with filledcurves fc rgb '#9ec5fe' "
        "fs solid 0.7 noborder title 'feasible: planned step |p - x| <= "
     << fmt(L, 2) << " m'";
  for (std::size_t i = 0; i < settings.size(); ++i) {
    const UncertaintySetting& s = settings[i];
    gp << ", \\\n     'balls.dat' index " << i << " using 1:2 with lines lw 3 lc rgb '"
       << kSettingColours[i % 5] << "' title '{/Symbol d}_M " << fmt(s.errors.delta_max, 3)
       << ", {/Symbol h}_M " << fmt(s.errors.eta_max, 3) << " m: r = " << fmt(s.ball.radius, 3)
       << (s.inside_feasible ? " (inside)" : " (NOT inside)") << "'";
  }
  gp << ", \\\n     'balls.dat' index " << settings.size()
     << " using 1:2 with lines lw 2 dt 2 lc rgb '#404040' title 'largest ball in the feasible set: r = "
     << fmt(analysis.feasible.recursive_inscribed_radius, 3) << "'\n";
  run.writeAtomic("figures/fig5.gp", gp.str());

  FigureOutcome outcome;
  if (std::system("command -v gnuplot >/dev/null 2>&1") != 0) {
    outcome.message = "gnuplot not found: wrote the data and figures/fig5.gp, but no PNGs";
    return outcome;
  }
  const std::string cmd = "cd " + shellQuote(dir.string()) + " && gnuplot fig5.gp";
  if (std::system(cmd.c_str()) != 0) {
    outcome.message = "gnuplot failed on " + (dir / "fig5.gp").string();
    return outcome;
  }
  outcome.rendered = true;
  outcome.pngs = {"figures/fig5a_phase.png", "figures/fig5b_uncertainty.png"};
  return outcome;
}

}  // namespace pab::runner
