// `pab schema [experiment|robot]`: the Markdown schema tables of
// experiments/README.md, generated from the code's field lists.
#include <iostream>

#include "command_registry.hpp"
#include "experiment_loader.hpp"

namespace {

void addSchemaCommand(CLI::App& app) {
  auto which = std::make_shared<std::string>("experiment");
  auto* cmd = app.add_subcommand("schema", "Print the experiment or robot file schema (Markdown)");
  cmd->add_option("kind", *which, "experiment or robot")->check(CLI::IsMember({"experiment", "robot"}));
  cmd->callback([which] {
    std::cout << (*which == "robot" ? pab::runner::robotSchemaMarkdown()
                                    : pab::runner::experimentSchemaMarkdown());
  });
}

pab::cli::CommandRegistration schema_registration{"schema", 60, &addSchemaCommand};

}  // namespace
