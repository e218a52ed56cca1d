#pragma once
// Prints a describable struct as block YAML, every field with its unit and
// documentation as a comment. Numbers use the shortest text that reads back to
// the same double, so reading the output again gives an identical struct.

#include <string>

#include "config/describe.hpp"
#include "config/value_codec.hpp"

namespace pab::config {

class YamlWriter {
 public:
  explicit YamlWriter(bool comments = true, int indent = 0) : comments_(comments), indent_(indent) {}

  template <class T>
  void field(std::string_view name, T& value, const FieldMeta& meta = {}) {
    const std::string pad(static_cast<std::size_t>(indent_), ' ');
    if constexpr (Describable<T, YamlWriter>) {
      out_ += pad + std::string(name) + ":";
      if (comments_ && !meta.doc.empty()) out_ += "  # " + std::string(meta.doc);
      out_ += "\n";
      YamlWriter nested(comments_, indent_ + 2);
      visitFields(nested, value);
      out_ += nested.text();
    } else if constexpr (IsDescribableList<T, YamlWriter>::value) {
      // Block sequence of mappings: each entry's fields two deeper, the first
      // one after "- ".
      out_ += pad + std::string(name) + ":" + (value.empty() ? " []" : "");
      if (comments_ && !meta.doc.empty()) out_ += "  # " + std::string(meta.doc);
      out_ += "\n";
      for (auto& entry : value) {
        YamlWriter nested(comments_, indent_ + 4);
        visitFields(nested, entry);
        std::string text = nested.text();
        text.replace(0, static_cast<std::size_t>(indent_ + 4), pad + "  - ");
        out_ += text;
      }
    } else {
      std::string line = pad + std::string(name) + ": " + ValueCodec<T>::write(value);
      if (comments_) {
        std::string comment;
        if (!meta.unit.empty() && meta.unit != "-") comment = "[" + std::string(meta.unit) + "] ";
        comment += std::string(meta.doc);
        if (!comment.empty()) line += "  # " + comment;
      }
      out_ += line + "\n";
    }
  }

  const std::string& text() const { return out_; }

 private:
  bool comments_;
  int indent_;
  std::string out_;
};

// describe() takes a mutable reference by design (one field list for reading
// and writing); writing does not modify the object.
template <class T>
std::string toYaml(const T& object, bool comments = true) {
  YamlWriter writer(comments);
  visitFields(writer, const_cast<T&>(object));
  return writer.text();
}

}  // namespace pab::config
