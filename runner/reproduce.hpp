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
// are shown as "deviation" and do not fail the reproduction.

#include <filesystem>
#include <optional>
#include <string>

namespace pab::runner {

struct ReproduceOptions {
  std::optional<std::filesystem::path> out;  // default results/runs/reproduce-<UTC>; never overwritten
  std::filesystem::path root = "results/runs";
  int jobs = 2;          // child processes at a time
  bool quiet = false;
  bool figures = true;
  std::string self;      // path of the pab binary to run the children with
};

struct ReproduceResult {
  std::filesystem::path directory;
  std::string table;  // Markdown claims table, also in report.md
  bool passed = false;
  double elapsed = 0.0;  // [s] wall time
};

ReproduceResult reproducePaper(const ReproduceOptions& options);

}  // namespace pab::runner
