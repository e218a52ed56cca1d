#pragma once
// The source tree the binary was built from, for run.json.

namespace pab::runner {

// `git describe --always --dirty --tags` at build time (not configure time:
// a commit since the last cmake run shows), "unknown" outside a checkout.
// Defined in a file the build generates (runner/cmake/git_identity.cmake).
const char* gitDescribe();

}  // namespace pab::runner
