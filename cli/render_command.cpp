// `xenoscope render`: a scene (a glTF file or a built-in name, scenes/builtin_scenes.h) rendered either as
// the full Halo 3 frame under an HDR scheme (frame/frame.h; the default, scheme 7e3) or, with --format, drawn
// unlit (scenes/unlit_draw.h) into one colour render target of that format and a D24S8 depth target — the
// format-level form of the rasterizer issue. Parsing and printing only.
//   xenoscope render SCENE [--scheme S] [--exposure STOPS|auto] [--width 1152] [--height 640] [--msaa 1|2|4]
//                    [--threads N] [--out FILE.png] [--hdr-out FILE.exr] [--raw FILE] [--stats]
//                    [--float-blend emulate|skip] [--display pwl|srgb] [--no-bloom]
//                    [--envmap FILE [--envmap-rotation DEG] [--envmap-scale STOPS]] [--sky preetham|cie|none]
//                    [--turbidity T] [--sun-elevation DEG] [--sun-azimuth DEG] [--sun on|off]
//                    [--ground-albedo A] [--background environment|none|R,G,B]   (cli/scene_options.h)
//   xenoscope render SCENE --format FMT [--width ...] [--msaa ...] [--threads N] [--out FILE.png|.exr]
//                    [--raw FILE] [--reference] [--float-blend refuse|host]
// Frame form: --out is the tone-mapped display PNG, --hdr-out the reconstructed scene-referred radiance
//   (cd/m^2, 32-bit float EXR), --raw the scheme's packed colour targets one after the other (target 0
//   first), each as below; --stats prints the passes with their times, draws, EDRAM tiles and
//   predicated-tiling passes.
// Unlit form:
// --out: every sample decoded with DecodePixel, the samples of a pixel averaged in binary32 (summed in
//   sample order, times 1/samples: a display average, not the hardware resolve); .png stores the decoded
//   linear value x 255, clamped to [0, 255] and rounded (not tone-mapped, no sRGB curve: values above 1
//   saturate); .exr stores the averaged floats (32-bit). Alpha is the decoded alpha in both.
// --raw: SurfaceImage::words, little-endian: row-major, top row first, one 32-bit word per sample (two, low
//   dword first, for 64bpp formats), the samples of a pixel consecutive in sample order.
// Files are written atomically; nothing is written when anything fails before writing. Exit status: 0 on
// success, 2 for bad input (options, scene file, a draw the hardware refuses), 1 when writing fails.
// Progress lines go to stderr only when it is a terminal.
#include <unistd.h>

#include <algorithm>
#include <cctype>
#include <chrono>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <filesystem>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "cli/cli_common.h"
#include "cli/commands.h"
#include "cli/scene_lightmap.h"
#include "cli/scene_options.h"
#include "cli/scene_source.h"
#include "core/atomic_file.h"
#include "core/image_io.h"
#include "core/parse_number.h"
#include "core/stopwatch.h"
#include "core/terminal_progress.h"
#include "frame/frame.h"
#include "raster/renderer.h"
#include "raster/surface_readout.h"
#include "scenes/gltf_loader.h"
#include "scenes/unlit_draw.h"
#include "xenos_formats/color_format.h"
#include "xenos_formats/edram.h"
#include "xenos_formats/rt_pixel_codec.h"

namespace xs::cli {
namespace {

constexpr const char* kCommand = "render";  // as in "xenoscope render: ..."

struct RenderOptions {
  std::string scene;
  uint32_t width = 1152;
  uint32_t height = 640;
  std::string format;  // set: the unlit form
  std::string scheme;  // the frame form's HDR scheme (default 7e3)
  std::string exposure = "auto";
  std::string hdr_out;
  SceneLightmapOptions lightmap;
  bool stats = false;
  bool no_bloom = false;
  std::string display = "pwl";
  uint32_t prt_strata = frame::PrepareOptions{}.prt_strata;
  bool frame_only_given = false;  // --display or --prt-strata given on the command line
  uint32_t msaa = 1;
  int threads = kDefaultThreads;  // the hardware concurrency
  std::string out;
  std::string raw;
  bool reference = false;
  std::string float_blend;        // unlit: refuse (default) | host; frame: emulate (default) | skip
  SceneLightingOptions lighting;  // frame: --envmap, --sky, --background, ... (cli/scene_options.h)
};

std::string LowerExtension(const std::string& path) {
  std::string ext = std::filesystem::path(path).extension().string();
  std::transform(ext.begin(), ext.end(), ext.begin(),
                 [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  return ext;
}

// The folder a file would be written into must exist (checked before rendering, so that the common mistake
// fails with nothing written).
std::optional<std::string> MissingFolder(const std::string& path) {
  std::filesystem::path folder = std::filesystem::path(path).parent_path();
  if (folder.empty()) folder = ".";
  std::error_code ec;
  if (std::filesystem::is_directory(folder, ec)) return std::nullopt;
  return "cannot write '" + path + "': no folder '" + folder.string() + "'";
}

// Writes the outputs one by one; when one fails, the ones already written are removed again, so a failed
// command leaves no file behind.
class OutputWriter {
 public:
  explicit OutputWriter(core::TerminalProgress& progress) : progress_(progress) {}
  // Runs `write` for a non-empty `path`; false (and the error printed, earlier outputs removed) on failure.
  template <typename WriteFn>
  bool Write(const std::string& path, const WriteFn& write) {
    if (path.empty()) return true;
    progress_.Stage("writing " + path);
    const core::Status status = write();
    if (!status) {
      progress_.Done();
      for (const std::string& p : written_) std::remove(p.c_str());
      PrintError(kCommand, status.error().message);
      return false;
    }
    written_.push_back(path);
    return true;
  }

 private:
  core::TerminalProgress& progress_;
  std::vector<std::string> written_;
};

int RunUnlitRender(const RenderOptions& options) {
  const std::optional<formats::ColorFormat> format = formats::ParseColorFormat(options.format);
  if (!format) {
    PrintError(kCommand, "unknown colour format '" + options.format +
                             "' (accepted: " + formats::ColorFormatNameList() + ")");
    return kExitBadInput;
  }
  const std::optional<formats::MsaaSamples> msaa = formats::MsaaFromSampleCount(options.msaa);
  if (!msaa) {
    PrintError(kCommand, "--msaa must be 1, 2 or 4");
    return kExitBadInput;
  }
  if (!options.out.empty()) {
    const std::string ext = LowerExtension(options.out);
    if (ext != ".png" && ext != ".exr") {
      PrintError(kCommand,
                 "--out '" + options.out + "': unknown image type '" + ext + "' (accepted: .png, .exr)");
      return kExitBadInput;
    }
  }
  if (!options.out.empty() && options.out == options.raw) {
    PrintError(kCommand, "--out and --raw name the same file '" + options.out + "'");
    return kExitBadInput;
  }
  for (const std::string* path : {&options.out, &options.raw}) {
    if (path->empty()) continue;
    if (const std::optional<std::string> missing = MissingFolder(*path)) {
      PrintError(kCommand, *missing);
      return kExitBadInput;
    }
  }

  core::TerminalProgress progress("xenoscope render");
  const auto start = std::chrono::steady_clock::now();
  progress.Stage("loading " + options.scene);
  core::Expected<scenes::Scene> scene = LoadSceneArgument(options.scene);
  if (!scene) {
    progress.Done();
    PrintError(kCommand, scene.error().message);
    return kExitBadInput;
  }
  const double load_s = core::SecondsSince(start);
  progress.Done();
  for (const std::string& warning : scene->warnings) PrintWarning(kCommand, warning);

  const auto render_start = std::chrono::steady_clock::now();
  progress.Stage("drawing");
  const float aspect = static_cast<float>(options.width) / static_cast<float>(options.height);
  core::Expected<scenes::UnlitDraws> draws = scenes::BuildUnlitDraws(*scene, scene->camera, aspect);
  if (!draws) {
    progress.Done();
    PrintError(kCommand, options.scene + ": " + draws.error().message);
    return kExitBadInput;
  }
  raster::RendererOptions renderer_options;
  renderer_options.threads = ResolveThreads(options.threads);
  renderer_options.reference = options.reference;
  if (!options.float_blend.empty() && options.float_blend != "host" && options.float_blend != "refuse") {
    PrintError(kCommand, "--float-blend '" + options.float_blend + "': with --format, refuse or host");
    return kExitBadInput;
  }
  renderer_options.float_blend =
      options.float_blend == "host" ? raster::FloatBlendPolicy::kHost : raster::FloatBlendPolicy::kRefuse;
  raster::Renderer renderer(renderer_options);
  const raster::TargetSetup targets = scenes::UnlitTargets(options.width, options.height, *format, *msaa);
  core::Expected<raster::PassOutput> frame =
      scenes::RenderUnlit(renderer, targets, *scene, *draws, {0.0f, 0.0f, 0.0f, 1.0f});
  progress.Done();
  if (!frame) {
    PrintError(kCommand, options.scene + ": " + frame.error().message);
    return kExitBadInput;
  }
  const double render_s = core::SecondsSince(render_start);
  const raster::SurfaceImage& color = frame->colors.at(0);

  // Outputs: raw first, then the image; if the second fails the first is removed again.
  OutputWriter writer(progress);
  if (!writer.Write(options.raw, [&] {
        return core::WriteFileAtomically(options.raw, raster::SurfaceBytesLittleEndian(color));
      }))
    return kExitRuntimeFailure;
  if (!writer.Write(options.out, [&] {
        const core::ImageRgba32f decoded = raster::DecodeSamplesAveraged(color);
        return LowerExtension(options.out) == ".exr"
                   ? core::WriteImageExr(options.out, decoded, core::ExrPixelType::kFloat)
                   : core::WriteImagePng8(options.out, raster::ToUnorm8Display(decoded));
      }))
    return kExitRuntimeFailure;
  progress.Done();

  const raster::PassStats& stats = frame->stats;
  std::printf(
      "%s: %ux%u %s %s MSAA, %llu triangles (%llu after clipping and culling) in %llu draws, %u EDRAM tiles, "
      "%u predicated-tiling pass%s, %d threads%s; load %.3f s, render %.3f s%s\n",
      options.scene.c_str(), options.width, options.height,
      std::string(formats::ColorFormatName(*format)).c_str(), std::string(formats::MsaaName(*msaa)).c_str(),
      static_cast<unsigned long long>(stats.triangles_in),
      static_cast<unsigned long long>(stats.triangles_setup), static_cast<unsigned long long>(stats.draws),
      stats.edram_tiles, stats.bands, stats.bands == 1 ? "" : "es", renderer_options.threads,
      options.reference ? " (reference path)" : "", load_s, render_s,
      color.samples > 1 && !options.out.empty() ? "; image: samples averaged in f32" : "");
  return 0;
}

// The frame form: the full Halo 3 frame under an HDR scheme.
int RunFrameRender(const RenderOptions& options) {
  const std::optional<formats::HdrScheme> scheme =
      formats::ParseHdrScheme(options.scheme.empty() ? "7e3" : options.scheme);
  if (!scheme) {
    PrintError(kCommand, "unknown HDR scheme '" + options.scheme +
                             "' (accepted: fp32, 16f, 7e3, 10bit, 8bit, 16bit, dual8+8 (= dual), dual8+10)");
    return kExitBadInput;
  }
  const std::optional<formats::MsaaSamples> msaa = formats::MsaaFromSampleCount(options.msaa);
  if (!msaa) {
    PrintError(kCommand, "--msaa must be 1, 2 or 4");
    return kExitBadInput;
  }
  std::optional<float> exposure_stops;
  if (options.exposure != "auto") {
    const core::Expected<float> value = core::ParseFloatInput(options.exposure);
    if (!value || !std::isfinite(*value) || *value < -64.0f || *value > 64.0f) {
      PrintError(kCommand, "--exposure '" + options.exposure + "': a number of stops in [-64, 64], or auto");
      return kExitBadInput;
    }
    exposure_stops = *value;
  }
  if (!options.float_blend.empty() && options.float_blend != "emulate" && options.float_blend != "skip") {
    PrintError(kCommand, "--float-blend '" + options.float_blend + "': with --scheme, emulate or skip");
    return kExitBadInput;
  }
  if (options.reference) {
    PrintError(kCommand, "--reference applies to the unlit form (--format) only");
    return kExitBadInput;
  }
  if (!options.out.empty() && LowerExtension(options.out) != ".png") {
    PrintError(kCommand, "--out '" + options.out + "': the display image is a .png (use --hdr-out for .exr)");
    return kExitBadInput;
  }
  if (!options.hdr_out.empty() && LowerExtension(options.hdr_out) != ".exr") {
    PrintError(kCommand, "--hdr-out '" + options.hdr_out + "': must be an .exr");
    return kExitBadInput;
  }
  const std::vector<const std::string*> outputs = {&options.out, &options.hdr_out, &options.raw};
  for (size_t i = 0; i < outputs.size(); ++i) {
    if (outputs[i]->empty()) continue;
    for (size_t j = i + 1; j < outputs.size(); ++j)
      if (*outputs[i] == *outputs[j]) {
        PrintError(kCommand, "two outputs name the same file '" + *outputs[i] + "'");
        return kExitBadInput;
      }
    if (const std::optional<std::string> missing = MissingFolder(*outputs[i])) {
      PrintError(kCommand, *missing);
      return kExitBadInput;
    }
  }

  const auto start = std::chrono::steady_clock::now();
  core::TerminalProgress progress("xenoscope render");
  progress.Stage("loading " + options.scene);
  core::Expected<scenes::Scene> scene = LoadSceneArgument(options.scene);
  progress.Done();
  if (!scene) {
    PrintError(kCommand, scene.error().message);
    return kExitBadInput;
  }
  if (core::Status applied =
          ApplySceneOptions(options.lighting, options.width, options.height, scene.value());
      !applied) {
    PrintError(kCommand, applied.error().message);
    return kExitBadInput;
  }
  for (const std::string& warning : scene->warnings) PrintWarning(kCommand, warning);
  const int threads = ResolveThreads(options.threads);
  const bool terminal = isatty(STDERR_FILENO) == 1;
  frame::PrepareOptions prepare_options;
  prepare_options.progress = terminal;
  prepare_options.prt_strata = options.prt_strata;
  // RenderFrame's size limits, checked before a first-use light-map bake (which can take a minute).
  if (core::Status size = frame::CheckFrameSize(options.width, options.height, *msaa); !size) {
    PrintError(kCommand, "--width, --height, --msaa: " + size.error().message);
    return kExitBadInput;
  }
  core::Expected<std::shared_ptr<const frame::FrameLightmap>> lightmap =
      ResolveSceneLightmap(options.lightmap, options.scene, *scene, terminal);
  if (!lightmap) {
    PrintError(kCommand, lightmap.error().message);
    return kExitBadInput;
  }
  prepare_options.lightmap = *lightmap;
  core::Expected<std::shared_ptr<const frame::PreparedScene>> prepared =
      frame::PrepareScene(*scene, prepare_options);
  if (!prepared) {
    PrintError(kCommand, prepared.error().message);
    return kExitBadInput;
  }
  for (const std::string& warning : frame::PrepareWarnings(**prepared)) PrintWarning(kCommand, warning);
  frame::FrameOptions frame_options;
  frame_options.scheme = *scheme;
  frame_options.width_px = options.width;
  frame_options.height_px = options.height;
  frame_options.msaa = *msaa;
  frame_options.threads = threads;
  frame_options.exposure_stops = exposure_stops;
  frame_options.bloom = !options.no_bloom;
  frame_options.display =
      options.display == "srgb" ? shaders::DisplayTransfer::kSrgb : shaders::DisplayTransfer::kPwlGamma;
  frame_options.float_blend =
      options.float_blend == "skip" ? frame::FloatBlend::kSkipBlendedDraws : frame::FloatBlend::kEmulate;
  frame_options.progress = terminal;
  core::Expected<frame::FrameResult> result = frame::RenderFrame(**prepared, frame_options);
  if (!result) {
    PrintError(kCommand, options.scene + ": " + result.error().message);
    return kExitBadInput;
  }

  OutputWriter writer(progress);
  if (!writer.Write(options.raw, [&] {
        std::vector<uint8_t> bytes;
        for (const raster::SurfaceImage& target : result->targets) {
          const std::vector<uint8_t> b = raster::SurfaceBytesLittleEndian(target);
          bytes.insert(bytes.end(), b.begin(), b.end());
        }
        return core::WriteFileAtomically(options.raw, bytes);
      }))
    return kExitRuntimeFailure;
  if (!writer.Write(options.hdr_out, [&] {
        return core::WriteImageExr(options.hdr_out, result->radiance, core::ExrPixelType::kFloat);
      }))
    return kExitRuntimeFailure;
  if (!writer.Write(options.out, [&] { return core::WriteImagePng8(options.out, result->display); }))
    return kExitRuntimeFailure;
  progress.Done();

  const frame::FrameStats& stats = result->stats;
  std::string targets;
  for (const std::string& name : result->target_names) targets += (targets.empty() ? "" : " + ") + name;
  std::printf(
      "%s: %ux%u scheme %s (%s), %s MSAA, exposure %+.3f stops%s, %u bytes/pixel, %u EDRAM tiles, %u "
      "predicated-tiling pass%s, blending %s (%llu blended draws), %d threads; prepare %.3f s, frame %.3f s, "
      "total %.3f s\n",
      options.scene.c_str(), options.width, options.height, scheme->Name().c_str(), targets.c_str(),
      std::string(formats::MsaaName(*msaa)).c_str(), stats.exposure_stops, exposure_stops ? "" : " (auto)",
      stats.bytes_per_pixel, stats.edram_tiles, stats.predicated_passes,
      stats.predicated_passes == 1 ? "" : "es", frame::BlendOutcomeName(stats.blending),
      static_cast<unsigned long long>(stats.blended_draws), threads, frame::PrepareSeconds(**prepared),
      stats.total_seconds, core::SecondsSince(start));
  if (*lightmap)
    std::printf("  light map: %s pages, %s\n", frame::LightmapSourceName((*lightmap)->frame_options.source),
                (*lightmap)->origin.c_str());
  else
    std::printf("  light map: none (sky probe x PRT)\n");
  if (options.stats) {
    std::printf("  %-28s %10s %8s %10s %7s %7s\n", "pass", "ms", "draws", "triangles", "tiles", "bands");
    std::printf("  %-28s %10.2f\n", "prepare", frame::PrepareSeconds(**prepared) * 1e3);
    for (const frame::PassStats& p : stats.passes)
      std::printf("  %-28s %10.2f %8llu %10llu %7u %7u\n", p.name.c_str(), p.seconds * 1e3,
                  static_cast<unsigned long long>(p.draws), static_cast<unsigned long long>(p.triangles),
                  p.edram_tiles, p.predicated_passes);
  }
  return 0;
}

int RunRender(const RenderOptions& options) {
  if (!options.format.empty() && !options.scheme.empty()) {
    PrintError(kCommand, "--format (unlit, one target) and --scheme (the full frame) exclude each other");
    return kExitBadInput;
  }
  if (!options.format.empty()) {
    if (!options.hdr_out.empty() || options.stats || options.no_bloom || options.exposure != "auto" ||
        options.frame_only_given) {
      PrintError(
          kCommand,
          "--hdr-out, --stats, --no-bloom, --exposure, --display and --prt-strata belong to the frame form "
          "(--scheme)");
      return kExitBadInput;
    }
    return RunUnlitRender(options);
  }
  return RunFrameRender(options);
}

}  // namespace

void AddRenderCommand(CLI::App& app, int& exit_code) {
  auto options = std::make_shared<RenderOptions>();
  CLI::App* cmd = app.add_subcommand(
      "render",
      "Render a scene: the full Halo 3 frame under an HDR scheme (default), or --format FMT: drawn unlit "
      "into one render target of that format");
  cmd->add_option("scene", options->scene,
                  "a built-in scene (xenoscope scenes) or a glTF 2.0 file (.gltf, .glb)")
      ->required();
  cmd->add_option("--scheme", options->scheme,
                  "HDR scheme of the frame: fp32, 16f, 7e3 (default), 10bit, 8bit, 16bit, dual8+8, dual8+10");
  cmd->add_option("--exposure", options->exposure, "exposure in stops, or auto (metered)")
      ->capture_default_str();
  cmd->add_option("--hdr-out", options->hdr_out, "frame: the reconstructed scene-referred radiance (.exr)");
  cmd->add_flag("--stats", options->stats, "frame: timings per pass, draws, EDRAM tiles");
  cmd->add_flag("--no-bloom", options->no_bloom, "frame: no bloom");
  AddSceneLightingOptions(*cmd, options->lighting);
  AddSceneLightmapOptions(*cmd, options->lightmap);
  cmd->add_option("--prt-strata", options->prt_strata,
                  "frame: PRT bake quality, strata x strata visibility rays per vertex (0 = no shadowing)")
      ->check(CLI::Range(0u, 64u))
      ->capture_default_str();
  cmd->add_option("--display", options->display, "frame: display transfer, pwl (the console's) or srgb")
      ->check(CLI::IsMember({"pwl", "srgb"}))
      ->capture_default_str();
  cmd->add_option("--width", options->width, "render-target width in pixels")
      ->check(CLI::Range(1u, formats::kEdramMaxSurfaceWidthPx))
      ->capture_default_str();
  cmd->add_option("--height", options->height, "render-target height in pixels")
      ->check(CLI::Range(1u, formats::kEdramMaxSurfaceHeightPx))
      ->capture_default_str();
  cmd->add_option("--format", options->format,
                  "the unlit form: colour render-target format (any; e.g. 8888, 7e3, 16f)");
  cmd->add_option("--msaa", options->msaa, "samples per pixel: 1, 2 or 4")->capture_default_str();
  cmd->add_option("--threads", options->threads,
                  "worker threads (0 = synchronous; default: the hardware concurrency)")
      ->check(CLI::Range(0, 256));
  cmd->add_option(
      "--out", options->out,
      "frame: the display .png; unlit: .png (decoded linear x 255, clamped, not tone-mapped) or .exr "
      "(decoded floats), MSAA samples averaged");
  cmd->add_option("--raw", options->raw,
                  "raw packed render-target words, little-endian, row-major, samples of a pixel consecutive "
                  "(frame: every target of the scheme, target 0 first)");
  cmd->add_flag("--reference", options->reference, "every fast path off (same bytes, slower)");
  cmd->add_option("--float-blend", options->float_blend,
                  "blending into fp16/fp32 targets, one word per meaning: frame: emulate (default, the "
                  "console's resolve + read-back) or skip (drop the blended draws); unlit: refuse (default, "
                  "the hardware: an error) or host (binary32 blend, what-if)")
      ->check(CLI::IsMember({"refuse", "host", "emulate", "skip"}));
  cmd->callback([options, cmd, &exit_code] {
    options->frame_only_given = cmd->count("--display") > 0 || cmd->count("--prt-strata") > 0;
    exit_code = RunRender(*options);
  });
}

}  // namespace xs::cli
