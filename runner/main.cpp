// pab: the experiment runner. Subcommands live in runner/commands/.
#include <algorithm>
#include <cctype>
#include <cstring>
#include <iostream>
#include <string>
#include <vector>

#include "command_registry.hpp"
#include "common/input_error.hpp"
#include "config/did_you_mean.hpp"

namespace pab::cli {

std::vector<CommandEntry>& commandRegistry() {
  static std::vector<CommandEntry> entries;
  return entries;
}

int& exitCode() {
  static int code = 0;
  return code;
}

std::string& invocation() {
  static std::string line;
  return line;
}

std::string shellQuoted(const std::string& argument) {
  const bool plain = !argument.empty() && std::all_of(argument.begin(), argument.end(), [](char c) {
    return std::isalnum(static_cast<unsigned char>(c)) || std::strchr("_./:=,@%+-", c) != nullptr;
  });
  if (plain) return argument;
  std::string quoted = "'";
  for (char c : argument) quoted += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return quoted + "'";
}

}  // namespace pab::cli

int main(int argc, char** argv) {
  std::string& line = pab::cli::invocation();
  line = "pab";
  for (int i = 1; i < argc; ++i) line += " " + pab::cli::shellQuoted(argv[i]);
  CLI::App app{"pab: whole-body control of passive-ankled bipeds (Kim et al. 2018)"};
  app.require_subcommand(1);
  auto& entries = pab::cli::commandRegistry();
  std::sort(entries.begin(), entries.end(),
            [](const auto& a, const auto& b) { return a.order < b.order; });
  for (const auto& entry : entries) entry.add(app);
  // Before a command, CLI11 would only say that one is required.
  if (argc > 1 && argv[1][0] == '-') {
    const std::string given = argv[1];
    const std::string flag = given.substr(0, given.find('='));
    const auto options = app.get_options();
    if (std::none_of(options.begin(), options.end(), [&](const CLI::Option* o) { return o->check_name(flag); })) {
      std::cerr << "pab: unknown option '" << flag << "'\nRun 'pab --help' for the options and commands.\n";
      return 2;
    }
  }
  // CLI11 would call an unknown command an "extra argument"; say what it is.
  if (argc > 1 && argv[1][0] != '-') {
    std::vector<std::string> names;
    for (const auto* sub : app.get_subcommands({})) names.push_back(sub->get_name());
    if (std::find(names.begin(), names.end(), argv[1]) == names.end()) {
      std::cerr << "pab: unknown command '" << argv[1] << "'"
                << pab::config::suggestionSuffix(argv[1], names) << "\n"
                << "Run 'pab --help' for the commands.\n";
      return 2;
    }
    // The same one level down (`pab analyze foo`), where CLI11 would only say
    // that a subcommand is required.
    const CLI::App* command = app.get_subcommand(argv[1]);
    std::vector<std::string> subs;
    for (const auto* sub : command->get_subcommands({})) subs.push_back(sub->get_name());
    if (!subs.empty() && argc > 2 && argv[2][0] != '-' &&
        std::find(subs.begin(), subs.end(), argv[2]) == subs.end()) {
      std::cerr << "pab: unknown " << argv[1] << " subcommand '" << argv[2] << "'"
                << pab::config::suggestionSuffix(argv[2], subs) << "\nRun 'pab " << argv[1] << " --help' for them.\n";
      return 2;
    }
  }
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    const int code = app.exit(e);
    return code == 0 ? 0 : 2;
  } catch (const pab::InputError& e) {
    // One line per error (a file's schema errors come together).
    std::string message = e.what();
    for (std::size_t at = message.find('\n'); at != std::string::npos; at = message.find('\n', at + 1))
      message.insert(at + 1, "pab: ");
    std::cerr << "pab: " << message << "\n";
    return 2;
  } catch (const std::exception& e) {
    std::cerr << "pab: error: " << e.what() << "\n";
    return 1;
  }
  return pab::cli::exitCode();
}
