#include "config/value_codec.hpp"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstdlib>

namespace pab::config {

SourceLocation locate(const std::string& file, const YAML::Node& node) {
  const YAML::Mark mark = node.Mark();
  if (mark.is_null()) return {file, 0, 0};
  return {file, mark.line + 1, mark.column + 1};
}

void throwAt(const ReadContext& ctx, const YAML::Node& node, const std::string& why) {
  throw InputError(locate(ctx.file, node), why);
}

// A scalar as an error quotes it: whole if short, else its start and its
// length (a whole file read as one string must not fill the terminal).
static std::string quotedExcerpt(const std::string& text) {
  constexpr std::size_t kShown = 60;
  if (text.size() <= kShown && text.find('\n') == std::string::npos) return "'" + text + "'";
  std::string start = text.substr(0, std::min(kShown, text.find('\n')));
  return "'" + start + "...' (" + std::to_string(text.size()) + " characters)";
}

std::string nodeKind(const YAML::Node& node) {
  switch (node.Type()) {
    case YAML::NodeType::Null: return "nothing (null)";
    case YAML::NodeType::Scalar: return quotedExcerpt(node.Scalar());
    case YAML::NodeType::Sequence: return "a sequence of " + std::to_string(node.size());
    case YAML::NodeType::Map: return "a mapping";
    default: return "an undefined node";
  }
}

static const std::string& scalarText(const ReadContext& ctx, const YAML::Node& node,
                                     const char* expected) {
  if (!node.IsScalar())
    throwAt(ctx, node, ctx.path + ": expected " + expected + ", got " + nodeKind(node));
  return node.Scalar();
}

// A number or true/false is a plain scalar: a quoted one ('7', "true") is a
// string in YAML, as it is where a string is expected (yaml-cpp tags it "!").
static const std::string& plainScalarText(const ReadContext& ctx, const YAML::Node& node,
                                          const char* expected) {
  const std::string& text = scalarText(ctx, node, expected);
  if (node.Tag() == "!")
    throwAt(ctx, node, ctx.path + ": expected " + expected + ", got the quoted string " + quotedExcerpt(text) +
                           " (a number or true/false is written without quotes)");
  return text;
}

double readDouble(const ReadContext& ctx, const YAML::Node& node) {
  const std::string& text = plainScalarText(ctx, node, "a number");
  double value = 0.0;
  const char* begin = text.data();
  const char* end = begin + text.size();
  // from_chars rejects a leading '+' but would take the '-' of "+-5".
  if (begin != end && *begin == '+' && ++begin != end && (*begin == '-' || *begin == '+'))
    throwAt(ctx, node, ctx.path + ": expected a number, got '" + text + "'");
  const auto [ptr, ec] = std::from_chars(begin, end, value);
  if (ec == std::errc::result_out_of_range && ptr == end) {
    // A well-formed number past what a double holds: too large (1e400) or,
    // non-zero, too small (1e-400).
    const bool tiny = std::strtod(text.c_str(), nullptr) == 0.0;
    throwAt(ctx, node, ctx.path + " = " + text + " is out of the range of a double" +
                           (tiny ? " (closer to 0 than 4.9e-324, the smallest double above 0; write 0 for zero)"
                                 : " (larger in magnitude than 1.8e308)"));
  }
  if (ec != std::errc() || ptr != end || begin == end)
    throwAt(ctx, node, ctx.path + ": expected a number, got '" + text + "'");
  if (!std::isfinite(value))
    throwAt(ctx, node, ctx.path + ": expected a finite number, got '" + text + "'");
  return value;
}

std::int64_t readInteger(const ReadContext& ctx, const YAML::Node& node, std::int64_t lo,
                         std::int64_t hi, const FieldMeta& meta) {
  const std::string& text = plainScalarText(ctx, node, "an integer");
  std::int64_t value = 0;
  const char* begin = text.data();
  const char* end = begin + text.size();
  if (begin != end && *begin == '+' && ++begin != end && (*begin == '-' || *begin == '+'))
    throwAt(ctx, node, ctx.path + ": expected an integer, got '" + text + "'");  // "+-5": one sign only
  const auto [ptr, ec] = std::from_chars(begin, end, value);
  if (ec == std::errc::result_out_of_range || (ec == std::errc() && (value < lo || value > hi))) {
    // The schema's range when the field has one (what the docs show), not
    // the C++ type's.
    const std::string unit = meta.unit.empty() || meta.unit == "-" ? "" : " " + std::string(meta.unit);
    const std::string range = meta.min || meta.max ? describeRange(meta)
                                                   : "[" + std::to_string(lo) + ", " + std::to_string(hi) + "]";
    throwAt(ctx, node, ctx.path + " = " + text + unit + " is out of range " + range);
  }
  if (ec != std::errc() || ptr != end || begin == end)
    throwAt(ctx, node, ctx.path + ": expected an integer, got '" + text + "'");
  return value;
}

bool readBool(const ReadContext& ctx, const YAML::Node& node) {
  const std::string& text = plainScalarText(ctx, node, "true or false");
  if (text == "true" || text == "True" || text == "TRUE") return true;
  if (text == "false" || text == "False" || text == "FALSE") return false;
  throwAt(ctx, node, ctx.path + ": expected true or false, got '" + text + "'");
}

std::string readString(const ReadContext& ctx, const YAML::Node& node) {
  return scalarText(ctx, node, "a string");
}

std::string formatDouble(double value) {
  char buffer[32];
  const auto [ptr, ec] = std::to_chars(buffer, buffer + sizeof buffer, value);
  std::string out(buffer, ec == std::errc() ? ptr : buffer);
  return out;
}

std::string formatString(const std::string& value) {
  static constexpr std::string_view reserved[] = {"", "~", "null", "Null", "NULL", "true",
                                                  "True", "TRUE", "false", "False", "FALSE",
                                                  "yes", "no", "on", "off", "y", "n"};
  bool plain = true;
  for (auto word : reserved) plain = plain && value != word;
  for (char c : value) {
    const bool safe = (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') ||
                      c == '_' || c == '-' || c == '.' || c == '/';
    plain = plain && safe;
  }
  if (plain) {
    // Something that reads as a number must be quoted to stay a string.
    double ignored;
    const auto [ptr, ec] = std::from_chars(value.data(), value.data() + value.size(), ignored);
    if (ec == std::errc() || value.front() == '-' || value.front() == '.') plain = false;
  }
  if (plain) return value;
  std::string out = "\"";
  for (char c : value) {
    switch (c) {
      case '"': out += "\\\""; break;
      case '\\': out += "\\\\"; break;
      case '\n': out += "\\n"; break;
      case '\t': out += "\\t"; break;
      default: out += c;
    }
  }
  return out + "\"";
}

// Bounds read best as integers when they are ("[1, 100000000]", not "1e+08").
static std::string formatBound(double v) {
  if (v == std::floor(v) && std::abs(v) < 1e15) return std::to_string(static_cast<long long>(v));
  return formatDouble(v);
}

std::string describeRange(const FieldMeta& meta) {
  if (!meta.min && !meta.max) return "";
  std::string out = meta.min ? ((meta.min_exclusive ? "(" : "[") + formatBound(*meta.min)) : "(-inf";
  out += ", ";
  out += meta.max ? (formatBound(*meta.max) + "]") : "inf)";
  return out;
}

void checkRange(const ReadContext& ctx, const YAML::Node& node, double value,
                const FieldMeta& meta) {
  const bool below = meta.min && (meta.min_exclusive ? value <= *meta.min : value < *meta.min);
  const bool above = meta.max && value > *meta.max;
  if (below || above) {
    std::string unit = meta.unit.empty() || meta.unit == "-" ? "" : " " + std::string(meta.unit);
    throwAt(ctx, node, ctx.path + " = " + formatBound(value) + unit + " is out of range " +
                           describeRange(meta));
  }
}

}  // namespace pab::config
