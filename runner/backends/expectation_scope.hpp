#pragma once
// Which expect: keys a backend can check. The closed-loop claims need the
// simulator (its ground truth, its falls); a backend that does not report
// their metrics rejects them when the experiment is resolved, at the key,
// instead of failing after the run.

#include <map>
#include <span>
#include <string>
#include <string_view>

#include "backends/sim_backend_config.hpp"
#include "common/input_error.hpp"
#include "experiment.hpp"

namespace pab::runner {

// Throws InputError at the first set expect.<key> not in `checkable`:
// "backend <backend> cannot check expect.<key>: <why> (backend <backend>
// checks expect.a, expect.b, ...)".
void requireCheckableExpectations(const Experiment& experiment, const std::map<std::string, SourceLocation>& origins,
                                  std::string_view backend, std::span<const std::string_view> checkable,
                                  std::string_view why);

// Statistics start after `skip_key` (sim.skip_steps, lip.skip_steps) =
// `skip_steps`: an expectation on them needs steps left. Throws InputError at
// the skip key (or at steps when only a typed --set steps made it too few).
void requireStepsAfterSkip(const Experiment& experiment, const std::map<std::string, SourceLocation>& origins,
                           const std::string& skip_key, int skip_steps);

}  // namespace pab::runner
