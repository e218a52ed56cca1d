#pragma once
// How one field value is read from a YAML node, printed back, named in the
// schema and range-checked. Structs are not values: the visitors recurse into
// them. Every rejection is a pab::InputError at the node's file:line:column.

#include <yaml-cpp/yaml.h>

#include <Eigen/Core>

#include <array>
#include <concepts>
#include <cstdint>
#include <limits>
#include <optional>
#include <string>
#include <vector>

#include "common/input_error.hpp"
#include "config/describe.hpp"
#include "config/did_you_mean.hpp"

namespace pab::config {

// Where a node sits: its file plus yaml-cpp's 0-based mark, made 1-based.
SourceLocation locate(const std::string& file, const YAML::Node& node);

// What a field is being read as, for messages.
struct ReadContext {
  const std::string& file;
  const std::string& path;  // dotted key path, e.g. "planner.kappa"
};

[[noreturn]] void throwAt(const ReadContext& ctx, const YAML::Node& node, const std::string& why);

double readDouble(const ReadContext& ctx, const YAML::Node& node);
// Out of [lo, hi] (the C++ type's range) is reported against meta's range
// when it has one.
std::int64_t readInteger(const ReadContext& ctx, const YAML::Node& node, std::int64_t lo,
                         std::int64_t hi, const FieldMeta& meta = {});
bool readBool(const ReadContext& ctx, const YAML::Node& node);
std::string readString(const ReadContext& ctx, const YAML::Node& node);

// Shortest text that reads back to the same double (std::to_chars).
std::string formatDouble(double value);
// A YAML plain scalar when unambiguous, otherwise double-quoted.
std::string formatString(const std::string& value);

void checkRange(const ReadContext& ctx, const YAML::Node& node, double value,
                const FieldMeta& meta);
std::string describeRange(const FieldMeta& meta);
std::string nodeKind(const YAML::Node& node);

template <class T>
struct IsOptional : std::false_type {};
template <class T>
struct IsOptional<std::optional<T>> : std::true_type {};

template <class T>
struct IsStdVector : std::false_type {};
template <class T>
struct IsStdVector<std::vector<T>> : std::true_type {};

template <class T>
struct IsFixedSequence : std::false_type {};
template <class T, std::size_t N>
struct IsFixedSequence<std::array<T, N>> : std::true_type {
  static constexpr std::size_t size = N;
};
template <int N>
  requires(N > 0)  // not Eigen::Dynamic: VectorXd has its own codec
struct IsFixedSequence<Eigen::Matrix<double, N, 1>> : std::true_type {
  static constexpr std::size_t size = static_cast<std::size_t>(N);
};

template <class T>
concept Integer = std::integral<T> && !std::same_as<T, bool>;

template <class T>
struct ValueCodec;  // specialised below; a missing one is a compile error

template <>
struct ValueCodec<double> {
  static void read(const ReadContext& ctx, const YAML::Node& n, double& v, const FieldMeta& m) {
    const double read = readDouble(ctx, n);
    checkRange(ctx, n, read, m);
    v = read;  // only a valid value replaces the one in force
  }
  static std::string write(double v) { return formatDouble(v); }
  static std::string typeName() { return "number"; }
};

template <Integer T>
struct ValueCodec<T> {
  static void read(const ReadContext& ctx, const YAML::Node& n, T& v, const FieldMeta& m) {
    const auto read = static_cast<T>(readInteger(ctx, n, static_cast<std::int64_t>(std::numeric_limits<T>::min()),
                                                 static_cast<std::int64_t>(std::min<std::uint64_t>(
                                                     std::numeric_limits<T>::max(),
                                                     std::numeric_limits<std::int64_t>::max())),
                                                 m));
    checkRange(ctx, n, static_cast<double>(read), m);
    v = read;
  }
  static std::string write(T v) { return std::to_string(v); }
  static std::string typeName() { return "integer"; }
};

template <>
struct ValueCodec<bool> {
  static void read(const ReadContext& ctx, const YAML::Node& n, bool& v, const FieldMeta&) {
    v = readBool(ctx, n);
  }
  static std::string write(bool v) { return v ? "true" : "false"; }
  static std::string typeName() { return "bool"; }
};

template <>
struct ValueCodec<std::string> {
  static void read(const ReadContext& ctx, const YAML::Node& n, std::string& v, const FieldMeta&) {
    v = readString(ctx, n);
  }
  static std::string write(const std::string& v) { return formatString(v); }
  static std::string typeName() { return "string"; }
};

template <NamedEnum E>
struct ValueCodec<E> {
  static std::vector<std::string> names() {
    std::vector<std::string> out;
    for (const auto& entry : enumEntries(E{})) out.emplace_back(entry.name);
    return out;
  }
  static void read(const ReadContext& ctx, const YAML::Node& n, E& v, const FieldMeta&) {
    const std::string text = readString(ctx, n);
    for (const auto& entry : enumEntries(E{})) {
      if (entry.name == text) {
        v = entry.value;
        return;
      }
    }
    const auto allowed = names();
    std::string why = "unknown value '" + text + "' for " + ctx.path + "; allowed: " + joinNames(allowed);
    if (auto match = closestMatch(text, allowed)) why += " (did you mean '" + *match + "'?)";
    throwAt(ctx, n, why);
  }
  static std::string write(E v) { return std::string(enumName(v).value_or("?")); }
  static std::string typeName() { return "one of: " + joinNames(names()); }
};

// Fixed-size sequences: std::array<double, N>, Eigen::Vector<N>.
template <class T>
  requires IsFixedSequence<T>::value
struct ValueCodec<T> {
  static constexpr std::size_t N = IsFixedSequence<T>::size;
  using Element = std::remove_cvref_t<decltype(std::declval<T&>()[0])>;
  static void read(const ReadContext& ctx, const YAML::Node& n, T& v, const FieldMeta& m) {
    if (!n.IsSequence() || n.size() != N)
      throwAt(ctx, n, ctx.path + ": expected a sequence of " + std::to_string(N) + " " +
                          ValueCodec<Element>::typeName() + "s, got " + nodeKind(n));
    T parsed = v;
    for (std::size_t i = 0; i < N; ++i)
      ValueCodec<Element>::read(ctx, n[i], parsed[static_cast<Eigen::Index>(i)], m);
    v = parsed;
  }
  static std::string write(const T& v) {
    std::string out = "[";
    for (std::size_t i = 0; i < N; ++i) {
      if (i) out += ", ";
      out += ValueCodec<Element>::write(v[static_cast<Eigen::Index>(i)]);
    }
    return out + "]";
  }
  static std::string typeName() {
    return "[" + std::to_string(N) + " x " + ValueCodec<Element>::typeName() + "]";
  }
};

template <class Element>
struct ValueCodec<std::vector<Element>> {
  static void read(const ReadContext& ctx, const YAML::Node& n, std::vector<Element>& v,
                   const FieldMeta& m) {
    if (!n.IsSequence()) throwAt(ctx, n, ctx.path + ": expected a sequence, got " + nodeKind(n));
    std::vector<Element> parsed(n.size());
    for (std::size_t i = 0; i < n.size(); ++i) ValueCodec<Element>::read(ctx, n[i], parsed[i], m);
    v = std::move(parsed);
  }
  static std::string write(const std::vector<Element>& v) {
    std::string out = "[";
    for (std::size_t i = 0; i < v.size(); ++i) {
      if (i) out += ", ";
      out += ValueCodec<Element>::write(v[i]);
    }
    return out + "]";
  }
  static std::string typeName() { return "list of " + ValueCodec<Element>::typeName(); }
};

// Eigen::VectorXd: a sequence of numbers of any length (a per-joint vector,
// whose length the owner checks against its joint count).
template <>
struct ValueCodec<Eigen::VectorXd> {
  static void read(const ReadContext& ctx, const YAML::Node& n, Eigen::VectorXd& v, const FieldMeta& m) {
    if (!n.IsSequence()) throwAt(ctx, n, ctx.path + ": expected a sequence of numbers, got " + nodeKind(n));
    Eigen::VectorXd parsed(static_cast<Eigen::Index>(n.size()));
    for (std::size_t i = 0; i < n.size(); ++i)
      ValueCodec<double>::read(ctx, n[i], parsed[static_cast<Eigen::Index>(i)], m);
    v = std::move(parsed);
  }
  static std::string write(const Eigen::VectorXd& v) {
    std::string out = "[";
    for (Eigen::Index i = 0; i < v.size(); ++i) {
      if (i) out += ", ";
      out += ValueCodec<double>::write(v[i]);
    }
    return out + "]";
  }
  static std::string typeName() { return "list of number"; }
};

// std::optional<T>: `~` (null) means "not set"; the schema shows it as "none".
template <class T>
struct ValueCodec<std::optional<T>> {
  static void read(const ReadContext& ctx, const YAML::Node& n, std::optional<T>& v,
                   const FieldMeta& m) {
    if (n.IsNull()) {
      v.reset();
      return;
    }
    T parsed = v.value_or(T{});
    ValueCodec<T>::read(ctx, n, parsed, m);
    v = std::move(parsed);
  }
  static std::string write(const std::optional<T>& v) {
    return v ? ValueCodec<T>::write(*v) : std::string("~");
  }
  static std::string typeName() { return ValueCodec<T>::typeName() + " or ~"; }
};

}  // namespace pab::config
