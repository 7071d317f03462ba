// The xenoscope subcommands. Each Add...Command registers one CLI11 subcommand with its options struct and
// stores the command's exit status in `exit_code` when it runs. Commands print results to stdout and a
// one-line error ("xenoscope CMD: ...") to stderr; they never write partial output files. The exit codes,
// the error line and the default thread count are cli/cli_common.h's.
#pragma once

#include <CLI/CLI.hpp>

namespace xs::cli {

void AddFormatsCommand(CLI::App& app, int& exit_code);
void AddEncodeDecodeCommands(CLI::App& app, int& exit_code);
void AddEdramCommand(CLI::App& app, int& exit_code);
void AddBenchCommand(CLI::App& app, int& exit_code);
void AddRenderCommand(CLI::App& app, int& exit_code);
void AddShCommand(CLI::App& app, int& exit_code);
void AddBakeCommand(CLI::App& app, int& exit_code);
void AddBakeLightmapCommands(CLI::App& bake, int& exit_code);  // under `bake`
void AddScenesCommand(CLI::App& app, int& exit_code);
void AddCompareCommand(CLI::App& app, int& exit_code);
void AddReportCommand(CLI::App& app, int& exit_code);
void AddGoldenCommand(CLI::App& app, int& exit_code);

}  // namespace xs::cli
