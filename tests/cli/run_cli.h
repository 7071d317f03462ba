// Runs the built xenoscope binary with arguments (and optional stdin) and captures stdout, stderr, status.
#pragma once

#include <sys/wait.h>

#include <unistd.h>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <sstream>
#include <string>

namespace xs::test {

struct CliResult {
  int exit_code = -1;
  std::string out;
  std::string err;
};

inline std::string ReadWhole(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

// `args` is appended to the binary path verbatim (shell syntax); `stdin_text` is fed on standard input;
// `prefix` (shell syntax, e.g. "ulimit -v N; VAR=value ") goes before the binary.
inline CliResult RunCli(const std::string& args, const std::string& stdin_text = "",
                        const std::string& prefix = "") {
  char dir_template[] = "/tmp/xs_cli_XXXXXX";
  const std::string dir = mkdtemp(dir_template);
  const std::string in_path = dir + "/in", out_path = dir + "/out", err_path = dir + "/err";
  std::ofstream(in_path, std::ios::binary) << stdin_text;
  // First-use light-map bakes (frame/lightmap_cache.h) go to one folder of the build tree, shared by every
  // test, at draft quality (cli/scene_lightmap.h), unless the test's prefix says otherwise.
  const std::string cache = std::string("XENOSCOPE_LIGHTMAP_CACHE='") + XS_CLI_LIGHTMAP_CACHE +
                            "' XENOSCOPE_LIGHTMAP_QUALITY=draft ";
  const std::string command = cache + prefix + std::string(XS_CLI_PATH) + " " + args + " <" + in_path + " >" +
                              out_path + " 2>" + err_path;
  const int status = std::system(command.c_str());
  CliResult result;
  result.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
  result.out = ReadWhole(out_path);
  result.err = ReadWhole(err_path);
  std::remove(in_path.c_str());
  std::remove(out_path.c_str());
  std::remove(err_path.c_str());
  rmdir(dir.c_str());
  return result;
}

}  // namespace xs::test
