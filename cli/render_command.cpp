// `xenoscope render`: a glTF scene drawn unlit (scenes/unlit_draw.h) into one colour render target and a
// D24S8 depth target, then written as an image and/or the raw packed render-target words. Parsing and
// printing only.
//   xenoscope render SCENE.gltf|.glb [--width 1152] [--height 640] [--format FMT] [--msaa 1|2|4]
//                    [--threads N] [--out FILE.png|.exr] [--raw FILE] [--reference] [--float-blend
//                    refuse|host]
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
#include <cstdint>
#include <cstdio>
#include <filesystem>
#include <memory>
#include <optional>
#include <string>
#include <thread>
#include <vector>

#include "cli/commands.h"
#include "core/atomic_file.h"
#include "core/image_io.h"
#include "core/terminal_progress.h"
#include "raster/renderer.h"
#include "raster/surface_image.h"
#include "scenes/gltf_loader.h"
#include "scenes/unlit_draw.h"
#include "xenos_formats/color_format.h"
#include "xenos_formats/edram.h"
#include "xenos_formats/rt_pixel_codec.h"

namespace xs::cli {
namespace {

constexpr int kExitBadInput = 2;
constexpr int kExitWriteFailed = 1;

struct RenderOptions {
  std::string scene;
  uint32_t width = 1152;
  uint32_t height = 640;
  std::string format = "8_8_8_8";
  uint32_t msaa = 1;
  int threads = -1;  // -1: hardware concurrency
  std::string out;
  std::string raw;
  bool reference = false;
  std::string float_blend = "refuse";
};

void PrintError(const std::string& message) {
  std::fprintf(stderr, "xenoscope render: %s\n", message.c_str());
}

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

double Seconds(std::chrono::steady_clock::time_point since) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - since).count();
}

int RunRender(const RenderOptions& options) {
  const std::optional<ColorFormat> format = ParseColorFormat(options.format);
  if (!format) {
    PrintError("unknown colour format '" + options.format + "' (accepted: " + ColorFormatNameList() + ")");
    return kExitBadInput;
  }
  const std::optional<MsaaSamples> msaa = MsaaFromSampleCount(options.msaa);
  if (!msaa) {
    PrintError("--msaa must be 1, 2 or 4");
    return kExitBadInput;
  }
  if (!options.out.empty()) {
    const std::string ext = LowerExtension(options.out);
    if (ext != ".png" && ext != ".exr") {
      PrintError("--out '" + options.out + "': unknown image type '" + ext + "' (accepted: .png, .exr)");
      return kExitBadInput;
    }
  }
  if (!options.out.empty() && options.out == options.raw) {
    PrintError("--out and --raw name the same file '" + options.out + "'");
    return kExitBadInput;
  }
  for (const std::string* path : {&options.out, &options.raw}) {
    if (path->empty()) continue;
    if (const std::optional<std::string> missing = MissingFolder(*path)) {
      PrintError(*missing);
      return kExitBadInput;
    }
  }

  TerminalProgress progress("xenoscope render");
  const auto start = std::chrono::steady_clock::now();
  progress.Stage("loading " + options.scene);
  Expected<Scene> scene = LoadGltf(options.scene);
  if (!scene) {
    progress.Done();
    PrintError(scene.error().message);
    return kExitBadInput;
  }
  const double load_s = Seconds(start);
  progress.Done();
  for (const std::string& warning : scene->warnings) PrintError("warning: " + warning);

  const auto render_start = std::chrono::steady_clock::now();
  progress.Stage("drawing");
  const float aspect = static_cast<float>(options.width) / static_cast<float>(options.height);
  Expected<UnlitDraws> draws = BuildUnlitDraws(*scene, scene->camera, aspect);
  if (!draws) {
    progress.Done();
    PrintError(options.scene + ": " + draws.error().message);
    return kExitBadInput;
  }
  raster::RendererOptions renderer_options;
  renderer_options.threads = options.threads >= 0
                                 ? options.threads
                                 : static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
  renderer_options.reference = options.reference;
  renderer_options.float_blend =
      options.float_blend == "host" ? raster::FloatBlendPolicy::kHost : raster::FloatBlendPolicy::kRefuse;
  raster::Renderer renderer(renderer_options);
  const raster::TargetSetup targets = UnlitTargets(options.width, options.height, *format, *msaa);
  Expected<raster::FrameOutput> frame =
      RenderUnlit(renderer, targets, *scene, *draws, {0.0f, 0.0f, 0.0f, 1.0f});
  progress.Done();
  if (!frame) {
    PrintError(options.scene + ": " + frame.error().message);
    return kExitBadInput;
  }
  const double render_s = Seconds(render_start);
  const raster::SurfaceImage& color = frame->colors.at(0);

  // Outputs: raw first, then the image; if the second fails the first is removed again.
  std::vector<std::string> written;
  const auto fail_write = [&](const std::string& message) {
    progress.Done();
    for (const std::string& path : written) std::remove(path.c_str());
    PrintError(message);
    return kExitWriteFailed;
  };
  if (!options.raw.empty()) {
    progress.Stage("writing " + options.raw);
    const Status status = WriteFileAtomically(options.raw, raster::SurfaceBytesLittleEndian(color));
    if (!status) return fail_write(status.error().message);
    written.push_back(options.raw);
  }
  if (!options.out.empty()) {
    progress.Stage("writing " + options.out);
    const ImageRgba32f decoded = raster::DecodeSamplesAveraged(color);
    const Status status = LowerExtension(options.out) == ".exr"
                              ? WriteImageExr(options.out, decoded, ExrPixelType::kFloat)
                              : WriteImagePng8(options.out, raster::ToUnorm8Display(decoded));
    if (!status) return fail_write(status.error().message);
  }
  progress.Done();

  const raster::FrameStats& stats = frame->stats;
  std::printf(
      "%s: %ux%u %s %s MSAA, %llu triangles (%llu after clipping and culling) in %llu draws, %u EDRAM tiles, "
      "%u predicated-tiling pass%s, %d threads%s; load %.3f s, render %.3f s%s\n",
      options.scene.c_str(), options.width, options.height, std::string(ColorFormatName(*format)).c_str(),
      std::string(MsaaName(*msaa)).c_str(), static_cast<unsigned long long>(stats.triangles_in),
      static_cast<unsigned long long>(stats.triangles_setup), static_cast<unsigned long long>(stats.draws),
      stats.edram_tiles, stats.passes, stats.passes == 1 ? "" : "es", renderer_options.threads,
      options.reference ? " (reference path)" : "", load_s, render_s,
      color.samples > 1 && !options.out.empty() ? "; image: samples averaged in f32" : "");
  return 0;
}

}  // namespace

void AddRenderCommand(CLI::App& app, int& exit_code) {
  auto options = std::make_shared<RenderOptions>();
  CLI::App* cmd = app.add_subcommand(
      "render",
      "Draw a glTF scene unlit (base colour x COLOR_0 x texture) into a render target and write it");
  cmd->add_option("scene", options->scene, "glTF 2.0 file (.gltf or .glb)")->required();
  cmd->add_option("--width", options->width, "render-target width in pixels")
      ->check(CLI::Range(1u, kEdramMaxSurfaceWidthPx))
      ->capture_default_str();
  cmd->add_option("--height", options->height, "render-target height in pixels")
      ->check(CLI::Range(1u, kEdramMaxSurfaceHeightPx))
      ->capture_default_str();
  cmd->add_option("--format", options->format, "colour render-target format (any; e.g. 8888, 7e3, 16f)")
      ->capture_default_str();
  cmd->add_option("--msaa", options->msaa, "samples per pixel: 1, 2 or 4")->capture_default_str();
  cmd->add_option("--threads", options->threads,
                  "worker threads (0 = synchronous; default: the hardware concurrency)")
      ->check(CLI::Range(0, 256));
  cmd->add_option(
      "--out", options->out,
      "image: .png (decoded linear x 255, clamped, not tone-mapped) or .exr (decoded floats); MSAA "
      "samples averaged");
  cmd->add_option("--raw", options->raw,
                  "raw packed render-target words, little-endian, row-major, samples of a pixel consecutive");
  cmd->add_flag("--reference", options->reference, "every fast path off (same bytes, slower)");
  cmd->add_option("--float-blend", options->float_blend,
                  "blending into fp16/fp32 targets: refuse (hardware) or host (what-if)")
      ->check(CLI::IsMember({"refuse", "host"}))
      ->capture_default_str();
  cmd->callback([options, &exit_code] { exit_code = RunRender(*options); });
}

}  // namespace xs::cli
