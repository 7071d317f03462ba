// xenoscope: bit-exact study of the Xbox 360 (Xenos) render-target path. Parsing and dispatch only.
#include <CLI/CLI.hpp>
#include <cstdio>
#include <string>

#include "cli/cli_common.h"
#include "cli/commands.h"
#include "core/signal_cleanup.h"

int main(int argc, char** argv) {
  xs::core::InstallSignalCleanup();  // an interrupted run removes its temporaries (README "Interrupted runs")
  CLI::App app{
      "xenoscope — a bit-exact CPU model of the Xbox 360 GPU render-target path (Xenos 7e3, fp16, EDRAM "
      "...)"};
  app.name("xenoscope");
  app.require_subcommand(1, 1);
  app.failure_message(CLI::FailureMessage::simple);
  int exit_code = 0;
  xs::cli::AddFormatsCommand(app, exit_code);
  xs::cli::AddEncodeDecodeCommands(app, exit_code);
  xs::cli::AddEdramCommand(app, exit_code);
  xs::cli::AddBenchCommand(app, exit_code);
  xs::cli::AddRenderCommand(app, exit_code);
  xs::cli::AddShCommand(app, exit_code);
  xs::cli::AddBakeCommand(app, exit_code);
  xs::cli::AddScenesCommand(app, exit_code);
  xs::cli::AddCompareCommand(app, exit_code);
  xs::cli::AddReportCommand(app, exit_code);
  xs::cli::AddGoldenCommand(app, exit_code);
  try {
    app.parse(argc, argv);
  } catch (const CLI::CallForHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForAllHelp& e) {
    return app.exit(e);
  } catch (const CLI::ParseError& e) {
    // "xenoscope <command>: ..." as every other error (README "Exit codes"): the subcommands met so far.
    std::string command;
    for (const CLI::App* at = &app; !at->get_subcommands().empty();) {
      at = at->get_subcommands().front();
      command += (command.empty() ? "" : " ") + at->get_name();
    }
    xs::cli::PrintError(command, e.what());
    return xs::cli::kExitBadInput;
  }
  std::fflush(stdout);
  if (std::ferror(stdout)) {
    xs::cli::PrintError("", "could not write to standard output");
    return xs::cli::kExitRuntimeFailure;
  }
  return exit_code;
}
