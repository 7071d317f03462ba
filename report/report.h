// `report.html`: one self-contained page (no server, network or CDN; opens from disk in Chromium, Firefox and
// Safari) built from a compare folder (compare/compare_run.h, compare/raw_dump.h). Owns: reading the folder
// for the page, embedding the data and the page's sources (web_assets.h), writing the file. Does not own: the
// decoders and views (report/web/*.js), the folder's other files.
//
// Data: every raw target's words, byte-shuffled (byte k of every word together, k = 0..3: the same words,
// reordered so that deflate finds the runs of sign/exponent bytes; the page undoes it), deflated with zlib
// (RFC 1950, what DecompressionStream('deflate') reads) and base64-embedded in one <script
// type="application/octet-stream"> each; summary.json and raw/index.json embedded as JSON.
#pragma once

#include <cstdint>
#include <filesystem>
#include <span>
#include <string>
#include <vector>

#include "core/expected.h"
#include "core/status.h"

namespace xs::report {

inline constexpr const char* kReportFileName = "report.html";

// The page for compare folder `folder`. Errors (one line, naming the path): no such folder, not a compare
// folder (no marker or summary.json), a raw index or raw file that is missing or corrupt.
core::Expected<std::string> BuildReportHtml(const std::filesystem::path& folder);

// BuildReportHtml, then `folder`/report.html written atomically.
core::Status WriteReport(const std::filesystem::path& folder);

// Building blocks, public for tests: RFC 4648 base64 with padding; zlib deflate (level 6); the byte shuffle.
std::string Base64(std::span<const uint8_t> bytes);
std::vector<uint8_t> Deflate(std::span<const uint8_t> bytes);
std::vector<uint8_t> ShuffleWordBytes(std::span<const uint32_t> words);

}  // namespace xs::report
