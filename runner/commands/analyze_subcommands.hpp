#pragma once
// The subcommands of `pab analyze` that live in their own files, and the
// option checks they share.

#include <sstream>
#include <string>

#include <CLI/CLI.hpp>

#include "common/input_error.hpp"

namespace pab::cli {

void addAnalyzeLipCommand(CLI::App& analyze);      // analyze_lip_command.cpp
void addAnalyzeLandingCommand(CLI::App& analyze);  // analyze_landing_command.cpp

// An InputError at the flag when a value is out of range.
inline void require(bool ok, const std::string& flag, const std::string& what) {
  if (!ok) throw InputError({flag, 0, 0}, what);
}

// A number as a user wrote it (6 significant digits), for messages.
inline std::string number(double v) {
  std::ostringstream out;
  out.precision(6);
  out << v;
  return out.str();
}

}  // namespace pab::cli
