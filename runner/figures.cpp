#include "figures.hpp"

#include <sys/wait.h>

#include <cstdio>
#include <fstream>
#include <map>
#include <optional>
#include <sstream>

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
  if (status == -1) {
    std::fprintf(stderr, "pab: gnuplot could not be waited for, figures may be missing\n");
    return false;
  }
  if (status != 0) {
    // The shell's 127: no gnuplot on the PATH (scripts/setup installs it).
    if (WIFEXITED(status) && WEXITSTATUS(status) == 127)
      std::fprintf(stderr, "pab: gnuplot not found, figures skipped (Debian: apt-get install gnuplot-nox)\n");
    else
      std::fprintf(stderr, "pab: gnuplot failed (exit %d), figures may be missing\n",
                   WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status));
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

const char* kHeader =
    "set terminal pngcairo size 900,600 noenhanced\n"
    "set datafile separator ','\n"
    "set grid\n";

}  // namespace

std::map<std::string, int> csvColumnNumbers(const fs::path& csv) {
  std::ifstream in(csv);
  std::string header;
  std::map<std::string, int> index;
  if (!std::getline(in, header)) return index;
  std::istringstream names(header);
  int column = 0;
  for (std::string name; std::getline(names, name, ',');) index[name.substr(0, name.find(" ["))] = ++column;
  return index;
}

std::optional<LateralColumns> lateralColumns(const fs::path& log) {
  const std::map<std::string, int> index = csvColumnNumbers(log);
  if (index.empty()) return std::nullopt;
  std::ifstream in(log);  // again, past the header, for the first row's seed
  std::string header;
  std::getline(in, header);
  const auto find = [&](std::initializer_list<const char*> candidates) -> std::string {
    for (const char* c : candidates)
      if (const auto it = index.find(c); it != index.end()) return std::to_string(it->second);
    return {};
  };
  LateralColumns c{find({"time", "t"}), find({"com_y", "y"}), find({"com_vy", "ydot"}), find({"seed"}), "", ""};
  if (c.time.empty() || c.y.empty() || c.ydot.empty()) return std::nullopt;
  c.y_name = index.contains("com_y") ? "com_y" : "y";
  // A log of several seeds (log.seeds > 1) runs them one after another: the
  // figures draw the first, since a line from one seed's end to the next
  // one's start is no motion of the robot.
  std::string first_row;
  if (!c.seed.empty() && std::getline(in, first_row)) {
    std::istringstream cells(first_row);
    std::string cell;
    for (int k = 0; k < std::stoi(c.seed) && std::getline(cells, cell, ','); ++k) c.first_seed = cell;
  }
  return c;
}

namespace {

// gnuplot's column expression `column` of the first seed's rows only.
std::string ofFirstSeed(const LateralColumns& c, const std::string& column) {
  if (c.first_seed.empty()) return column;
  return "($" + c.seed + "==" + c.first_seed + " ? $" + column + " : NaN)";
}

std::string seedNote(const LateralColumns& c) { return c.first_seed.empty() ? "" : ", seed " + c.first_seed; }

}  // namespace

std::string runFiguresScript(const fs::path& dir, const LateralColumns& c, const std::string& note, bool estimated) {
  const fs::path log = dir / "log.csv";
  const fs::path figures = dir / "figures";
  std::string s = kHeader;
  s += "set output " + gnuplotString(figures / "lateral_phase.png") + "\n";
  // backend lip's CoM is the pendulum's; the closed loops' is the base (the
  // planner's CoM, paper Sec. V-A): the true base in sim, the robot's
  // estimate of it on hardware.
  const std::string what = c.y_name != "com_y" ? "CoM" : estimated ? "base (estimated)" : "base";
  s += "set xlabel 'y [m]'\nset ylabel 'ydot [m/s]'\nset title " +
       gnuplotString("lateral phase of the " + what + " at the foot switches" + seedNote(c) + note) + "\n";
  s += "plot " + gnuplotString(log) + " every ::1 using " + ofFirstSeed(c, c.y) + ":" + ofFirstSeed(c, c.ydot) +
       " with linespoints pt 7 ps 0.4 notitle\n";
  s += "set output " + gnuplotString(figures / "lateral_position.png") + "\n";
  s += "set xlabel 'time [s]'\nset ylabel 'y [m]'\nset title " +
       gnuplotString("lateral " + what + " position at the foot switches" + seedNote(c) + note) + "\n";
  // Points as well as lines: a log of one row has no line to draw.
  s += "plot " + gnuplotString(log) + " every ::1 using " + c.time + ":" + ofFirstSeed(c, c.y) +
       " with linespoints pt 7 ps 0.4 notitle\n";
  return s;
}

void drawRunFigures(const fs::path& dir, bool has_rows, const std::string& note, bool estimated) {
  if (!has_rows) return;
  const fs::path log = dir / "log.csv";
  const auto c = lateralColumns(log);
  if (!c) {
    std::fprintf(stderr, "pab: %s has no lateral state columns, figures skipped\n", log.c_str());
    return;
  }
  fs::create_directories(dir / "figures");
  runGnuplot(runFiguresScript(dir, *c, note, estimated));
}

void drawCompareFigures(const std::vector<fs::path>& runs, const std::vector<std::string>& labels,
                        const fs::path& out_dir) {
  // Each run's own columns (a lip run beside a sim run); a log without them is left out.
  std::vector<std::size_t> drawn;
  std::vector<LateralColumns> columns;
  for (std::size_t i = 0; i < runs.size(); ++i)
    if (const auto c = lateralColumns(runs[i] / "log.csv")) {
      drawn.push_back(i);
      columns.push_back(*c);
    }
  if (drawn.empty()) return;
  fs::create_directories(out_dir);
  std::string s = kHeader;
  const auto overlay = [&](auto using_columns) {
    std::string plot = "plot ";
    for (std::size_t k = 0; k < drawn.size(); ++k) {
      if (k) plot += ", ";
      plot += gnuplotString(runs[drawn[k]] / "log.csv") + " every ::1 using " + using_columns(columns[k]) +
              " with linespoints pt 7 ps 0.3 title " + gnuplotString(fs::path(labels[drawn[k]]));
    }
    return plot + "\n";
  };
  s += "set output " + gnuplotString(out_dir / "lateral_phase.png") + "\n";
  s += "set xlabel 'y [m]'\nset ylabel 'ydot [m/s]'\nset title 'lateral phase at the foot switches'\n";
  s += overlay([](const LateralColumns& c) { return ofFirstSeed(c, c.y) + ":" + ofFirstSeed(c, c.ydot); });
  s += "set output " + gnuplotString(out_dir / "lateral_position.png") + "\n";
  s += "set xlabel 'time [s]'\nset ylabel 'y [m]'\nset title 'lateral CoM position'\n";
  s += overlay([](const LateralColumns& c) { return c.time + ":" + ofFirstSeed(c, c.y); });
  runGnuplot(s);
}

}  // namespace pab::runner
