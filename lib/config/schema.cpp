#include "config/schema.hpp"

namespace pab::config {

static std::string cell(std::string text) {
  std::string out;
  for (char c : text) {
    if (c == '|') out += "\\|";
    else out += c;
  }
  return out;
}

std::string schemaMarkdown(const std::vector<SchemaRow>& rows) {
  std::string out = "| key | type | unit | default | allowed | description |\n";
  out += "|---|---|---|---|---|---|\n";
  for (const auto& row : rows) {
    if (row.section) {
      out += "| **" + cell(row.key) + "** | section | | | | " + cell(row.doc) + " |\n";
      continue;
    }
    const std::string unit = row.unit == "-" ? "" : row.unit;
    out += "| `" + cell(row.key) + "` | " + cell(row.type) + " | " + cell(unit) + " | " +
           (row.required ? std::string("required") : "`" + cell(row.default_value) + "`") + " | " +
           cell(row.allowed) + " | " + cell(row.doc) + " |\n";
  }
  return out;
}

}  // namespace pab::config
