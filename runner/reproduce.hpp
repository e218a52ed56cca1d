#pragma once
// `pab reproduce`: the paper's results from the embedded experiments.
//
// Runs case 1 and case 2 (one traced seed each, then 20 seeds each), the two
// other corners of the 2 x 2 (kinematics + Eq. 31, MoCap without Eq. 31), the
// oracle row, the LIP experiments and the uncertainty analysis (Fig. 5), each
// as a child `pab run` / `pab analyze` into <out>/runs/<name>, `jobs` at a
// time. Then it tabulates every claim (paper's figure, measured value,
// verdict), draws Fig. 6 and 7 from the traces, and writes <out>/summary.json
// and <out>/report.md. The verdict is the runs' own `expect:` blocks; rows
// the experiments do not assert (where PAB does not reach the paper's figure)
// are shown as "deviation" and do not fail the reproduction. The other runs'
// expectations (the oracle's, the LIP's 100-step run) count too, in a table
// of their own. A child that crashes (no complete summary.json, a signal, an
// exit status other than 0, 1 or 130) is an error, not a failed claim; an
// interrupt or a crash stops the other children and waits for them, and the
// top-level summary.json says "complete": false until the end.

#include <filesystem>
#include <optional>
#include <string>
#include <vector>

namespace pab::runner {

struct ReproduceOptions {
  std::optional<std::filesystem::path> out;  // default results/runs/reproduce-<UTC>; never overwritten
  std::filesystem::path root = "results/runs";
  int jobs = 2;          // child processes at a time
  bool quiet = false;
  bool figures = true;
  std::string self;      // path of the pab binary to run the children with
  std::string command_line;  // as typed, for summary.json's provenance
};

struct ReproduceResult {
  std::filesystem::path directory;
  std::string table;  // Markdown claims table, also in report.md
  bool passed = false;
  double elapsed = 0.0;  // [s] wall time
  // SIGINT, SIGTERM or SIGHUP (or a run interrupted by someone else): the running
  // children were stopped and waited for, <out>/summary.json says
  // "complete": false and which runs finished; no claim is tabulated.
  bool interrupted = false;
  std::string message;  // why, when interrupted
};

ReproduceResult reproducePaper(const ReproduceOptions& options);

// The sufficiency sweep's certified points (Eq. 30's ball inside the
// feasible set) and how many of their seeds fell, from its sweep.csv. A
// certified point whose survival rate or seed count is empty (no data) is
// counted in no_data_points, not as balancing.
struct SufficiencyCount {
  int points = 0, certified_points = 0, no_data_points = 0;
  long certified_seeds = 0, fallen_seeds = 0;
  // "point N: status S" for each row whose status is not `completed` (a
  // point that crashed or was interrupted says nothing about Eq. 30).
  std::vector<std::string> unfinished;
};
SufficiencyCount certifiedFalls(const std::filesystem::path& sweep_csv);

}  // namespace pab::runner
