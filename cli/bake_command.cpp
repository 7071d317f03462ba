// `xenoscope bake tables` and `xenoscope bake sky`: offline bakes written as float EXRs. Parsing and printing
// only; the maths is bake/area_specular_tables.h (Halo 3's area-specular C/D tables),
// shaders_cpp/math/sky_map.h (Preetham / CIE clear sky, sun disk, equirect layout) and
// shaders_cpp/math/sh_projection.h (SH of the sky).
//   xenoscope bake tables [--out DIR] [--resolution talk|default|RxV] [--quadrature N]
//     RxV: R roughness samples (image height) by V view samples (image width); talk = 16x8, default = 32x32.
//     N: midpoints per axis of the (u, φ) quadrature (u_count = phi_count = N; default 512).
//     Writes DIR/area_specular_cc0236.exr, _dd0236.exr, _c78d78.exr (V × R px, RGBA float). All three are
//     first written beside their final names and renamed only once all three exist, so a failed write
//     leaves none of them.
//   xenoscope bake sky --turbidity T --sun-elevation DEG [--sun-azimuth DEG] [--model preetham|cie]
//                      [--width W] [--sun-disk] [--out FILE.exr] [--sh]
//     A W × W/2 equirect in OpenEXR's lat-long convention (sky_map.h), linear Rec.709 scene radiance (cd/m²),
//     RGBA float (the sun's disk exceeds half's range). Azimuth is measured from +Z towards +X (the map's
//     longitude), so sun = (sin az cos el, sin el, cos az cos el). Default file: sky_T<T>_e<DEG>.exr.
// Exit status: 0; 2 with one line "xenoscope bake …: …" for an invalid option (nothing is written); 1 when a
// file cannot be written. Progress stage lines go to stderr only when it is a terminal.
#include <unistd.h>
#include <algorithm>

#include <array>
#include <cctype>
#include <charconv>
#include <chrono>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <memory>
#include <numbers>
#include <optional>
#include <string>
#include <system_error>
#include <vector>

#include "bake/area_specular_tables.h"
#include "cli/cli_common.h"
#include "cli/commands.h"
#include "core/atomic_file.h"
#include "core/image_io.h"
#include "core/signal_cleanup.h"
#include "core/stopwatch.h"
#include "core/terminal_progress.h"
#include "shaders_cpp/math/sh_basis.h"
#include "shaders_cpp/math/sh_projection.h"
#include "shaders_cpp/math/sky_map.h"
#include "shaders_cpp/math/sun_disk.h"

namespace xs::cli {
namespace {

// Limits of the options (choices, not hardware: they keep a typo from starting an hour-long bake).
constexpr int kMaxTableSamples = 1024;  // per axis of the tables
constexpr int kMaxQuadrature = 16384;   // midpoints per quadrature axis
constexpr int kMinSkyWidthPx = 16;
constexpr int kMaxSkyWidthPx = 8192;
constexpr double kMinTurbidity = 1.0;  // sky_preetham.h MakePreethamSky accepts [1, 30]
constexpr double kMaxTurbidity = 30.0;

struct BakeTablesOptions {
  std::string out_dir = ".";
  std::string resolution = "default";
  std::string quadrature = "512";
};

struct BakeSkyOptions {
  std::string turbidity;
  std::string sun_elevation_deg;
  std::string sun_azimuth_deg = "0";
  std::string model = "preetham";
  std::string width_px = "512";
  std::string out;
  bool sun_disk = false;
  bool sh = false;
};

std::string Trim(const std::string& text) {
  const auto blank = [](unsigned char c) { return c == ' ' || c == '\t' || c == '\r' || c == '\n'; };
  size_t begin = 0, end = text.size();
  while (begin < end && blank(static_cast<unsigned char>(text[begin]))) ++begin;
  while (end > begin && blank(static_cast<unsigned char>(text[end - 1]))) --end;
  return text.substr(begin, end - begin);
}

// A finite decimal number, the whole text.
std::optional<double> ParseDouble(const std::string& text) {
  const std::string trimmed = Trim(text);
  if (trimmed.empty()) return std::nullopt;
  const char* begin = trimmed.c_str();
  char* end = nullptr;
  const double value = std::strtod(begin, &end);
  if (end != begin + trimmed.size() || !std::isfinite(value)) return std::nullopt;
  return value;
}

// A decimal integer, the whole text.
std::optional<int64_t> ParseInt(const std::string& text) {
  const std::string trimmed = Trim(text);
  int64_t value = 0;
  const char* begin = trimmed.data();
  const char* end = begin + trimmed.size();
  const auto [ptr, ec] = std::from_chars(begin, end, value);
  if (trimmed.empty() || ec != std::errc() || ptr != end) return std::nullopt;
  return value;
}

std::string LowerExtension(const std::string& path) {
  std::string ext = std::filesystem::path(path).extension().string();
  std::transform(ext.begin(), ext.end(), ext.begin(),
                 [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  return ext;
}

std::string FormatG(double value) {
  std::array<char, 64> text{};
  std::snprintf(text.data(), text.size(), "%g", value);
  return text.data();
}

std::string FileBytesText(const std::string& path) {
  std::error_code error;
  const std::uintmax_t bytes = std::filesystem::file_size(path, error);
  return error ? std::string("? bytes") : std::to_string(bytes) + " bytes";
}

// --- bake tables ---------------------------------------------------------------------------------------

std::optional<bake::AreaSpecularTableResolution> ParseResolution(const std::string& text, std::string& why) {
  if (text == "talk") return bake::kAreaSpecularTalkResolution;
  if (text == "default") return bake::kAreaSpecularDefaultResolution;
  const size_t x = text.find_first_of("xX");
  if (x != std::string::npos) {
    const std::optional<int64_t> roughness = ParseInt(text.substr(0, x));
    const std::optional<int64_t> view = ParseInt(text.substr(x + 1));
    if (roughness && view && *roughness >= 1 && *roughness <= kMaxTableSamples && *view >= 1 &&
        *view <= kMaxTableSamples) {
      return bake::AreaSpecularTableResolution{static_cast<int>(*view), static_cast<int>(*roughness)};
    }
  }
  why = "--resolution '" + text + "' is not talk, default or RxV (R roughness by V view samples, each 1.." +
        std::to_string(kMaxTableSamples) + ")";
  return std::nullopt;
}

int RunBakeTables(const BakeTablesOptions& options) {
  constexpr const char* kCommand = "bake tables";
  std::string why;
  const std::optional<bake::AreaSpecularTableResolution> resolution =
      ParseResolution(options.resolution, why);
  if (!resolution) {
    PrintError(kCommand, why);
    return kExitBadInput;
  }
  const std::optional<int64_t> quadrature = ParseInt(options.quadrature);
  if (!quadrature || *quadrature < 1 || *quadrature > kMaxQuadrature) {
    PrintError(kCommand, "--quadrature '" + options.quadrature + "' is not an integer in 1.." +
                             std::to_string(kMaxQuadrature));
    return kExitBadInput;
  }
  std::error_code error;
  if (!std::filesystem::is_directory(options.out_dir, error)) {
    PrintError(kCommand, "--out '" + options.out_dir + "' is not an existing folder");
    return kExitBadInput;
  }

  core::TerminalProgress progress("xenoscope bake tables");
  const bake::AreaSpecularQuadrature quad{static_cast<int>(*quadrature), static_cast<int>(*quadrature)};
  progress.Stage("integrating " + std::to_string(resolution->roughness_count) + "x" +
                 std::to_string(resolution->view_count) + " texels, quadrature " +
                 std::to_string(quad.u_count) + "x" + std::to_string(quad.phi_count));
  const auto bake_start = std::chrono::steady_clock::now();
  const shaders::AreaSpecularTables tables = bake::BakeAreaSpecularTables(*resolution, quad);
  const double bake_seconds = core::SecondsSince(bake_start);

  progress.Stage("writing");
  const auto write_start = std::chrono::steady_clock::now();
  const std::array<core::ImageRgba32f, 3> images = bake::AreaSpecularTableImages(tables);
  constexpr std::array<const char*, 3> kNames = {"area_specular_cc0236.exr", "area_specular_dd0236.exr",
                                                 "area_specular_c78d78.exr"};
  std::array<std::string, 3> finals, partials;
  for (size_t p = 0; p < kNames.size(); ++p) {
    finals[p] = (std::filesystem::path(options.out_dir) / kNames[p]).string();
    // ".<name>.tmp-<pid>-partial.exr": the temporary-name rule of core/atomic_file.h, so an interrupt removes
    // it (registered below) and the next bake removes one a SIGKILLed bake left (core/signal_cleanup.h).
    const std::string prefix = core::AtomicTemporaryPrefix(kNames[p]);  // "." + name + ".tmp-"
    core::RemoveStaleTemporaries(options.out_dir, prefix);
    partials[p] =
        (std::filesystem::path(options.out_dir) / (prefix + std::to_string(::getpid()) + "-partial.exr"))
            .string();
  }
  std::array<int, 3> slots{};
  for (size_t p = 0; p < partials.size(); ++p) slots[p] = core::RegisterTemporary(partials[p]);
  struct Unregister {
    std::array<int, 3>& slots;
    ~Unregister() {
      for (int slot : slots) core::UnregisterTemporary(slot);
    }
  } unregister{slots};
  const auto remove_partials = [&] {
    for (const std::string& partial : partials) std::filesystem::remove(partial, error);
  };
  for (size_t p = 0; p < images.size(); ++p) {
    const core::Status status = core::WriteImageExr(partials[p], images[p], core::ExrPixelType::kFloat);
    if (!status) {
      progress.Done();
      remove_partials();
      PrintError(kCommand, status.error().message);
      return kExitRuntimeFailure;
    }
  }
  for (size_t p = 0; p < images.size(); ++p) {
    std::filesystem::rename(partials[p], finals[p], error);
    if (error) {
      progress.Done();
      remove_partials();
      PrintError(kCommand, "cannot write '" + finals[p] + "': " + error.message());
      return kExitRuntimeFailure;
    }
  }
  const double write_seconds = core::SecondsSince(write_start);
  progress.Done();

  std::printf("area-specular tables: %d roughness x %d view samples, quadrature %dx%d, baked in %.3f s\n",
              tables.roughness_count, tables.view_count, quad.u_count, quad.phi_count, bake_seconds);
  for (size_t p = 0; p < finals.size(); ++p) {
    std::printf("wrote %s: %dx%d px RGBA float, %s\n", finals[p].c_str(), images[p].width, images[p].height,
                FileBytesText(finals[p]).c_str());
  }
  std::printf("written in %.3f s\n", write_seconds);
  return 0;
}

// --- bake sky ------------------------------------------------------------------------------------------

int RunBakeSky(const BakeSkyOptions& options) {
  constexpr const char* kCommand = "bake sky";
  const auto bad = [&](const std::string& message) {
    PrintError(kCommand, message);
    return kExitBadInput;
  };
  if (options.turbidity.empty()) return bad("--turbidity is required");
  if (options.sun_elevation_deg.empty()) return bad("--sun-elevation is required");
  const std::optional<double> turbidity = ParseDouble(options.turbidity);
  if (!turbidity || *turbidity < kMinTurbidity || *turbidity > kMaxTurbidity) {
    return bad("--turbidity '" + options.turbidity + "' is not a number in [1, 30]");
  }
  const std::optional<double> elevation_deg = ParseDouble(options.sun_elevation_deg);
  if (!elevation_deg || *elevation_deg < -90.0 || *elevation_deg > 90.0) {
    return bad("--sun-elevation '" + options.sun_elevation_deg + "' is not a number of degrees in [-90, 90]");
  }
  const std::optional<double> azimuth_deg = ParseDouble(options.sun_azimuth_deg);
  if (!azimuth_deg || *azimuth_deg < -360.0 || *azimuth_deg > 360.0) {
    return bad("--sun-azimuth '" + options.sun_azimuth_deg + "' is not a number of degrees in [-360, 360]");
  }
  if (options.model != "preetham" && options.model != "cie") {
    return bad("--model '" + options.model + "' is not preetham or cie");
  }
  const std::optional<int64_t> width = ParseInt(options.width_px);
  if (!width || *width < kMinSkyWidthPx || *width > kMaxSkyWidthPx || *width % 2 != 0) {
    return bad("--width '" + options.width_px + "' is not an even integer in " +
               std::to_string(kMinSkyWidthPx) + ".." + std::to_string(kMaxSkyWidthPx));
  }
  const std::string out = options.out.empty()
                              ? "sky_T" + FormatG(*turbidity) + "_e" + FormatG(*elevation_deg) + ".exr"
                              : options.out;
  if (LowerExtension(out) != ".exr") return bad("--out '" + out + "' does not end in .exr");
  const std::filesystem::path parent = std::filesystem::path(out).parent_path();
  std::error_code error;
  if (!parent.empty() && !std::filesystem::is_directory(parent, error)) {
    return bad("the folder of --out '" + out + "' does not exist");
  }

  const double elevation_rad = *elevation_deg * std::numbers::pi / 180.0;
  const double azimuth_rad = *azimuth_deg * std::numbers::pi / 180.0;
  shaders::SkyMapParams params;
  params.model = options.model == "cie" ? shaders::SkyModel::kCieClear : shaders::SkyModel::kPreetham;
  params.turbidity = *turbidity;
  params.sun_direction = {std::sin(azimuth_rad) * std::cos(elevation_rad), std::sin(elevation_rad),
                          std::cos(azimuth_rad) * std::cos(elevation_rad)};
  if (options.sun_disk) params.sun_disk = shaders::SunDisk{};
  const auto width_px = static_cast<uint32_t>(*width);
  const uint32_t height_px = width_px / 2;

  core::TerminalProgress progress("xenoscope bake sky");
  progress.Stage("rendering " + std::to_string(width_px) + "x" + std::to_string(height_px) + " equirect");
  const auto start = std::chrono::steady_clock::now();
  const shaders::SkyImageRgb32f sky = shaders::RenderSkyEquirect(params, width_px, height_px);
  core::ImageRgba32f image;
  image.width = static_cast<int>(width_px);
  image.height = static_cast<int>(height_px);
  image.pixels.resize(static_cast<size_t>(width_px) * height_px * 4);
  for (size_t i = 0; i < static_cast<size_t>(width_px) * height_px; ++i) {
    for (size_t c = 0; c < 3; ++c) image.pixels[i * 4 + c] = sky.rgb[i * 3 + c];
    image.pixels[i * 4 + 3] = 1.0f;
  }
  progress.Stage("writing " + out);
  const core::Status status = core::WriteImageExr(out, image, core::ExrPixelType::kFloat);
  if (!status) {
    progress.Done();
    PrintError(kCommand, status.error().message);
    return kExitRuntimeFailure;
  }
  std::optional<shaders::ShRgb9> sh;
  if (options.sh) {
    progress.Stage("projecting onto SH");
    sh = shaders::ProjectEquirectToSh(image.width, image.height, sky.rgb);
  }
  const double seconds = core::SecondsSince(start);
  progress.Done();

  std::printf("wrote %s: %ux%u px equirect (OpenEXR lat-long) RGBA float, %s\n", out.c_str(), width_px,
              height_px, FileBytesText(out).c_str());
  std::printf(
      "sky: %s, turbidity %g, sun elevation %g deg, azimuth %g deg, sun disk %s; radiance in cd/m2; "
      "%.3f s\n",
      options.model.c_str(), *turbidity, *elevation_deg, *azimuth_deg, options.sun_disk ? "on" : "off",
      seconds);
  if (sh) {
    std::printf("SH coefficients L_i = integral of L y_i (real SH, Condon-Shortley phase, i = l(l+1)+m):\n");
    std::printf("%5s %2s %3s %16s %16s %16s\n", "index", "l", "m", "R", "G", "B");
    for (int i = 0; i < 9; ++i) {
      const glm::dvec3& c = (*sh)[static_cast<size_t>(i)];
      std::printf("%5d %2d %3d %16.9g %16.9g %16.9g\n", i, shaders::ShBand(i), shaders::ShOrder(i), c.r, c.g,
                  c.b);
    }
  }
  return 0;
}

}  // namespace

void AddBakeCommand(CLI::App& app, int& exit_code) {
  auto* bake = app.add_subcommand("bake", "offline bakes: area-specular tables, sky maps, light maps");
  bake->require_subcommand(1, 1);

  auto tables_options = std::make_shared<BakeTablesOptions>();
  auto* tables = bake->add_subcommand("tables", "bake Halo 3's area-specular C/D tables into three EXRs");
  tables->add_option("--out", tables_options->out_dir, "existing folder for the EXRs (default: .)")
      ->type_name("DIR");
  tables
      ->add_option("--resolution", tables_options->resolution,
                   "talk (16x8), default (32x32) or RxV: R roughness by V view samples")
      ->type_name("talk|default|RxV");
  tables
      ->add_option("--quadrature", tables_options->quadrature,
                   "midpoints per quadrature axis, u and phi (default 512)")
      ->type_name("N");
  tables->callback([tables_options, &exit_code] { exit_code = RunBakeTables(*tables_options); });

  auto sky_options = std::make_shared<BakeSkyOptions>();
  auto* sky = bake->add_subcommand("sky", "render a sky model into an equirect EXR");
  sky->add_option("--turbidity", sky_options->turbidity, "atmospheric turbidity T, 1..30 (required)")
      ->type_name("T");
  sky->add_option("--sun-elevation", sky_options->sun_elevation_deg,
                  "sun elevation in degrees, -90..90 (required)")
      ->type_name("DEG");
  sky->add_option("--sun-azimuth", sky_options->sun_azimuth_deg,
                  "sun azimuth in degrees from +Z towards +X (default 0)")
      ->type_name("DEG");
  sky->add_option("--model", sky_options->model, "preetham (default) or cie")->type_name("preetham|cie");
  sky->add_option("--width", sky_options->width_px,
                  "image width, even, 16..8192 (height = width/2; default 512)")
      ->type_name("W");
  sky->add_option("--out", sky_options->out, "output EXR (default sky_T<T>_e<DEG>.exr)")
      ->type_name("FILE.exr");
  sky->add_flag("--sun-disk", sky_options->sun_disk, "add the sun's disk (area-integrated per pixel)");
  sky->add_flag("--sh", sky_options->sh, "print the map's 9 SH coefficients");
  sky->callback([sky_options, &exit_code] { exit_code = RunBakeSky(*sky_options); });

  AddBakeLightmapCommands(*bake, exit_code);  // cli/bake_lightmap_command.cpp
}

}  // namespace xs::cli
