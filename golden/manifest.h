// A golden manifest: the JSON file `xenoscope golden update|verify` reads (nlohmann-json). Owns: its keys,
// their defaults and checks, the error lines naming file and JSON location, and rewriting the expected values
// in place (case order and every other key kept). Does not own: rendering or judging (golden_run.h), the
// tolerance semantics (tolerance.h).
//
// Layout (paths relative to the manifest's folder; unknown keys are errors, to catch typos):
//   { "comment": any, "hash": "fnv1a64",
//     "defaults": { <case options> },                 optional, every case starts from these
//     "expected_failures": [ { "case": NAME, "reason": TEXT } ],   optional
//     "cases": [ { "name": NAME, <case options>, "expected": { ... } }, ... ] }
// Case options: "scene" (a built-in name, or a .gltf/.glb path), exactly one of "scheme" (the full frame,
//   frame/frame.h: fp32, 16f, 7e3, ...) or "format" (drawn unlit into one target of that colour format,
//   scenes/unlit_draw.h), "width", "height" (px, default 192 x 108), "msaa" (1, 2, 4), "exposure" (stops, or
//   "auto"; default "auto"; frame only), "bloom" (bool, frame only), "display" ("pwl" or "srgb", frame only),
//   "float_blend" ("emulate" or "skip" for a scheme, "refuse" or "host" for a format), "prt_strata"
//   (frame only, default 4), "envmap" (an environment map file, relative to the manifest, read as `--envmap`
//   reads it: scenes/environment_map.h; frame only), "envmap_rotation" (degrees, default 0), "envmap_scale"
//   (stops, default 0), "lightmap" ("none", default, or a bake quality "draft" | "low" | "medium" | "high":
//   the scene baked on first use into the light-map cache, frame/lightmap_cache.h, frame only),
//   "lightmap_source" ("float" or "dxt5", default "float"), "tolerance" { "fail", "failpercent", "hardfail",
//   "warn", "warnpercent", "hardwarn" } (codes and percent, golden/tolerance.h; without a tolerance a
//   checksum mismatch fails).
// "expected": { "raw_bytes": N, "raw_fnv1a64": "0x..." or [ "0x...", ... ] (any one matching passes),
//   "png": file (the display image; default NAME.png) } — written by `update`.
// The raw checksum is FNV-1a-64 (offset basis 0xcbf29ce484222325, prime 0x100000001b3) over every target of
// the case, target 0 first, each as `xenoscope render --raw` writes it (little-endian words, row-major, the
// samples of a pixel consecutive). The display image: the frame's tone-mapped 8-bit image, or for a format
// case the decoded samples averaged, x 255 (raster/surface_readout.h ToUnorm8Display).
#pragma once

#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "core/expected.h"
#include "frame/frame.h"
#include "golden/tolerance.h"
#include "xenos_formats/color_format.h"
#include "xenos_formats/edram.h"
#include "xenos_formats/hdr_scheme.h"

namespace xs::golden {

struct CaseSpec {
  std::string name;
  std::string pointer;  // JSON pointer of the case, "/cases/3"
  std::string scene;    // as written
  std::optional<formats::HdrScheme> scheme;
  std::optional<formats::ColorFormat> format;
  uint32_t width_px = 192, height_px = 108;
  formats::MsaaSamples msaa = formats::MsaaSamples::k1x;
  std::optional<float> exposure_stops;  // nullopt = auto
  bool bloom = true;
  shaders::DisplayTransfer display = shaders::DisplayTransfer::kPwlGamma;
  std::string float_blend;  // "" = the form's default (emulate / refuse)
  uint32_t prt_strata = 4;
  std::string envmap;  // as written, relative to the manifest's folder; empty: the scene's environment
  double envmap_rotation_deg = 0.0;
  double envmap_scale_stops = 0.0;
  std::string lightmap = "none";          // "none" or the first-use bake's quality (frame/lightmap_cache.h)
  std::string lightmap_source = "float";  // "float" or "dxt5" (frame/lightmap_frame.h LightmapSource)
  std::optional<ToleranceRule> tolerance;
  std::optional<uint64_t> raw_bytes;
  std::vector<uint64_t> raw_fnv1a64;
  std::string png;                              // relative to the manifest's folder
  std::optional<std::string> expected_failure;  // the reason, when listed in expected_failures
};

struct Manifest {
  std::filesystem::path path;
  std::filesystem::path folder;  // where relative paths start
  std::vector<CaseSpec> cases;
};

// Reads and checks the manifest. Errors are one line: "<path>: <line>:<column>: <what>" for JSON syntax,
// "<path>: <JSON pointer>: <what>" for a bad value, "<path>: <reason>" when it cannot be read.
core::Expected<Manifest> LoadManifest(const std::filesystem::path& path);

// What `update` records for one case.
struct CaseUpdate {
  std::string name;
  uint64_t raw_bytes = 0;
  uint64_t raw_fnv1a64 = 0;
  std::string png;
};

// The manifest's text with each named case's "expected" replaced (other keys, their order and the case
// order kept); pretty-printed with 2 spaces, ending in a newline.
core::Expected<std::string> RewriteManifest(const std::filesystem::path& path,
                                            const std::vector<CaseUpdate>& updates);

// FNV-1a-64 (see the header comment), continuing from `hash`.
uint64_t Fnv1a64(const std::vector<uint8_t>& bytes, uint64_t hash = 0xcbf29ce484222325ull);
std::string Hex64(uint64_t value);  // "0x" + 16 lower-case hex digits

}  // namespace xs::golden
