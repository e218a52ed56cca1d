#pragma once
// Named sweeps: sweeps/<name>.yaml, embedded like the experiments so that
// `pab sweep eq30-sufficiency` runs from anywhere, or a sweep file on disk
// (a YAML file with an `experiment:` key). What the command line's --vary,
// --vary-robot, --set and --metrics say, written down:
//
//   description: "one line for pab list"
//   experiment: lip-case2          # what every point runs: a name, or a path
//                                  # relative to the sweep file
//   vary:                          # experiment keys, in grid order
//     noise.delta_max: 0:0.03:4    # START:STOP:COUNT, or a list
//   vary_robot:                    # robot-file keys, after vary's
//     "a.b,c.d": [[1, 2], [3, 4]]  # keys that move together
//   set:                           # every point
//     noise.distribution: extreme
//   metrics: [survival_rate]       # table columns
//
// Every key is read or rejected, at its line.

#include <optional>
#include <string>
#include <vector>

#include "sweep.hpp"

namespace pab::runner {

struct SweepFile {
  std::string name;         // the file's stem
  std::string description;
  SweepOptions options;     // experiment, overrides, axes, metrics; the rest defaulted
};

// The sweep `name_or_path` names: an embedded sweep, or a file on disk that
// has an `experiment:` key. nullopt when it is neither (an experiment, say).
// Throws InputError at the file's line for a sweep file that is wrong.
std::optional<SweepFile> findSweepFile(const std::string& name_or_path);

// From YAML text (tests); `label` names it in messages, `directory` is where
// a relative experiment path starts.
SweepFile readSweepFile(const std::string& text, const std::string& label, const std::string& name,
                        const std::string& directory);

struct SweepListing {
  std::string name;
  std::string description;
};
std::vector<SweepListing> embeddedSweeps();  // sorted by name

}  // namespace pab::runner
