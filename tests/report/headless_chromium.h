// Runs Debian's chromium headless on a local file and returns the DOM it dumps (or takes a screenshot).
// Chromium exits 0 even when the page fails, so callers judge the page by its <title> and by the console
// errors the page itself collects; stderr is returned too ("Uncaught" lines). As root chromium needs
// --no-sandbox. The path of chromium comes from CMake's find_program (XS_CHROMIUM); when it was not found the
// tests fail (scripts/install-deps.sh installs it) unless XS_SKIP_BROWSER_TESTS=1 is set.
#pragma once

#include <sys/wait.h>
#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

namespace xs::test {

struct ChromiumResult {
  int exit_code = -1;
  std::string dom;
  std::string err;
};

inline bool ChromiumAvailable() { return std::string(XS_CHROMIUM).find("NOTFOUND") == std::string::npos; }
inline bool SkipBrowserTests() {
  const char* skip = std::getenv("XS_SKIP_BROWSER_TESTS");
  return skip != nullptr && std::string(skip) == "1";
}

inline std::string ReadAll(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

inline std::string TitleOf(const std::string& dom) {
  const std::size_t open = dom.find("<title>");
  const std::size_t close = dom.find("</title>");
  if (open == std::string::npos || close == std::string::npos || close < open) return "";
  return dom.substr(open + 7, close - open - 7);
}

// `url` is a file:// URL (with an optional #hash); `work` a scratch folder (the profile goes there). With a
// screenshot path the page is captured at `window` instead of dumped.
inline ChromiumResult RunChromium(const std::string& url, const std::filesystem::path& work,
                                  const std::string& screenshot = "", const std::string& window = "1500,1200",
                                  int budget_ms = 60000) {
  std::filesystem::create_directories(work);
  const std::filesystem::path profile = work / "profile", out = work / "dom.html", err = work / "stderr.txt",
                              url_file = work / "url.txt";
  std::filesystem::remove_all(profile);
  std::ofstream(url_file) << url;  // the hash can be long: passed through a file, not the shell line
  std::string command = "timeout 300 '" + std::string(XS_CHROMIUM) +
                        "' --no-sandbox --headless --disable-gpu --disable-quic --no-first-run"
                        " --disable-background-networking --disable-component-update --disable-sync"
                        " --hide-scrollbars --user-data-dir='" +
                        profile.string() + "' --virtual-time-budget=" + std::to_string(budget_ms);
  if (!screenshot.empty()) {
    command += " --window-size=" + window + " --screenshot='" + screenshot + "'";
  } else {
    command += " --dump-dom";
  }
  command += " \"$(cat '" + url_file.string() + "')\" >'" + out.string() + "' 2>'" + err.string() + "'";
  const int status = std::system(command.c_str());
  ChromiumResult result;
  result.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
  result.dom = ReadAll(out);
  result.err = ReadAll(err);
  std::filesystem::remove_all(profile);
  return result;
}

}  // namespace xs::test
