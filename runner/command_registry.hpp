#pragma once
// Subcommands of `pab` register themselves here from their own file in
// runner/commands/, so adding a command never means editing main.cpp.
//
//   namespace { pab::cli::CommandRegistration model_registration{"model", 10, &addModelCommand}; }
//
// `order` sorts the commands in --help. The registration is named after its
// command: the command files compile as unity batches (runner/CMakeLists.txt),
// where two anonymous-namespace objects of one name would collide.

#include <CLI/CLI.hpp>

#include <charconv>
#include <cstdint>
#include <functional>
#include <limits>
#include <string>
#include <vector>

namespace pab::cli {

// Adds the subcommand to `app`. Its callback returns through exitCode().
using CommandFactory = void (*)(CLI::App& app);

struct CommandEntry {
  std::string name;
  int order;
  CommandFactory add;
};

std::vector<CommandEntry>& commandRegistry();

struct CommandRegistration {
  CommandRegistration(std::string name, int order, CommandFactory add) {
    commandRegistry().push_back({std::move(name), order, add});
  }
};

// Exit status a subcommand's callback sets: 0 success, 1 a run whose
// expectations failed, 2 bad input (see common/input_error.hpp).
int& exitCode();

// The command line as typed ("pab run case2 --set 'a=[1, 2]'"), each argument
// quoted for a POSIX shell where it needs it: what run.json records, so that
// pasting it runs the same thing again.
std::string& invocation();
std::string shellQuoted(const std::string& argument);

// A --seed: digits only (CLI11 would wrap "-3" round to 2^64 - 3), at most
// the experiment key `seed`'s largest value, 2^63 - 1.
inline const CLI::Validator kWholeNumber(
    [](std::string& text) {
      const bool digits = !text.empty() && text.find_first_not_of("0123456789") == std::string::npos;
      if (!digits) return "'" + text + "' is not a whole number >= 0";
      constexpr auto largest = std::numeric_limits<std::int64_t>::max();
      std::uint64_t value = 0;
      const auto [end, error] = std::from_chars(text.data(), text.data() + text.size(), value);
      return error != std::errc() || value > static_cast<std::uint64_t>(largest)
                 ? "'" + text + "' is larger than " + std::to_string(largest) + " (2^63 - 1)"
                 : std::string();
    },
    "N");

}  // namespace pab::cli
