// dusk schema [--markdown | --json]: the reference of every scene key (docs/config.md), or the
// JSON Schema of the scene file, from the declarations in the code.
#include "commands.h"

namespace dusk::cli {

void addSchemaCommand(CLI::App& app, SchemaOptions& options) {
  CLI::App* cmd = app.add_subcommand("schema", "print the scene file's JSON Schema (--json, the default) or its reference, docs/config.md (--markdown)");
  cmd->add_flag("--markdown", options.markdown, "the Markdown reference, as docs/config.md");
}

int runSchema(const GlobalOptions& global, const SchemaOptions& options) {
  const std::vector<bake::SceneSection> sections = sceneSections();
  if (options.markdown && !global.json) {
    std::fputs(bake::sceneMarkdown(sections).c_str(), stdout);
  } else {
    std::fputs((bake::sceneJsonSchema(sections).dump(2) + "\n").c_str(), stdout);
  }
  return 0;
}

}  // namespace dusk::cli
