#include "cli/cli_common.h"

#include <algorithm>
#include <cstdio>
#include <string>
#include <thread>

namespace xs::cli {

void PrintError(std::string_view command, std::string_view message) {
  std::string line = "xenoscope";
  if (!command.empty()) {
    line.push_back(' ');
    line.append(command);
  }
  line.append(": ");
  const std::size_t text = line.size();
  line.append(message);
  for (std::size_t i = text; i < line.size(); ++i) {
    if (line[i] == '\n' || line[i] == '\r') line[i] = ' ';  // one line, whatever a library said
  }
  line.push_back('\n');
  std::fputs(line.c_str(), stderr);
}

void PrintWarning(std::string_view command, std::string_view message) {
  std::string text = "warning: ";
  text.append(message);
  PrintError(command, text);
}

int ResolveThreads(int threads) {
  return threads >= 0 ? threads : static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
}

}  // namespace xs::cli
