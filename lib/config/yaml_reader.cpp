#include "config/yaml_reader.hpp"

#include <algorithm>
#include <set>
#include <string_view>
#include <utility>

namespace pab::config {

namespace {

// yaml-cpp (0.7) accepts a quoted scalar whose closing quote never comes and
// swallows the rest of the file into it; a YAML parser must reject it. The
// scalar's text starts at its mark: look for the closing quote from there.
bool quoteIsClosed(const std::string& text, std::size_t open) {
  const char quote = text[open];
  for (std::size_t i = open + 1; i < text.size(); ++i) {
    if (quote == '"' && text[i] == '\\') {
      ++i;  // an escape: the next character is not the end
    } else if (text[i] == quote) {
      if (quote == '\'' && i + 1 < text.size() && text[i + 1] == '\'') {
        ++i;  // '' is a quote inside a single-quoted scalar
        continue;
      }
      return true;
    }
  }
  return false;
}

void rejectUnclosedQuotes(const YAML::Node& node, const std::string& text, const std::string& file) {
  if (node.IsScalar()) {
    const YAML::Mark mark = node.Mark();
    const auto pos = static_cast<std::size_t>(mark.pos);
    if (mark.pos >= 0 && pos < text.size() && (text[pos] == '"' || text[pos] == '\'') && !quoteIsClosed(text, pos))
      throw InputError({file, mark.line + 1, mark.column + 1},
                       std::string("YAML syntax error: the ") + (text[pos] == '"' ? "double" : "single") +
                           "-quoted string starting here is never closed");
    return;
  }
  if (node.IsSequence())
    for (const YAML::Node& child : node) rejectUnclosedQuotes(child, text, file);
  if (node.IsMap())
    for (auto it = node.begin(); it != node.end(); ++it) {
      rejectUnclosedQuotes(it->first, text, file);
      rejectUnclosedQuotes(it->second, text, file);
    }
}

// The 0-based line `n` of `text` (empty past its end).
std::string_view lineOf(std::string_view text, int n) {
  std::size_t start = 0;
  for (int l = 0; l < n; ++l) {
    start = text.find('\n', start);
    if (start == std::string_view::npos) return {};
    ++start;
  }
  return text.substr(start, text.find('\n', start) - start);
}

// yaml-cpp reports a tab in the indentation as "illegal map value" at or
// after it; YAML indents with spaces only, which is worth saying.
std::string tabHint(const std::string& text, int error_line) {
  for (int l = error_line; l >= 0 && l >= error_line - 1; --l) {
    const std::string_view line = lineOf(text, l);
    const std::size_t indent = line.find_first_not_of(" \t");
    if (line.substr(0, indent).find('\t') != std::string_view::npos)
      return " (a tab in the indentation of line " + std::to_string(l + 1) + ": YAML indents with spaces only)";
  }
  return {};
}

// A line that starts or ends a YAML document ("---", "..."), so that the
// text holds more than one document on purpose.
bool hasDocumentMarker(std::string_view text) {
  for (std::size_t start = 0; start <= text.size();) {
    const std::size_t newline = std::min(text.find('\n', start), text.size());
    const std::string_view line = text.substr(start, newline - start);
    if ((line.substr(0, 3) == "---" || line.substr(0, 3) == "...") &&
        (line.size() == 3 || line[3] == ' ' || line[3] == '\t' || line[3] == '\r'))
      return true;
    start = newline + 1;
  }
  return false;
}

}  // namespace

YAML::Node parseYamlValue(const std::string& text, const std::string& file) {
  std::vector<YAML::Node> documents;
  try {
    documents = YAML::LoadAll(text);
  } catch (const YAML::ParserException& e) {
    // yaml-cpp marks are 0-based; what() already says "yaml-cpp: error at line..."
    throw InputError({file, e.mark.line + 1, e.mark.column + 1},
                     "YAML syntax error: " + e.msg + tabHint(text, e.mark.line));
  }
  if (documents.size() > 1) {
    // Every key is read or rejected: a second document would be neither.
    const YAML::Mark mark = documents[1].Mark();
    const SourceLocation where{file, mark.line >= 0 ? mark.line + 1 : 0, mark.column >= 0 ? mark.column + 1 : 0};
    if (hasDocumentMarker(text))
      throw InputError(where, "a second YAML document ('---'): pab reads one document per file");
    // yaml-cpp also starts a document at what follows a complete flow value
    // ("[0.1, 0.1]extra"): no '---' was written, so say what it is.
    const std::string_view rest =
        mark.pos >= 0 && static_cast<std::size_t>(mark.pos) < text.size()
            ? lineOf(std::string_view(text).substr(static_cast<std::size_t>(mark.pos)), 0)
            : std::string_view();
    throw InputError(where, "text after the value: '" + std::string(rest.substr(0, 40)) + "'" +
                                (rest.size() > 40 ? "..." : ""));
  }
  if (documents.empty()) return YAML::Node(YAML::NodeType::Null);
  rejectUnclosedQuotes(documents[0], text, file);
  return documents[0];
}

YAML::Node parseYaml(const std::string& text, const std::string& file) {
  YAML::Node node = parseYamlValue(text, file);
  if (!node.IsDefined() || node.IsNull()) return YAML::Node(YAML::NodeType::Map);
  return node;
}

void YamlReader::rejectUnknownKeys() {
  std::set<std::string> seen;
  for (auto it = level_.mapping->begin(); it != level_.mapping->end(); ++it) {
    // A copy: yaml-cpp's iterator yields a temporary pair (a reference would dangle).
    const YAML::Node key = it->first;
    const std::string where = level_.prefix.empty() ? "" : " in '" + level_.prefix + "'";
    if (!key.IsScalar()) {
      collectAt(key, "keys must be plain names" + where);
      continue;
    }
    const std::string name = key.Scalar();
    if (!seen.insert(name).second) {
      collectAt(key, "duplicate key '" + name + "'" + where);
      continue;
    }
    bool known = false;
    for (const auto& n : level_.names) known = known || n == name;
    if (!known) collectAt(key, "unknown key '" + name + "'" + where + suggestionSuffix(name, level_.names));
  }
}

SourceLocation YamlReader::keyLocation(const YAML::Node& mapping, std::string_view name) const {
  for (auto it = mapping.begin(); it != mapping.end(); ++it) {
    const YAML::Node key = it->first;  // a copy, as in rejectUnknownKeys
    if (key.IsScalar() && key.Scalar() == name) return locate(file_, key);
  }
  return locate(file_, mapping);
}

void YamlReader::collectAt(const YAML::Node& node, const std::string& why) {
  errors_.push_back({locate(file_, node), why});
}

void YamlReader::record(const InputError& e) { errors_.insert(errors_.end(), e.entries().begin(), e.entries().end()); }

void YamlReader::throwCollected() {
  if (errors_.empty()) return;
  // In document order (one reader reads one file); the first error is the
  // InputError's own location.
  std::stable_sort(errors_.begin(), errors_.end(), [](const InputError::Entry& a, const InputError::Entry& b) {
    return std::pair(a.where.line, a.where.column) < std::pair(b.where.line, b.where.column);
  });
  std::vector<InputError::Entry> shown(errors_.begin(),
                                       errors_.begin() + static_cast<std::ptrdiff_t>(
                                                             std::min(errors_.size(), kMaxReportedErrors)));
  if (errors_.size() > shown.size()) {
    InputError::Entry more;
    more.where.file = file_;
    more.reason = "(" + std::to_string(errors_.size() - shown.size()) + " more errors not shown)";
    shown.push_back(std::move(more));
  }
  errors_.clear();
  throw InputError(std::move(shown));
}

}  // namespace pab::config
