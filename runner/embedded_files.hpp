#pragma once
// Files compiled into the binary (experiments/*.yaml, robots/*/robot.yaml and
// the robots' URDFs), keyed by their path in the source tree, e.g.
// "experiments/lip-case1.yaml". Regenerated whenever one of them changes.

#include <optional>
#include <span>
#include <string_view>

namespace pab::runner {

struct EmbeddedFile {
  std::string_view path;
  std::string_view content;
};

std::span<const EmbeddedFile> embeddedFiles();

inline std::optional<std::string_view> embeddedFile(std::string_view path) {
  for (const auto& file : embeddedFiles())
    if (file.path == path) return file.content;
  return std::nullopt;
}

}  // namespace pab::runner
