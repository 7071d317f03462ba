// STUB — to be replaced by the EDRAM command implementation.
#include "cli/commands.h"

namespace xs::cli {
void AddEdramCommand(CLI::App& app, int& exit_code) {
  auto* cmd = app.add_subcommand("edram", "EDRAM footprint of a render-target set (not implemented yet)");
  cmd->callback([&exit_code] { exit_code = 1; });
}
}  // namespace xs::cli
