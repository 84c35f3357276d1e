// dusk schema [--markdown]: the generator parameter reference, from the registry itself.
#include "dusk/gen/registry.h"
#include "commands.h"

namespace dusk::cli {

void addSchemaCommand(CLI::App& app, SchemaOptions& options) {
  CLI::App* cmd = app.add_subcommand("schema", "print every generator's parameters (JSON with --json, Markdown with --markdown)");
  cmd->add_flag("--markdown", options.markdown, "Markdown tables, as in docs/config.md");
}

int runSchema(const GlobalOptions& global, const SchemaOptions& options) {
  if (options.markdown && !global.json) {
    std::fputs(gen::schemaMarkdown().c_str(), stdout);
  } else {
    std::fputs((gen::schemaJson().dump(2) + "\n").c_str(), stdout);
  }
  return 0;
}

}  // namespace dusk::cli
