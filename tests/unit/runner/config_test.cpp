// The strict reader, one test per class of bad input, each asserting the
// file:line:column it reports; and the writer's round trip.
#include <gtest/gtest.h>

#include <algorithm>
#include <string>
#include <vector>

#include "config/did_you_mean.hpp"
#include "config/overrides.hpp"
#include "config/schema.hpp"
#include "config/yaml_reader.hpp"
#include "config/yaml_writer.hpp"

namespace {

using pab::InputError;
namespace config = pab::config;

enum class Mode { slow, fast };
constexpr std::array<config::EnumEntry<Mode>, 2> kModes{{{Mode::slow, "slow"}, {Mode::fast, "fast"}}};
constexpr std::span<const config::EnumEntry<Mode>> enumEntries(Mode) { return kModes; }

struct Inner {
  double gain = 2.0;
  std::array<double, 2> pair{0.5, -0.5};
  template <class V>
  void describe(V& v) {
    v.field("gain", gain, {.unit = "N/m", .doc = "spring", .min = 0.0, .max = 10.0});
    v.field("pair", pair, {.unit = "m", .min = -1.0, .max = 1.0});
  }
};

struct Params {
  std::string name;
  int count = 3;
  double rate = 100.0;
  bool enabled = true;
  Mode mode = Mode::slow;
  std::optional<double> limit;
  std::vector<std::string> tags{"a"};
  Inner inner;
  template <class V>
  void describe(V& v) {
    v.field("name", name, {.unit = "-", .required = true});
    v.field("count", count, {.min = 1.0, .max = 10.0});
    v.field("rate", rate, {.unit = "Hz", .min = 0.0, .min_exclusive = true});
    v.field("enabled", enabled);
    v.field("mode", mode);
    v.field("limit", limit, {.unit = "m", .min = 0.0});
    v.field("tags", tags);
    v.field("inner", inner, {.doc = "nested"});
  }
};

Params load(const std::string& text, config::KeyOrigins* origins = nullptr) {
  Params p;
  config::readYaml(config::parseYaml(text, "t.yaml"), "t.yaml", p, origins);
  return p;
}

// Runs `f`, expects an InputError, returns it.
template <class F>
InputError errorOf(F&& f) {
  try {
    f();
  } catch (const InputError& e) {
    return e;
  }
  ADD_FAILURE() << "no InputError";
  return InputError({}, "none");
}

TEST(ConfigReader, AppliesNamedKeysAndKeepsTheRest) {
  const Params p = load("name: x\ncount: 7\ninner: {gain: 4.5}\nmode: fast\nlimit: 0.25\n");
  EXPECT_EQ(p.name, "x");
  EXPECT_EQ(p.count, 7);
  EXPECT_EQ(p.rate, 100.0);
  EXPECT_EQ(p.inner.gain, 4.5);
  EXPECT_EQ(p.inner.pair[0], 0.5);
  EXPECT_EQ(p.mode, Mode::fast);
  ASSERT_TRUE(p.limit.has_value());
  EXPECT_EQ(*p.limit, 0.25);
}

// "count:" with nothing after it is a null node that yaml-cpp marks where
// the next token starts: the error is at the key's line, not the next one.
TEST(ConfigReader, EmptyValueIsReportedAtItsKey) {
  const auto e = errorOf([] { load("name: x\ncount:\nrate: 5\n"); });
  EXPECT_EQ(e.where().line, 2);
  EXPECT_EQ(e.where().column, 1);
  EXPECT_EQ(e.reason(), "count: expected an integer, got nothing (null)");
  const auto nested = errorOf([] { load("name: x\ninner:\n  gain:\n\nrate: 5\n"); });
  EXPECT_EQ(nested.where().line, 3);
  EXPECT_EQ(nested.where().column, 3);
}

TEST(ConfigReader, SyntaxErrorHasLineAndColumn) {
  const auto e = errorOf([] { load("name: x\ncount: [1, 2\n"); });
  EXPECT_EQ(e.where().file, "t.yaml");
  EXPECT_EQ(e.where().line, 3);  // yaml-cpp reports the unterminated flow sequence at the end
  EXPECT_NE(e.reason().find("YAML syntax error"), std::string::npos);
}

TEST(ConfigReader, UnclosedQuoteIsASyntaxErrorWhereItOpens) {
  // yaml-cpp by itself takes the rest of the file into the string (and the
  // keys after it with it); a YAML parser must reject the file.
  const auto e = errorOf([] { load("name: \"forgot to close\ncount: 3\n"); });
  EXPECT_EQ(e.where().line, 1);
  EXPECT_EQ(e.where().column, 7);
  EXPECT_EQ(e.reason(), "YAML syntax error: the double-quoted string starting here is never closed");
  const auto single = errorOf([] { load("count: 3\nname: 'x\n"); });
  EXPECT_EQ(single.where().line, 2);
  EXPECT_NE(single.reason().find("single-quoted string starting here is never closed"), std::string::npos);
  // Escaped quotes inside closed strings are not their end.
  EXPECT_EQ(load("name: 'it''s'\ncount: 3\n").name, "it's");
  const Params escaped = load("name: \"a \\\" b\"\ncount: 2\n");
  EXPECT_EQ(escaped.name, "a \" b");
  EXPECT_EQ(escaped.count, 2);
}

TEST(ConfigReader, ATabInTheIndentationIsNamed) {
  const auto e = errorOf([] { load("name: x\ninner:\n\tgain: 1\n"); });
  EXPECT_EQ(e.where().line, 3);
  EXPECT_NE(e.reason().find("(a tab in the indentation of line 3: YAML indents with spaces only)"), std::string::npos)
      << e.reason();
  EXPECT_EQ(errorOf([] { load("name: x\ncount: [1, 2\n"); }).reason().find("tab"), std::string::npos);
}

TEST(ConfigReader, ASecondDocumentIsRejectedNotIgnored) {
  const auto e = errorOf([] { load("name: x\n---\ncount: 5\n"); });
  EXPECT_EQ(e.where().line, 3);
  EXPECT_EQ(e.reason(), "a second YAML document ('---'): pab reads one document per file");
  EXPECT_EQ(load("---\nname: x\n").name, "x");  // one document, marked, is fine
}

TEST(ConfigReader, UnknownKeySuggestsTheClosest) {
  const auto e = errorOf([] { load("name: x\ninner:\n  gian: 1\n"); });
  EXPECT_EQ(e.where().line, 3);
  EXPECT_EQ(e.where().column, 3);
  EXPECT_EQ(e.reason(), "unknown key 'gian' in 'inner' (did you mean 'gain'?)");
}

TEST(ConfigReader, UnknownKeyWithoutNeighbourListsTheKeys) {
  const auto e = errorOf([] { load("zzzzzzzz: 1\n"); });
  EXPECT_NE(e.reason().find("expected one of: name, count, rate"), std::string::npos) << e.reason();
}

TEST(ConfigReader, WrongTypeSaysWhatWasExpected) {
  auto e = errorOf([] { load("count: many\n"); });
  EXPECT_EQ(e.where().line, 1);
  EXPECT_EQ(e.where().column, 8);
  EXPECT_EQ(e.reason(), "count: expected an integer, got 'many'");
  e = errorOf([] { load("inner:\n  pair: [1, 2, 3]\n"); });
  EXPECT_EQ(e.where().line, 2);
  EXPECT_EQ(e.reason(), "inner.pair: expected a sequence of 2 numbers, got a sequence of 3");
  e = errorOf([] { load("enabled: 1\n"); });
  EXPECT_EQ(e.reason(), "enabled: expected true or false, got '1'");
  e = errorOf([] { load("count: 2.5\n"); });
  EXPECT_EQ(e.reason(), "count: expected an integer, got '2.5'");
  e = errorOf([] { load("inner: 3\n"); });
  EXPECT_EQ(e.reason(), "inner: expected a mapping of keys, got '3'");
}

TEST(ConfigReader, OutOfRangeNamesTheRange) {
  auto e = errorOf([] { load("inner:\n  gain: 11\n"); });
  EXPECT_EQ(e.where().line, 2);
  EXPECT_EQ(e.where().column, 9);
  EXPECT_EQ(e.reason(), "inner.gain = 11 N/m is out of range [0, 10]");
  e = errorOf([] { load("rate: 0\n"); });  // exclusive bound
  EXPECT_EQ(e.reason(), "rate = 0 Hz is out of range (0, inf)");
  e = errorOf([] { load("inner: {pair: [0, 1.5]}\n"); });
  EXPECT_EQ(e.reason(), "inner.pair = 1.5 m is out of range [-1, 1]");
}

// Past the C++ type's range too, the range said is the schema's.
TEST(ConfigReader, IntegerPastItsTypeNamesTheSchemasRange) {
  auto e = errorOf([] { load("count: 99999999999999999999\n"); });
  EXPECT_EQ(e.where().line, 1);
  EXPECT_EQ(e.where().column, 8);
  EXPECT_EQ(e.reason(), "count = 99999999999999999999 is out of range [1, 10]");
  e = errorOf([] { load("count: -99999999999999999999\n"); });
  EXPECT_EQ(e.reason(), "count = -99999999999999999999 is out of range [1, 10]");
}

// One sign: "+-0.5" is not -0.5 (from_chars, after the '+' is skipped, would
// take the '-').
TEST(ConfigReader, ASignAfterAPlusIsNotANumber) {
  auto e = errorOf([] { load("name: x\nrate: +-0.5\n"); });
  EXPECT_EQ(e.where().line, 2);
  EXPECT_EQ(e.where().column, 7);
  EXPECT_EQ(e.reason(), "rate: expected a number, got '+-0.5'");
  e = errorOf([] { load("name: x\nrate: ++2\n"); });
  EXPECT_EQ(e.reason(), "rate: expected a number, got '++2'");
  e = errorOf([] { load("name: x\ncount: +-5\n"); });
  EXPECT_EQ(e.reason(), "count: expected an integer, got '+-5'");
  e = errorOf([] { load("name: x\ninner: {pair: [+-0.5, 0]}\n"); });
  EXPECT_EQ(e.reason(), "inner.pair: expected a number, got '+-0.5'");
  const Params p = load("name: x\nrate: +2.5\ncount: +4\n");
  EXPECT_EQ(p.rate, 2.5);
  EXPECT_EQ(p.count, 4);
}

// A well-formed number a double cannot hold is out of range, not "not a number".
TEST(ConfigReader, ANumberPastADoubleIsOutOfRange) {
  auto e = errorOf([] { load("name: x\nrate: 1e400\n"); });
  EXPECT_EQ(e.where().line, 2);
  EXPECT_EQ(e.where().column, 7);
  EXPECT_EQ(e.reason(), "rate = 1e400 is out of the range of a double (larger in magnitude than 1.8e308)");
  e = errorOf([] { load("name: x\ninner: {pair: [-1e400, 0]}\n"); });
  EXPECT_EQ(e.reason(), "inner.pair = -1e400 is out of the range of a double (larger in magnitude than 1.8e308)");
  e = errorOf([] { load("name: x\nlimit: 1e-400\n"); });
  EXPECT_EQ(e.reason(),
            "limit = 1e-400 is out of the range of a double (closer to 0 than 4.9e-324, the smallest double above 0; "
            "write 0 for zero)");
  EXPECT_EQ(*load("name: x\nlimit: 1e-310\n").limit, 1e-310);  // subnormal: representable
}

// A quoted scalar is a string in YAML: not a number, an integer or true/false.
TEST(ConfigReader, QuotedScalarIsNotANumberOrABool) {
  auto e = errorOf([] { load("count: '7'\n"); });
  EXPECT_EQ(e.where().line, 1);
  EXPECT_EQ(e.where().column, 8);
  EXPECT_EQ(e.reason(), "count: expected an integer, got the quoted string '7' (a number or true/false is written "
                        "without quotes)");
  e = errorOf([] { load("rate: \"2.5\"\n"); });
  EXPECT_EQ(e.reason(), "rate: expected a number, got the quoted string '2.5' (a number or true/false is written "
                        "without quotes)");
  e = errorOf([] { load("enabled: 'true'\n"); });
  EXPECT_EQ(e.reason(), "enabled: expected true or false, got the quoted string 'true' (a number or true/false is "
                        "written without quotes)");
  e = errorOf([] { load("inner: {pair: [0, '1']}\n"); });
  EXPECT_NE(e.reason().find("inner.pair: expected a number, got the quoted string '1'"), std::string::npos) << e.reason();
  // Plain, they read; a quoted string where a string is expected is a string.
  const Params p = load("name: '7'\ncount: 7\nrate: 2.5\nenabled: true\n");
  EXPECT_EQ(p.name, "7");
  EXPECT_EQ(p.count, 7);
  EXPECT_TRUE(p.enabled);
}

TEST(ConfigReader, UnknownEnumListsTheAllowedValues) {
  const auto e = errorOf([] { load("mode: fsat\n"); });
  EXPECT_EQ(e.where().line, 1);
  EXPECT_EQ(e.where().column, 7);
  EXPECT_EQ(e.reason(), "unknown value 'fsat' for mode; allowed: slow, fast (did you mean 'fast'?)");
}

TEST(ConfigReader, MissingRequiredKeyIsReported) {
  config::KeyOrigins origins;
  Params p = load("count: 2\n", &origins);
  const auto e = errorOf([&] { config::requireKeys(p, origins, {"t.yaml", 1, 1}); });
  EXPECT_EQ(e.reason(), "missing required key 'name'");
  origins.clear();
  p = load("name: y\n", &origins);
  EXPECT_NO_THROW(config::requireKeys(p, origins, {"t.yaml", 1, 1}));
  EXPECT_EQ(origins.at("name").line, 1);
}

TEST(ConfigReader, DuplicateKeyIsAnError) {
  const auto e = errorOf([] { load("count: 2\ncount: 3\n"); });
  EXPECT_EQ(e.where().line, 2);
  EXPECT_EQ(e.reason(), "duplicate key 'count'");
}

// One InputError carries every schema error of the file, a line each in
// document order, the first being the error's own location.
TEST(ConfigReader, EveryErrorOfTheFileIsReportedInDocumentOrder) {
  const InputError e = errorOf([] {
    load("name: x\n"
         "inner:\n"
         "  gain: 20\n"      // line 3: out of range
         "  pear: [0, 0]\n"  // line 4: unknown key
         "count: many\n"     // line 5: wrong type
         "mode: medium\n");  // line 6: unknown enum value
  });
  EXPECT_EQ(e.where().line, 3);
  const std::string what = e.what();
  std::vector<std::string> lines;
  for (std::size_t start = 0, end; start <= what.size(); start = end + 1) {
    end = std::min(what.find('\n', start), what.size());
    lines.push_back(what.substr(start, end - start));
  }
  ASSERT_EQ(lines.size(), 4u) << what;
  EXPECT_EQ(lines[0].rfind("t.yaml:3:", 0), 0u) << lines[0];
  EXPECT_NE(lines[0].find("inner.gain"), std::string::npos) << lines[0];
  EXPECT_EQ(lines[1].rfind("t.yaml:4:3: unknown key 'pear'", 0), 0u) << lines[1];
  EXPECT_EQ(lines[2].rfind("t.yaml:5:", 0), 0u) << lines[2];
  EXPECT_NE(lines[2].find("count"), std::string::npos) << lines[2];
  EXPECT_EQ(lines[3].rfind("t.yaml:6:", 0), 0u) << lines[3];
  EXPECT_NE(lines[3].find("medium"), std::string::npos) << lines[3];
}

// A key in error changes nothing: its value stays the one in force and it
// records no origin; the file's valid keys still apply.
TEST(ConfigReader, AKeyInErrorKeepsItsValueAndRecordsNoOrigin) {
  Params p;
  config::KeyOrigins origins;
  EXPECT_THROW(config::readYaml(config::parseYaml("count: 99\nrate: 5\ninner: {gain: 20}\n", "t.yaml"), "t.yaml", p,
                                &origins),
               InputError);
  EXPECT_EQ(p.count, 3);          // out of [1, 10]: the default stays
  EXPECT_DOUBLE_EQ(p.inner.gain, 2.0);
  EXPECT_DOUBLE_EQ(p.rate, 5.0);  // valid: applied
  EXPECT_FALSE(origins.contains("count"));
  EXPECT_FALSE(origins.contains("inner.gain"));
  EXPECT_TRUE(origins.contains("rate"));
}

TEST(ConfigReader, ErrorsPastTheReportedNumberAreCounted) {
  std::string text = "name: x\n";
  const std::size_t unknown = config::kMaxReportedErrors + 5;
  for (std::size_t i = 0; i < unknown; ++i) text += "typo" + std::to_string(i) + ": 1\n";
  const std::string what = errorOf([&] { load(text); }).what();
  EXPECT_EQ(std::count(what.begin(), what.end(), '\n'), static_cast<long>(config::kMaxReportedErrors)) << what;
  EXPECT_NE(what.find("(5 more errors not shown)"), std::string::npos) << what;
}

TEST(ConfigWriter, OutputReadsBackToTheSameValues) {
  Params p;
  p.name = "needs quoting: yes";
  p.count = 9;
  p.rate = 0.1 + 0.2;  // not representable in few digits
  p.enabled = false;
  p.mode = Mode::fast;
  p.limit = 1e-300;
  p.tags = {"x", "true", "1.5"};
  p.inner.gain = 1.0 / 3.0;
  p.inner.pair = {-0.0, 0.7};
  const std::string text = config::toYaml(p);
  const Params q = load(text);
  EXPECT_EQ(q.name, p.name);
  EXPECT_EQ(q.count, p.count);
  EXPECT_EQ(q.rate, p.rate);  // exact: shortest round-trip formatting
  EXPECT_EQ(q.enabled, p.enabled);
  EXPECT_EQ(q.mode, p.mode);
  EXPECT_EQ(q.limit, p.limit);
  EXPECT_EQ(q.tags, p.tags);
  EXPECT_EQ(q.inner.gain, p.inner.gain);
  EXPECT_EQ(q.inner.pair, p.inner.pair);
  EXPECT_NE(text.find("gain: 0.3333333333333333  # [N/m] spring"), std::string::npos) << text;
}

TEST(ConfigOverride, SetBecomesANestedLayerValidatedLikeAFile) {
  const auto o = config::parseOverride("inner.pair=[0.1,0.2]");
  Params p;
  config::readYaml(o.layer, "--set " + o.text, p);
  EXPECT_EQ(p.inner.pair[0], 0.1);
  EXPECT_EQ(p.inner.pair[1], 0.2);
  const auto e = errorOf([] {
    const auto bad = config::parseOverride("inner.gian=1");
    Params q;
    config::readYaml(bad.layer, "--set " + bad.text, q);
  });
  EXPECT_EQ(e.reason(), "unknown key 'gian' in 'inner' (did you mean 'gain'?)");
  EXPECT_EQ(e.where().file, "--set inner.gian=1");
  // ~ and null unset a key (the experiments README's "~ for unset").
  for (const char* unset : {"limit=~", "limit=null"}) {
    Params q = load("name: x\nlimit: 0.5\n");
    const auto layer = config::parseOverride(unset);
    config::readYaml(layer.layer, std::string("--set ") + unset, q);
    EXPECT_FALSE(q.limit.has_value()) << unset;
  }
  EXPECT_THROW(config::parseOverride("name=\"open"), InputError);
  EXPECT_THROW(config::parseOverride("novalue"), InputError);
  EXPECT_THROW(config::parseOverride("a..b=1"), InputError);
  EXPECT_THROW(config::parseOverride("a=[1,"), InputError);
}

// Nothing after '=' is a missing value (`~` unsets), for a key and for a
// section, where a null would have changed nothing without a word.
TEST(ConfigOverride, AnEmptyValueIsMissingNotUnset) {
  auto e = errorOf([] { config::parseOverride("limit="); });
  EXPECT_EQ(e.where().file, "--set limit=");
  EXPECT_EQ(e.reason(), "no value after '=' in 'limit=' (write limit=~ to unset the key)");
  e = errorOf([] { config::parseOverride("inner= "); });
  EXPECT_EQ(e.reason(), "no value after '=' in 'inner= ' (write inner=~ to unset the key)");
}

// yaml-cpp starts a second document after a complete flow value; without a
// '---' the message says what it is.
TEST(ConfigOverride, TextAfterTheValueIsNamedNotASecondDocument) {
  auto e = errorOf([] { config::parseOverride("inner.pair=[0.1, 0.1]extra"); });
  EXPECT_EQ(e.where().file, "--set inner.pair=[0.1, 0.1]extra");
  EXPECT_EQ(e.where().line, 1);
  EXPECT_EQ(e.where().column, 11);
  EXPECT_EQ(e.reason(), "text after the value: 'extra'");
  e = errorOf([] { config::parseOverride("inner={gain: 1} more words"); });
  EXPECT_EQ(e.where().column, 11);
  EXPECT_EQ(e.reason(), "text after the value: 'more words'");
}

TEST(DidYouMean, EditDistanceMatchesHandCounts) {
  EXPECT_EQ(config::editDistance("kitten", "sitting"), 3u);
  EXPECT_EQ(config::editDistance("", "abc"), 3u);
  EXPECT_EQ(config::editDistance("kappa", "kapa"), 1u);
  EXPECT_EQ(config::editDistance("gian", "gain"), 1u);  // one transposition
  EXPECT_EQ(config::editDistance("ca", "abc"), 3u);     // OSA, not full Damerau (2)
  const std::vector<std::string> names{"kappa", "t_prime", "height"};
  EXPECT_EQ(config::closestMatch("kapa", names), "kappa");
  EXPECT_EQ(config::closestMatch("weight", names), "height");
  EXPECT_FALSE(config::closestMatch("zzz", names).has_value());
}

TEST(Schema, RowsCarryTypeUnitDefaultAndRange) {
  const auto rows = config::schemaOf(Params{});
  ASSERT_EQ(rows.size(), 10u);  // 7 fields + the section + its 2 fields
  EXPECT_EQ(rows[0].key, "name");
  EXPECT_TRUE(rows[0].required);
  EXPECT_EQ(rows[4].type, "one of: slow, fast");
  EXPECT_EQ(rows[8].key, "inner.gain");
  EXPECT_EQ(rows[8].allowed, "[0, 10]");
  EXPECT_EQ(rows[9].type, "[2 x number]");
  EXPECT_EQ(rows[9].default_value, "[0.5, -0.5]");
}

// Lists of mappings (a robot's contact boxes, occlusion windows, mismatched
// links): each entry starts from the element's defaults, a layer replaces the
// whole list, an entry's errors name path[i], and the writer's block sequence
// reads back.
struct Box {
  std::string link;
  double size = 1.0;
  Inner inner;
  template <class V>
  void describe(V& v) {
    v.field("link", link, {.unit = "-", .doc = "link"});
    v.field("size", size, {.unit = "m", .doc = "edge", .min = 0.0, .min_exclusive = true});
    v.field("inner", inner, {.doc = "nested"});
  }
};

struct WithBoxes {
  double scale = 1.0;
  std::vector<Box> boxes{{"body", 0.3, {}}};
  template <class V>
  void describe(V& v) {
    v.field("scale", scale);
    v.field("boxes", boxes, {.doc = "extra boxes"});
  }
};

WithBoxes loadBoxes(const std::string& text, config::KeyOrigins* origins = nullptr) {
  WithBoxes w;
  config::readYaml(config::parseYaml(text, "b.yaml"), "b.yaml", w, origins);
  return w;
}

TEST(ConfigList, EntriesStartFromTheDefaultsAndReplaceTheList) {
  config::KeyOrigins origins;
  const WithBoxes w = loadBoxes("boxes:\n  - link: a\n  - link: b\n    size: 2.5\n    inner: {gain: 3}\n", &origins);
  ASSERT_EQ(w.boxes.size(), 2u);
  EXPECT_EQ(w.boxes[0].link, "a");
  EXPECT_EQ(w.boxes[0].size, 1.0);  // the element default, not the old entry's 0.3
  EXPECT_EQ(w.boxes[1].size, 2.5);
  EXPECT_EQ(w.boxes[1].inner.gain, 3.0);
  EXPECT_EQ(w.boxes[1].inner.pair[1], -0.5);
  EXPECT_EQ(origins.at("boxes[1]").line, 3);
  EXPECT_EQ(origins.at("boxes[1].size").line, 4);
  EXPECT_TRUE(loadBoxes("boxes: []\n").boxes.empty());
  EXPECT_EQ(loadBoxes("scale: 2\n").boxes.size(), 1u);  // not named: kept
}

TEST(ConfigList, ErrorsNameTheEntry) {
  auto e = errorOf([] { loadBoxes("boxes:\n  - link: a\n  - sise: 2\n"); });
  EXPECT_EQ(e.where().line, 3);
  EXPECT_EQ(e.reason(), "unknown key 'sise' in 'boxes[1]' (did you mean 'size'?)");
  e = errorOf([] { loadBoxes("boxes:\n  - size: -1\n"); });
  EXPECT_EQ(e.where().line, 2);
  EXPECT_NE(e.reason().find("boxes[0].size"), std::string::npos) << e.reason();
  e = errorOf([] { loadBoxes("boxes: {link: a}\n"); });
  EXPECT_EQ(e.reason(), "boxes: expected a sequence of mappings, got a mapping");
  e = errorOf([] { loadBoxes("boxes: [1, 2]\n"); });
  EXPECT_NE(e.reason().find("boxes[0]: expected a mapping"), std::string::npos) << e.reason();
}

TEST(ConfigList, WriterAndSchema) {
  WithBoxes w;
  w.boxes = {{"a", 0.25, {}}, {"needs: quotes", 1.0 / 3.0, {}}};
  w.boxes[1].inner.pair = {0.1, 0.2};
  const std::string text = config::toYaml(w);
  const WithBoxes r = loadBoxes(text);
  ASSERT_EQ(r.boxes.size(), 2u) << text;
  EXPECT_EQ(r.boxes[1].link, "needs: quotes");
  EXPECT_EQ(r.boxes[1].size, 1.0 / 3.0);
  EXPECT_EQ(r.boxes[1].inner.pair, w.boxes[1].inner.pair);
  EXPECT_NE(text.find("boxes:  # extra boxes\n  - link: a  # link\n    size: 0.25  # [m] edge\n"), std::string::npos)
      << text;
  WithBoxes none;
  none.boxes.clear();
  EXPECT_NE(config::toYaml(none).find("boxes: []"), std::string::npos);
  EXPECT_TRUE(loadBoxes(config::toYaml(none)).boxes.empty());

  const auto rows = config::schemaOf(WithBoxes{});
  ASSERT_EQ(rows.size(), 7u);  // scale, boxes, link, size, inner + its 2 fields
  EXPECT_EQ(rows[1].type, "list of mappings");
  EXPECT_EQ(rows[1].default_value, "1 entry");
  EXPECT_EQ(rows[2].key, "boxes[].link");
  EXPECT_EQ(rows[3].default_value, "1");  // the element type's default
  EXPECT_EQ(rows[5].key, "boxes[].inner.gain");
}

}  // namespace
