// One Halo 3 frame of a Scene under one HDR scheme: the talk's passes (seeds: "Rendering Passes") drawn
// through raster/ into the scheme's render targets, resolved, reconstructed, bloomed, exposed and tone-mapped
// to an 8-bit display image (docs/frame.md has the table). Owns: which passes run, in what order, into which
// targets, with which states, and the per-frame report. Does not own: any shading (shaders_cpp/), the
// rasterizer (raster/), the formats and the split/reconstruct rules (xenos_formats/hdr_scheme.h), baking
// (bake/).
//
// Passes (each a list of raster draws; names exactly as printed by --stats, in this order; one file each,
// frame.cpp runs them):
//   "prepare"          PrepareScene only (prepare.cpp): PRT transfer and sun visibility per vertex (Embree),
//                      the sky's SH probe, prefiltered environment cube, area-specular tables, materials.
//   "meter"            auto exposure only (meter_pass.cpp): the frame at 1/8 size under fp32 with exposure 0,
//                      metered (shaders_cpp/post/exposure.h) to the exposure used by every later pass.
//   "albedo+normal"    (albedo_normal_pass.cpp) opaque and masked meshes into RT0 = albedo (k_8_8_8_8),
//                      RT1 = shading normal (k_2_10_10_10, n/2 + 1/2) and D24S8 depth (LESS, write).
//   (depth restore)    (depth_restore_pass.cpp) the depth of the previous pass restored into the lighting
//                      target set's EDRAM (as Halo's restore shaders do); no line of its own: it runs with
//                      the lighting target set's tiles.
//   "static lighting"  (static_lighting_pass.cpp) the same meshes again with depth EQUAL, no write:
//                      SH diffuse x PRT ratio, area specular, prefiltered environment, the sun,
//                      self-illumination, reading albedo and normal from the albedo+normal surfaces.
//   "sky"              (sky_pass.cpp) the sky (or the uniform background) where depth is still clear.
//   "dynamic lights"   (dynamic_lights_pass.cpp) per punctual light, the lit meshes once more (depth EQUAL),
//                      added with ONE/ONE (colour only); lights with a range cull meshes and scissor to their
//                      range sphere.
//   "transparents"     (transparents_pass.cpp) alpha-blended meshes back to front, fully shaded,
//                      SrcAlpha/InvSrcAlpha, no depth write.
//   "lighting tiles"   the tiles of the lighting target set executed (restore, static lighting, sky, dynamic
//                      lights, transparents): the four lines above time only their draws' recording (vertex
//                      stage, setup, binning).
//   "resolve"          (resolve_pass.cpp) each target through the hardware's resolve (raster/resolve.h:
//                      sample average, exponent bias, destination format; docs/frame.md lists the
//                      formats), read back and reconstructed to exposed radiance.
//   "postprocess"      (postprocess_pass.cpp) bloom (4x4 downsample, curve, blur chain, composite), colour
//                      matrix, contrast, tone curve, display transfer (PWL gamma or sRGB) to RGBA8.
// Every lit pixel shader writes exposed radiance c = exposure x L (docs/evidence/halo3.md §1.6) through the
// scheme's split (hdr_scheme.h SplitRadiance): `dual` writes both targets in the same draws (MRT). `fp32` is
// the host reference: its RGBA binary32 value is stored as two k_32_32_FLOAT targets (RG, BA) blended in
// binary32. Blending into 16f is refused by the hardware (docs/evidence/xenos.md §2.3); FloatBlend::kEmulate
// then stands for the console workaround (resolve the target, read it back in the shader, write src + dst
// unblended), whose result equals a binary32 blend followed by the target's encode, and is computed that way.
#pragma once

#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "core/expected.h"
#include "core/image_io.h"
#include "core/status.h"
#include "raster/renderer.h"
#include "scenes/scene.h"
#include "shaders_cpp/post/bloom.h"
#include "shaders_cpp/post/exposure.h"
#include "shaders_cpp/post/tone_curve.h"
#include "xenos_formats/hardware_unknowns.h"
#include "xenos_formats/hdr_scheme.h"

namespace xs::frame {

inline constexpr uint32_t kDefaultFrameWidthPx = 1152;  // Halo 3's frame (docs/evidence/halo3.md §1.5)
inline constexpr uint32_t kDefaultFrameHeightPx = 640;

// What a blended draw into a target that cannot blend does (CLI --float-blend emulate|skip). Not
// raster::FloatBlendPolicy, whose kRefuse makes such a draw an error and kHost blends in binary32.
enum class FloatBlend : uint8_t {
  kEmulate,           // default: resolve + read-back workaround (see the header comment)
  kSkipBlendedDraws,  // drop the blended draws (dynamic lights and transparents vanish), and say so
};

// How the blended draws of one frame came out, for the report.
enum class BlendOutcome : uint8_t {
  kNone,      // the frame had no blended draws
  kExact,     // the hardware blends this scheme's targets (at their precision)
  kHost,      // fp32 reference: binary32 blending on the host
  kEmulated,  // FloatBlend::kEmulate on a target that cannot blend
  kSkipped,   // FloatBlend::kSkipBlendedDraws on a target that cannot blend: the draws were dropped
};
const char* BlendOutcomeName(BlendOutcome outcome);  // "none", "exact", "host", "emulated", "skipped"

struct FrameLightmap;  // lightmap_frame.h

struct PrepareOptions {
  uint32_t prt_strata = 16;       // strata x strata visibility rays per vertex (bake/prt_bake.h)
  uint32_t sun_strata = 3;        // strata x strata rays per vertex over the sun's disk (sun_visibility.h)
  uint32_t envmap_face_px = 64;   // sky cube face size before prefiltering
  uint32_t sky_sh_face_px = 32;   // cube face size the SH probe is projected from
  bool talk_area_tables = false;  // true: the talk's 16x8 area-specular tables; false: 32x32
  int threads = 0;                // 0 = TBB default
  bool progress = false;          // a progress line on stderr (the caller checks for a terminal)
  // The scene's light map (lightmap_frame.h LoadFrameLightmap, or lightmap_cache.h); null: every mesh is lit
  // by the probe x PRT (today's path, CLI --no-lightmap). Light-mapped meshes skip the PRT bake.
  std::shared_ptr<const FrameLightmap> lightmap;
};

struct FrameOptions {
  formats::HdrScheme scheme;
  uint32_t width_px = kDefaultFrameWidthPx, height_px = kDefaultFrameHeightPx;
  formats::MsaaSamples msaa = formats::MsaaSamples::k1x;
  int threads = 0;                      // raster worker threads; 0 = synchronous
  std::optional<float> exposure_stops;  // fixed exposure; nullopt = auto (the "meter" pass)
  // Scene radiance is in cd/m^2: a sunlit floor (~2e4 cd/m^2) needs about -17 stops to reach the 18 % target,
  // so the clamp is widened from the meter's defaults to [-24, +8] stops.
  shaders::AutoExposureParams auto_exposure{.min_stops = -24.0f, .max_stops = 8.0f};
  shaders::ExposureMeterParams meter{};
  // The meter weights geometry over background (ours, meter_pass.cpp): a pixel no opaque or masked mesh
  // covers counts this much of a covered one, on top of the centre weighting. 1 meters the whole frame
  // alike (the reading before this knob); a frame with no geometry meters the same (up to rounding) for
  // any value.
  float meter_background_weight = 1.0f / 16.0f;
  bool bloom = true;
  shaders::BloomCurve bloom_curve{};
  // Multiplies the blurred bloom before the composite (Halo's "bloom intensity" camera-FX tag, value not
  // recovered; our default keeps a figure against the hangar's opening visible at the metered exposure).
  float bloom_strength = 0.25f;
  shaders::CompositeColorParams composite{};
  shaders::DisplayTransfer display = shaders::DisplayTransfer::kPwlGamma;
  FloatBlend float_blend = FloatBlend::kEmulate;
  formats::XenosUnknowns unknowns{};
  // Lights with a range draw only the meshes and the screen rectangle their range sphere can reach; false
  // draws every light on every mesh over the whole target (the same bytes, slower: the tests' reference).
  bool light_culling = true;
  bool progress = false;  // a progress line on stderr (the caller checks for a terminal)
};

struct PassStats {
  std::string name;
  double seconds = 0.0;
  uint64_t draws = 0;
  uint64_t triangles = 0;
  uint32_t edram_tiles = 0;        // tiles of the pass's target set (0 for passes without targets)
  uint32_t predicated_passes = 0;  // predicated-tiling bands (1 = fits EDRAM; 0 without targets)
};

struct FrameStats {
  std::vector<PassStats> passes;
  double total_seconds = 0.0;
  float exposure_stops = 0.0f;       // the exposure every lit shader multiplied by (2^stops)
  std::optional<float> meter_stops;  // the meter's reading when the exposure was automatic
  BlendOutcome blending = BlendOutcome::kNone;
  uint64_t blended_draws = 0;      // dynamic-light and transparent draws
  uint32_t bytes_per_pixel = 0;    // of the scheme's colour targets, per sample
  uint32_t edram_tiles = 0;        // of the lighting target set (colours + depth)
  uint32_t predicated_passes = 1;  // of the lighting target set
};

struct FrameResult {
  core::ImageRgba8 display;     // the tone-mapped 8-bit image (alpha 255)
  core::ImageRgba32f exposed;   // reconstructed exposed radiance from the targets, before bloom (alpha 1)
  core::ImageRgba32f radiance;  // scene-referred: exposed / 2^exposure_stops, cd/m^2 (alpha 1)
  std::vector<raster::SurfaceImage> targets;  // the scheme's packed colour targets, as copied out
  std::vector<std::string> target_names;      // "rt0 k_8_8_8_8", ...
  FrameStats stats;
};

// Everything a scene needs before any frame: built once, shared by every scheme (compare renders eight).
struct PreparedScene;
core::Expected<std::shared_ptr<const PreparedScene>> PrepareScene(const scenes::Scene& scene,
                                                                  const PrepareOptions& options = {});
// Time PrepareScene took, for --stats.
double PrepareSeconds(const PreparedScene& prepared);
// The light map the scene was prepared with (PrepareOptions::lightmap), or null.
const FrameLightmap* PreparedLightmap(const PreparedScene& prepared);
// Warnings of the material mapping (scenes/material_mapping.h), one line each, for the CLI to print.
const std::vector<std::string>& PrepareWarnings(const PreparedScene& prepared);

// Errors: sizes outside the renderer's limits or above kMaxFramePixelSamples (the frame keeps several
// full-size float images: 8192 x 8192 at 4x would need tens of GiB), a scene the camera cannot project
// (ClipFromWorld's errors).
inline constexpr uint64_t kMaxFramePixelSamples = 1ull << 25;  // e.g. 4096 x 4096 at 2x, 8192 x 4096 at 1x
core::Expected<FrameResult> RenderFrame(const PreparedScene& prepared, const FrameOptions& options);
// RenderFrame's size checks alone (the same one-line errors), for callers that check options before long
// work of their own (the CLI, before a first-use light-map bake).
core::Status CheckFrameSize(uint32_t width_px, uint32_t height_px, formats::MsaaSamples msaa);

}  // namespace xs::frame
