#include "common/input_error.hpp"

namespace pab {

std::string formatInputError(const SourceLocation& where, const std::string& reason) {
  std::string out = where.file.empty() ? std::string("<input>") : where.file;
  // A command-line option ("--set k=v", "--vary ...") is one line of its own:
  // a line and column would read as if it were a file.
  const bool option = where.file.starts_with("--");
  if (where.line > 0 && !option) {
    out += ":" + std::to_string(where.line);
    if (where.column > 0) out += ":" + std::to_string(where.column);
  }
  return out + ": " + reason;
}

InputError::InputError(SourceLocation where, const std::string& what)
    : std::runtime_error(formatInputError(where, what)), where_(std::move(where)), reason_(what) {}

}  // namespace pab
