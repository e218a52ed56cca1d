#include "backends/expectation_scope.hpp"

#include <algorithm>
#include <optional>
#include <vector>

namespace pab::runner {

namespace {

// The expect: keys an experiment sets, in schema order.
struct SetExpectations {
  std::vector<std::string> keys;
  template <class T>
  void field(const char* name, std::optional<T>& value, const config::FieldMeta&) {
    if (value) keys.emplace_back(name);
  }
};

}  // namespace

void requireCheckableExpectations(const Experiment& experiment, const std::map<std::string, SourceLocation>& origins,
                                  std::string_view backend, std::span<const std::string_view> checkable,
                                  std::string_view why) {
  SetExpectations set;
  Expectations expect = experiment.expect;
  expect.describe(set);
  for (const std::string& key : set.keys) {
    if (std::find(checkable.begin(), checkable.end(), key) != checkable.end()) continue;
    std::string list;
    for (std::string_view ok : checkable) list += (list.empty() ? "expect." : ", expect.") + std::string(ok);
    const SourceLocation top = originOf(origins, "backend", {});
    throw InputError(originOf(origins, "expect." + key, originOf(origins, "expect", top)),
                     "backend " + std::string(backend) + " cannot check expect." + key + ": " + std::string(why) +
                         " (backend " + std::string(backend) + " checks " + list + ")");
  }
}

}  // namespace pab::runner
