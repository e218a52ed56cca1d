#pragma once
// Typed configuration, after Drake's Serialize(Archive*): a parameter struct
// lists its fields once, with unit, range and documentation, and the same
// list drives YAML loading (config/yaml_reader.hpp), printing
// (config/yaml_writer.hpp) and the schema tables of the documentation
// (config/schema.hpp).
//
//   struct SwingParams {
//     double height = 0.1;  // facts file: swing height 0.1 m
//     template <class Visitor> void describe(Visitor& v) {
//       v.field("height", height, {.unit = "m", .doc = "apex above the ground",
//                                  .min = 0.0, .max = 0.5});
//     }
//   };
//
// A struct that cannot be edited (another component's) gets a free function
// `template <class V> void describe(V& v, Struct& s)` in its namespace, found by
// argument-dependent lookup.
//
// Field types: bool, integers, double, std::string, enums (with an
// `enumEntries(E)` function, see below), std::array<double, N>, Eigen
// vectors (fixed size, or VectorXd of any length), std::vector of scalars, std::optional of any of these,
// nested structs that are themselves describable, and std::vector of such
// structs (a YAML sequence of mappings; a list given in a layer replaces the
// whole list, each entry starting from the element type's defaults).

#include <optional>
#include <vector>
#include <span>
#include <string_view>
#include <type_traits>

namespace pab::config {

struct FieldMeta {
  std::string_view unit{};  // SI unit, "" for dimensionless, "-" for not a quantity
  std::string_view doc{};   // one line: what it is and where the default comes from
  std::optional<double> min{};  // inclusive lower bound (element-wise for vectors)
  std::optional<double> max{};  // inclusive upper bound
  bool min_exclusive = false;  // makes `min` a strict bound (e.g. a positive time)
  bool required = false;       // must be given by some layer (file, parent, --set)
  // A statistic over the steps after the first skip_steps (an expectation
  // on it needs steps left after the skip).
  bool after_skip = false;
};

// Enums are written as names. Provide, in the enum's namespace:
//   constexpr std::span<const pab::config::EnumEntry<Mode>> enumEntries(Mode);
template <class E>
struct EnumEntry {
  E value;
  std::string_view name;
};

template <class E>
concept NamedEnum = std::is_enum_v<E> && requires(E e) {
  { enumEntries(e) } -> std::convertible_to<std::span<const EnumEntry<E>>>;
};

template <class T, class V>
concept MemberDescribable = requires(T& t, V& v) { t.describe(v); };

template <class T, class V>
concept FreeDescribable = requires(T& t, V& v) { describe(v, t); };

// A describable struct, for any visitor type V.
template <class T, class V>
concept Describable = MemberDescribable<T, V> || FreeDescribable<T, V>;

// std::vector of a describable struct, for visitor type V.
template <class T, class V>
struct IsDescribableList : std::false_type {};
template <class E, class A, class V>
struct IsDescribableList<std::vector<E, A>, V> : std::bool_constant<Describable<E, V>> {};

// Calls the struct's field list with visitor `v`.
template <class V, class T>
void visitFields(V& v, T& object) {
  if constexpr (MemberDescribable<T, V>) {
    object.describe(v);
  } else {
    describe(v, object);
  }
}

template <class E>
std::optional<std::string_view> enumName(E value) {
  for (const auto& entry : enumEntries(value))
    if (entry.value == value) return entry.name;
  return std::nullopt;
}

}  // namespace pab::config
