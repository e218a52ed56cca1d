#pragma once
// The schema of a describable struct as rows (key, type, unit, default,
// allowed values, doc), and as the Markdown table experiments/README.md shows.
// The table is generated from the same describe() the loader uses, so the
// documentation cannot drift from the code (`pab schema` prints it, and a test
// compares it with the README).

#include <string>
#include <vector>

#include "config/describe.hpp"
#include "config/value_codec.hpp"

namespace pab::config {

struct SchemaRow {
  std::string key;  // dotted path
  std::string type;
  std::string unit;
  std::string default_value;
  std::string allowed;  // range, or "" (enum values are in `type`)
  std::string doc;
  bool required = false;
  bool section = false;  // a nested struct: a heading row, no value
};

class SchemaCollector {
 public:
  explicit SchemaCollector(std::string prefix = "") : prefix_(std::move(prefix)) {}

  template <class T>
  void field(std::string_view name, T& value, const FieldMeta& meta = {}) {
    const std::string path = prefix_.empty() ? std::string(name) : prefix_ + "." + std::string(name);
    if constexpr (Describable<T, SchemaCollector>) {
      rows_.push_back({path, "section", "", "", "", std::string(meta.doc), false, true});
      SchemaCollector nested(path);
      visitFields(nested, value);
      for (auto& row : nested.rows_) rows_.push_back(std::move(row));
    } else if constexpr (IsDescribableList<T, SchemaCollector>::value) {
      // One row for the list (its default: the number of entries), then the
      // fields of one entry as path[].field with the element type's defaults.
      const std::size_t n = value.size();
      rows_.push_back({path, "list of mappings", "", std::to_string(n) + (n == 1 ? " entry" : " entries"), "",
                       std::string(meta.doc), meta.required, false});
      typename T::value_type element{};
      SchemaCollector nested(path + "[]");
      visitFields(nested, element);
      for (auto& row : nested.rows_) rows_.push_back(std::move(row));
    } else {
      rows_.push_back({path, ValueCodec<T>::typeName(), std::string(meta.unit),
                       ValueCodec<T>::write(value), describeRange(meta), std::string(meta.doc),
                       meta.required, false});
    }
  }

  const std::vector<SchemaRow>& rows() const { return rows_; }

 private:
  std::string prefix_;
  std::vector<SchemaRow> rows_;
};

template <class T>
std::vector<SchemaRow> schemaOf(const T& defaults) {
  SchemaCollector collector;
  visitFields(collector, const_cast<T&>(defaults));
  return collector.rows();
}

// | key | type | unit | default | allowed | description |
std::string schemaMarkdown(const std::vector<SchemaRow>& rows);

}  // namespace pab::config
