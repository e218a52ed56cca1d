#include "figures.hpp"

#include <cstdio>

namespace pab::runner {

namespace fs = std::filesystem;

bool runGnuplot(const std::string& script) {
  FILE* pipe = ::popen("gnuplot 2>/dev/null", "w");
  if (!pipe) {
    std::fprintf(stderr, "pab: gnuplot not available, figures skipped\n");
    return false;
  }
  std::fwrite(script.data(), 1, script.size(), pipe);
  const int status = ::pclose(pipe);
  if (status != 0) {
    std::fprintf(stderr, "pab: gnuplot failed (status %d), figures may be missing\n", status);
    return false;
  }
  return true;
}

namespace {

std::string gnuplotString(const fs::path& p) {
  std::string out = "'";
  for (char c : p.string()) out += c == '\'' ? std::string("''") : std::string(1, c);
  return out + "'";
}

// log.csv columns (1-based for gnuplot): 1 seed, 2 step, 3 time, 6 y, 7 ydot.
const char* kHeader =
    "set terminal pngcairo size 900,600 noenhanced\n"
    "set datafile separator ','\n"
    "set grid\n";

}  // namespace

void drawRunFigures(const fs::path& dir, bool has_rows) {
  if (!has_rows) return;
  const fs::path figures = dir / "figures";
  fs::create_directories(figures);
  const fs::path log = dir / "log.csv";
  std::string s = kHeader;
  s += "set output " + gnuplotString(figures / "lateral_phase.png") + "\n";
  s += "set xlabel 'y [m]'\nset ylabel 'ydot [m/s]'\nset title 'lateral phase at the foot switches'\n";
  s += "plot " + gnuplotString(log) + " every ::1 using 6:7 with linespoints pt 7 ps 0.4 notitle\n";
  s += "set output " + gnuplotString(figures / "lateral_position.png") + "\n";
  s += "set xlabel 'time [s]'\nset ylabel 'y [m]'\nset title 'lateral CoM position at the foot switches'\n";
  s += "plot " + gnuplotString(log) + " every ::1 using 3:6 with lines notitle\n";
  runGnuplot(s);
}

void drawCompareFigures(const std::vector<fs::path>& runs, const std::vector<std::string>& labels,
                        const fs::path& out_dir) {
  fs::create_directories(out_dir);
  std::string s = kHeader;
  const auto overlay = [&](const char* columns) {
    std::string plot = "plot ";
    for (std::size_t i = 0; i < runs.size(); ++i) {
      if (i) plot += ", ";
      plot += gnuplotString(runs[i] / "log.csv") + " every ::1 using " + columns +
              " with linespoints pt 7 ps 0.3 title " + gnuplotString(fs::path(labels[i]));
    }
    return plot + "\n";
  };
  s += "set output " + gnuplotString(out_dir / "lateral_phase.png") + "\n";
  s += "set xlabel 'y [m]'\nset ylabel 'ydot [m/s]'\nset title 'lateral phase at the foot switches'\n";
  s += overlay("6:7");
  s += "set output " + gnuplotString(out_dir / "lateral_position.png") + "\n";
  s += "set xlabel 'time [s]'\nset ylabel 'y [m]'\nset title 'lateral CoM position'\n";
  s += overlay("3:6");
  runGnuplot(s);
}

}  // namespace pab::runner
