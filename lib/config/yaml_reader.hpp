#pragma once
// Reads a YAML mapping onto a describable struct, field by field. Keys the
// mapping names override the struct's current values; keys it leaves out keep
// them (so defaults in code, a robot file, a parent experiment and --set apply
// as successive layers). Unknown keys, wrong types, out-of-range numbers and
// unknown enum names are pab::InputError at file:line:column; the reader
// goes on past each one, so one InputError lists every such error of the
// mapping, a line each, in document order (up to kMaxReportedErrors).
//
//   KeyOrigins origins;
//   readYaml(YAML::LoadFile(path), path, params, &origins);

#include <yaml-cpp/yaml.h>

#include <map>
#include <string>
#include <vector>

#include "common/input_error.hpp"
#include "config/describe.hpp"
#include "config/value_codec.hpp"

namespace pab::config {

// Dotted key path ("planner.kappa") -> where the value that is now in force
// came from. Lets later checks (required keys, names that must exist) point
// at the right line.
using KeyOrigins = std::map<std::string, SourceLocation>;

// Parses YAML text; a syntax error (also an unclosed quote, which yaml-cpp
// lets through, or a second document) becomes an InputError at its
// line:column. An empty document is an empty mapping.
YAML::Node parseYaml(const std::string& text, const std::string& file);
// The same for one value (a --set right-hand side): empty or ~ stays null.
YAML::Node parseYamlValue(const std::string& text, const std::string& file);

inline constexpr std::size_t kMaxReportedErrors = 20;

class YamlReader {
 public:
  YamlReader(std::string file, KeyOrigins* origins) : file_(std::move(file)), origins_(origins) {}

  // Applies `mapping` (a map, or null for "nothing to change") to `object`;
  // throws one InputError for all the errors found (a field in error keeps
  // its value and records no origin, the others are applied).
  template <class T>
  void read(const YAML::Node& mapping, T& object, const std::string& prefix = "") {
    {
      const DepthGuard nested(depth_);
      readMapping(mapping, object, prefix);
    }
    if (depth_ == 0) throwCollected();
  }

  // Called by describe() for each field.
  template <class T>
  void field(std::string_view name, T& value, const FieldMeta& meta = {}) {
    level_.names.emplace_back(name);
    const YAML::Node& mapping = *level_.mapping;
    const YAML::Node child = mapping[std::string(name)];
    if (!child.IsDefined()) return;
    const std::string path = level_.prefix.empty() ? std::string(name)
                                                   : level_.prefix + "." + std::string(name);
    const std::size_t errors_before = errors_.size();
    if constexpr (Describable<T, YamlReader>) {
      read(child, value, path);
    } else if constexpr (IsDescribableList<T, YamlReader>::value) {
      readList(child, value, path);
    } else {
      const ReadContext ctx{file_, path};
      try {
        ValueCodec<T>::read(ctx, child, value, meta);
      } catch (const InputError& e) {
        record(e);
      }
    }
    // An empty value ("steps:") is a null node marked where the next token
    // starts, often the next line: its errors and origin are at its key.
    const SourceLocation at = child.IsNull() ? keyLocation(mapping, name) : locate(file_, child);
    if (child.IsNull())
      for (std::size_t i = errors_before; i < errors_.size(); ++i) errors_[i].where = at;
    // A key in error is not in force: it records no origin.
    if (origins_ && errors_.size() == errors_before) (*origins_)[path] = at;
  }

  const std::string& file() const { return file_; }

 private:
  template <class T>
  void readMapping(const YAML::Node& mapping, T& object, const std::string& prefix) {
    if (mapping.IsNull()) return;
    const std::string& path = prefix.empty() ? std::string("the document") : prefix;
    if (!mapping.IsMap()) {
      collectAt(mapping, path + ": expected a mapping of keys, got " + nodeKind(mapping));
      return;
    }
    Level saved = level_;
    level_ = Level{&mapping, prefix, {}};
    visitFields(*this, object);
    rejectUnknownKeys();
    level_ = std::move(saved);
  }

  // A sequence of mappings; entry i is read onto a default element at path[i].
  template <class E>
  void readList(const YAML::Node& sequence, std::vector<E>& list, const std::string& path) {
    if (!sequence.IsSequence()) {
      collectAt(sequence, path + ": expected a sequence of mappings, got " + nodeKind(sequence));
      return;
    }
    const std::size_t errors_before = errors_.size();
    std::vector<E> parsed(sequence.size());
    for (std::size_t i = 0; i < sequence.size(); ++i) {
      const std::string entry = path + "[" + std::to_string(i) + "]";
      read(sequence[i], parsed[i], entry);
      if (origins_) (*origins_)[entry] = locate(file_, sequence[i]);
    }
    if (errors_.size() != errors_before) {
      // Not applied: neither are its entries' origins.
      if (origins_) std::erase_if(*origins_, [&](const auto& o) { return o.first.starts_with(path + "["); });
      return;
    }
    list = std::move(parsed);
  }

  struct Level {
    const YAML::Node* mapping = nullptr;
    std::string prefix;
    std::vector<std::string> names;
  };
  // Counts nested reads, also when one ends in another exception.
  struct DepthGuard {
    explicit DepthGuard(int& depth) : depth_(depth) { ++depth_; }
    ~DepthGuard() { --depth_; }
    DepthGuard(const DepthGuard&) = delete;
    DepthGuard& operator=(const DepthGuard&) = delete;
    int& depth_;
  };

  void rejectUnknownKeys();
  // Records an error (each of its entries), or one at `node`, and goes on.
  void record(const InputError& e);
  void collectAt(const YAML::Node& node, const std::string& why);
  // Where `name` is written as a key of `mapping`.
  SourceLocation keyLocation(const YAML::Node& mapping, std::string_view name) const;
  // At the end of the outermost read: every recorded error in one InputError.
  void throwCollected();

  std::string file_;
  KeyOrigins* origins_;
  Level level_;
  int depth_ = 0;
  std::vector<InputError::Entry> errors_;
};

template <class T>
void readYaml(const YAML::Node& mapping, const std::string& file, T& object,
              KeyOrigins* origins = nullptr) {
  YamlReader reader(file, origins);
  reader.read(mapping, object);
}

// Every field marked `required` that no layer has set, as the dotted path of
// the first one found, or "" when all are present.
class RequiredFinder {
 public:
  explicit RequiredFinder(const KeyOrigins& origins) : origins_(origins) {}
  template <class T>
  void field(std::string_view name, T& value, const FieldMeta& meta = {}) {
    const std::string path = prefix_.empty() ? std::string(name) : prefix_ + "." + std::string(name);
    if constexpr (Describable<T, RequiredFinder>) {
      const std::string saved = prefix_;
      prefix_ = path;
      visitFields(*this, value);
      prefix_ = saved;
    } else if constexpr (IsDescribableList<T, RequiredFinder>::value) {
      // Entries are read whole from one layer: their required keys are the
      // reader's business, not a later layer's.
    } else {
      if (meta.required && missing_.empty() && !origins_.contains(path)) missing_ = path;
    }
  }
  const std::string& missing() const { return missing_; }

 private:
  const KeyOrigins& origins_;
  std::string prefix_;
  std::string missing_;
};

// Throws "missing required key" at `where` if a required field was never set.
template <class T>
void requireKeys(T& object, const KeyOrigins& origins, const SourceLocation& where) {
  RequiredFinder finder(origins);
  visitFields(finder, object);
  if (!finder.missing().empty())
    throw InputError(where, "missing required key '" + finder.missing() + "'");
}

}  // namespace pab::config
