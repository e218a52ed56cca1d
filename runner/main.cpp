// pab: the experiment runner. Subcommands live in runner/commands/.
#include <algorithm>
#include <iostream>

#include "command_registry.hpp"
#include "common/input_error.hpp"

namespace pab::cli {

std::vector<CommandEntry>& commandRegistry() {
  static std::vector<CommandEntry> entries;
  return entries;
}

int& exitCode() {
  static int code = 0;
  return code;
}

}  // namespace pab::cli

int main(int argc, char** argv) {
  CLI::App app{"pab: whole-body control of passive-ankled bipeds (Kim et al. 2018)"};
  app.require_subcommand(1);
  auto& entries = pab::cli::commandRegistry();
  std::sort(entries.begin(), entries.end(),
            [](const auto& a, const auto& b) { return a.order < b.order; });
  for (const auto& entry : entries) entry.add(app);
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    const int code = app.exit(e);
    return code == 0 ? 0 : 2;
  } catch (const pab::InputError& e) {
    std::cerr << "pab: " << e.what() << "\n";
    return 2;
  }
  return pab::cli::exitCode();
}
