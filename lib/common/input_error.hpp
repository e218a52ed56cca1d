#pragma once
// The one error type for bad user input (URDF, robot YAML, experiment files,
// command-line values). The `pab` command turns it into a line on stderr per
// error it carries (config::YamlReader gathers a file's) and exit code 2;
// nothing else may be written when it is thrown.

#include <stdexcept>
#include <string>
#include <vector>

namespace pab {

struct SourceLocation {
  std::string file;  // path as the user gave it, or "<embedded:NAME>"
  int line = 0;      // 1-based; 0 when unknown
  int column = 0;    // 1-based; 0 when unknown
};

class InputError : public std::runtime_error {
 public:
  struct Entry {
    SourceLocation where;
    std::string reason;
  };

  InputError(SourceLocation where, const std::string& what);
  // Several errors, the first being where(); what() has a line for each.
  explicit InputError(std::vector<Entry> entries);

  const SourceLocation& where() const { return entries_.front().where; }
  // The first error's bare reason, without the location prefix that what() carries.
  const std::string& reason() const { return entries_.front().reason; }
  const std::vector<Entry>& entries() const { return entries_; }

  // The same errors, each moved to `to` (where the user gave the value that
  // caused it), its reason after `prefix`.
  InputError relocatedTo(const SourceLocation& to, const std::string& prefix) const;

 private:
  std::vector<Entry> entries_;
};

// "file:line:column: reason", dropping the parts that are unknown (and the
// line and column of a command-line option, "--set k=v: reason").
std::string formatInputError(const SourceLocation& where, const std::string& reason);

}  // namespace pab
