#include "report/report.h"

#include <zlib.h>

#include <fstream>
#include <iterator>
#include <nlohmann/json.hpp>
#include <sstream>

#include "compare/compare_run.h"
#include "compare/raw_dump.h"
#include "core/atomic_file.h"
#include "report/web_assets.h"

namespace xs::report {
namespace {

namespace fs = std::filesystem;

// Text placed inside <script>: "</" would end the element early, "<!--" could open a comment state.
std::string EscapeForScript(const std::string& text) {
  std::string out;
  out.reserve(text.size());
  for (std::size_t i = 0; i < text.size(); ++i) {
    if (text[i] == '<' && i + 1 < text.size() && (text[i + 1] == '/' || text[i + 1] == '!')) {
      out += "\\u003c";
      continue;
    }
    out += text[i];
  }
  return out;
}

core::Status ReplaceOnce(std::string& text, const std::string& placeholder, std::string_view value) {
  const std::size_t at = text.find(placeholder);
  if (at == std::string::npos) return core::MakeError("report template lacks " + placeholder);
  text.replace(at, placeholder.size(), value);
  return core::OkStatus();
}

// "'<path>': <what>", built by append: GCC 12 warns falsely (-Wrestrict) on "'" + std::string + "...".
std::string About(const fs::path& path, std::string_view what) {
  std::string out = "'";
  out.append(path.string());
  out.append("': ");
  out.append(what);
  return out;
}

core::Expected<std::string> ReadText(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) return core::MakeError(About(path, "cannot open"));
  return std::string(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
}

}  // namespace

std::string Base64(std::span<const uint8_t> bytes) {
  static constexpr char kAlphabet[] = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
  std::string out;
  out.reserve((bytes.size() + 2) / 3 * 4);
  for (std::size_t i = 0; i < bytes.size(); i += 3) {
    const std::size_t left = bytes.size() - i;
    const uint32_t triple = (uint32_t{bytes[i]} << 16) | (left > 1 ? uint32_t{bytes[i + 1]} << 8 : 0u) |
                            (left > 2 ? uint32_t{bytes[i + 2]} : 0u);
    out += kAlphabet[(triple >> 18) & 63];
    out += kAlphabet[(triple >> 12) & 63];
    out += left > 1 ? kAlphabet[(triple >> 6) & 63] : '=';
    out += left > 2 ? kAlphabet[triple & 63] : '=';
  }
  return out;
}

std::vector<uint8_t> Deflate(std::span<const uint8_t> bytes) {
  uLongf size = compressBound(static_cast<uLong>(bytes.size()));
  std::vector<uint8_t> out(size);
  const int status = compress2(out.data(), &size, bytes.data(), static_cast<uLong>(bytes.size()), 6);
  if (status != Z_OK) std::abort();  // only Z_MEM_ERROR / Z_BUF_ERROR, impossible with compressBound
  out.resize(size);
  return out;
}

std::vector<uint8_t> ShuffleWordBytes(std::span<const uint32_t> words) {
  const std::size_t n = words.size();
  std::vector<uint8_t> out(n * 4);
  for (std::size_t i = 0; i < n; ++i) {
    for (std::size_t k = 0; k < 4; ++k) out[k * n + i] = static_cast<uint8_t>(words[i] >> (8 * k));
  }
  return out;
}

core::Expected<std::string> BuildReportHtml(const fs::path& folder) {
  std::error_code ec;
  if (!fs::exists(folder, ec)) return core::MakeError(About(folder, "no such folder"));
  if (!fs::is_directory(folder, ec)) return core::MakeError(About(folder, "not a folder"));
  if (!fs::is_regular_file(folder / compare::kMarkerFileName, ec) ||
      !fs::is_regular_file(folder / "summary.json", ec))
    return core::MakeError(About(folder, std::string("not a xenoscope compare folder (no ") +
                                             compare::kMarkerFileName + " or summary.json)"));
  core::Expected<std::string> summary_text = ReadText(folder / "summary.json");
  if (!summary_text) return core::MakeError(summary_text.error().message);
  const nlohmann::json summary = nlohmann::json::parse(*summary_text, nullptr, false);
  if (summary.is_discarded() || !summary.is_object())
    return core::MakeError(About(folder / "summary.json", "not valid JSON"));
  core::Expected<compare::RawDump> dump = compare::ReadRawIndex(folder);
  if (!dump) return core::MakeError(dump.error().message);

  std::string data;
  nlohmann::ordered_json blobs = nlohmann::ordered_json::array();
  int id = 0;
  for (const compare::RawScheme& scheme : dump->schemes) {
    for (std::size_t t = 0; t < scheme.targets.size(); ++t) {
      core::Expected<std::vector<uint32_t>> words = compare::ReadRawWords(folder, *dump, scheme.targets[t]);
      if (!words) return core::MakeError(words.error().message);
      const std::vector<uint8_t> packed = Deflate(ShuffleWordBytes(*words));
      const std::string element = "xs-data-" + std::to_string(id++);
      blobs.push_back({{"scheme", scheme.name},
                       {"target", t},
                       {"element", element},
                       {"words", words->size()},
                       {"deflated_bytes", packed.size()}});
      data += "<script type=\"application/octet-stream\" id=\"" + element + "\">";
      data += Base64(packed);
      data += "</script>\n";
    }
  }
  nlohmann::ordered_json meta = {{"summary", summary},
                                 {"raw", nlohmann::ordered_json::parse(compare::RawIndexJson(*dump))},
                                 {"blobs", blobs},
                                 {"shuffle", "byte planes of uint32 little-endian words"}};
  std::string scripts = "<script type=\"application/json\" id=\"xs-meta\">" + EscapeForScript(meta.dump()) +
                        "</script>\n<script>\n";
  scripts.append(DecodersJs());
  scripts += "\n</script>\n<script>\n";
  scripts.append(ReportJs());
  scripts += "\n</script>\n";
  std::string html(ReportHtmlTemplate());
  std::string style = "<style>\n";
  style.append(ReportCss());
  style += "</style>";
  core::Status replaced = ReplaceOnce(html, "<!--XS_STYLE-->", style);
  if (replaced) replaced = ReplaceOnce(html, "<!--XS_DATA-->", data);
  if (replaced) replaced = ReplaceOnce(html, "<!--XS_SCRIPTS-->", scripts);
  if (!replaced) return core::MakeError(replaced.error().message);
  return html;
}

core::Status WriteReport(const fs::path& folder) {
  core::Expected<std::string> html = BuildReportHtml(folder);
  if (!html) return core::MakeError(html.error().message);
  return core::WriteFileAtomically(
      (folder / kReportFileName).string(),
      std::span<const uint8_t>(reinterpret_cast<const uint8_t*>(html->data()), html->size()));
}

}  // namespace xs::report
