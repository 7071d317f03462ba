#include "cli/commands.h"
namespace xs::cli {
void AddFormatsCommand(CLI::App& app, int& exit_code) {
  auto* cmd = app.add_subcommand("formats", "stub");
  cmd->callback([&exit_code] { exit_code = 1; });
}
}  // namespace xs::cli
