// The options of the SH light-map bake (bake/lightmap/) and their documented defaults: texel density, page
// size cap, gutter, samples (directly or through a quality preset), bounces, seed, and whether punctual
// lights are baked. Owns: these values, the presets, the canonical text that identifies a bake's options
// (written into lightmap.json and every shard, compared by `bake merge`). Does not own: parsing (cli/).
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <string_view>

namespace xs::bake {

// Samples per texel of each preset (hemisphere directions; every direction also takes one sun-disk sample).
// The names are H3EK's (docs/evidence/bake_report.md §1); the counts are ours, on the scale of Godot's
// LightmapGI 32/128/512/2048 rays per texel (§2), one step lower so that the hangar bakes in a minute.
struct LightmapQualityPreset {
  const char* name;
  uint32_t samples;
};
inline constexpr LightmapQualityPreset kLightmapQualities[] = {
    {"draft", 16}, {"low", 64}, {"medium", 256}, {"high", 1024}};
inline constexpr const char* kLightmapDefaultQuality = "low";

// The samples of a preset name, or nullopt.
std::optional<uint32_t> LightmapQualitySamples(std::string_view name);

enum class LightmapPunctual : uint8_t {
  kDynamic,  // default: punctual lights stay frame-time lights, as in Halo; the bake ignores them
  kStatic,   // punctual lights are baked (direct light and their bounces); the frame must then drop them
};

// The limits every layout checks (BuildLightmapLayout, so both the bake and a reader of lightmap.json, which
// rebuilds the layout from the file's options, refuse before allocating anything per texel): the density
// and page size `bake lightmap` accepts, a gutter, and the texels of all pages together (2^26, the image
// limit of core/image_header.h: 64 M texels already make a bake of several GiB).
inline constexpr double kLightmapMaxTexelsPerMeter = 10000.0;
inline constexpr uint32_t kLightmapMinPageSizePx = 8, kLightmapMaxPageSizePx = 16384;
inline constexpr uint32_t kLightmapMaxGutterPx = 64;
inline constexpr uint64_t kLightmapMaxTexels = uint64_t{1} << 26;

struct LightmapOptions {
  double texels_per_meter = 4.0;     // 25 cm texels (Halo's 1024² maps for a whole level are of this order)
  uint32_t page_size_cap_px = 1024;  // a page is at most this wide and high; more pages when needed
  uint32_t gutter_px = 2;            // texels around every chart, filled by dilation
  uint32_t samples = 64;             // hemisphere samples per texel (kLightmapDefaultQuality)
  std::string quality = kLightmapDefaultQuality;  // the preset the samples came from, or "custom"
  uint32_t bounces = 3;  // diffuse reflections between an emitter and the texel (0 = direct)
  uint64_t seed = 1;     // every random number is a hash of (seed, texel, sample, bounce, dim)
  LightmapPunctual punctual = LightmapPunctual::kDynamic;
  bool denoise = true;   // the edge-aware filter of lightmap_denoise.h at its default strength
  bool seams = true;     // seam blending (lightmap_seams.h)
  uint32_t threads = 0;  // 0 = TBB's default; never changes the result
};

// One line of JSON naming every option that changes the result (not `threads`), keys in a fixed order;
// two bakes with equal text and equal scene hashes produce the same bytes.
std::string LightmapOptionsJson(const LightmapOptions& options);

// The inverse of LightmapOptionsJson (threads = 0); nullopt for text it did not write.
std::optional<LightmapOptions> LightmapOptionsFromJson(const std::string& text);

}  // namespace xs::bake
