// The raw dump of a compare folder: every scheme's packed render-target words exactly as rendered (both
// targets for dual, the two k_32_32_FLOAT targets of the fp32 reference) and an index with what a reader
// needs to decode and reconstruct them without this program: sizes, formats and their channel layouts
// (xenos_formats/format_traits.h), the scheme's split/reconstruct parameters (xenos_formats/hdr_scheme.h) and
// the frame's exposure. Owns: the layout of DIR/raw/ and reading it back with checks. Does not own: what is
// made of the words (report/), the rest of the folder (compare_run.h).
//
//   DIR/raw/index.json          {"format": "xenoscope-raw", "version": 1, width, height, samples,
//                                exposure_stops, inverse_exposure (binary32, also as hex bits), schemes:
//                                [...]}
//   DIR/raw/<stem>.rt<N>.bin    raster::SurfaceImage::words as little-endian uint32, in WordIndex order
//                                ((y * width + x) * samples + s) * words_per_sample; crc32 (zlib) in the
//                                index
#pragma once

#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

#include "core/expected.h"
#include "core/status.h"
#include "raster/renderer.h"
#include "xenos_formats/color_format.h"
#include "xenos_formats/hdr_scheme.h"

namespace xs::compare {

inline constexpr const char* kRawFolderName = "raw";
inline constexpr const char* kRawIndexFileName = "index.json";

struct RawTarget {
  std::string file;  // relative to DIR/raw
  formats::ColorFormat format = formats::ColorFormat::k_8_8_8_8;
  uint32_t samples = 1, words_per_sample = 1;
  uint32_t crc32 = 0;  // of the file's bytes
};

struct RawScheme {
  std::string name;  // HdrScheme::Name()
  formats::HdrScheme scheme;
  std::vector<RawTarget> targets;
};

struct RawDump {
  uint32_t width_px = 0, height_px = 0;
  float exposure_stops = 0.0f;
  float inverse_exposure = 1.0f;  // the frame's 1 / ExposureScale(stops): radiance = exposed * this
  std::vector<RawScheme> schemes;
};

// Writes DIR/raw/<stem>.rt<N>.bin for each target (atomically, creating DIR/raw) and returns their entries.
core::Expected<std::vector<RawTarget>> WriteRawTargets(const std::filesystem::path& folder,
                                                       const std::string& stem,
                                                       const std::vector<raster::SurfaceImage>& targets);
// Writes DIR/raw/index.json (atomically).
core::Status WriteRawIndex(const std::filesystem::path& folder, const RawDump& dump);

// The index as JSON text (also what report/ embeds): every field above plus, per target, its format's name
// and channel layout, and per scheme its kind, multiplier_log2, gamma-2 flags and reconstruction.
std::string RawIndexJson(const RawDump& dump);

// Reads and checks DIR/raw/index.json. Errors name the file: missing, not JSON, missing or bad fields.
core::Expected<RawDump> ReadRawIndex(const std::filesystem::path& folder);
// Reads one target's words, checking its size against the index and its crc32.
core::Expected<std::vector<uint32_t>> ReadRawWords(const std::filesystem::path& folder, const RawDump& dump,
                                                   const RawTarget& target);

}  // namespace xs::compare
