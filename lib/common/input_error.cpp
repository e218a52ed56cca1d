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

namespace {

std::string formatAll(const std::vector<InputError::Entry>& entries) {
  std::string out;
  for (const InputError::Entry& e : entries) out += (out.empty() ? "" : "\n") + formatInputError(e.where, e.reason);
  return out;
}

std::vector<InputError::Entry> atLeastOne(std::vector<InputError::Entry> entries) {
  if (entries.empty()) entries.push_back({{}, "bad input"});
  return entries;
}

}  // namespace

InputError::InputError(SourceLocation where, const std::string& what)
    : InputError(std::vector<Entry>{{std::move(where), what}}) {}

InputError::InputError(std::vector<Entry> entries)
    : std::runtime_error(formatAll(atLeastOne(entries))), entries_(atLeastOne(std::move(entries))) {}

InputError InputError::relocatedTo(const SourceLocation& to, const std::string& prefix) const {
  std::vector<Entry> moved;
  moved.reserve(entries_.size());
  for (const Entry& e : entries_) moved.push_back({to, prefix + e.reason});
  return InputError(std::move(moved));
}

}  // namespace pab
