#include "cli/commands.h"
namespace xs::cli {
void AddEncodeDecodeCommands(CLI::App& app, int& exit_code) {
  auto* cmd = app.add_subcommand("encode", "stub");
  cmd->callback([&exit_code] { exit_code = 1; });
}
}  // namespace xs::cli
