// `xenoscope compare`: placeholder registration until the command lands (exits 2 with a message).
#include <cstdio>

#include "cli/commands.h"

namespace xs::cli {

void AddCompareCommand(CLI::App& app, int& exit_code) {
  CLI::App* command = app.add_subcommand("compare", "(not built yet)");
  command->callback([&exit_code] {
    std::fprintf(stderr, "xenoscope compare: not built yet\n");
    exit_code = 2;
  });
}

}  // namespace xs::cli
