// `xenoscope sh`: the order-2 SH projection of an environment map and the diffuse (Lambertian) radiance it
// gives along the six axes. Parsing and printing only; the maths is shaders_cpp/math/sh_projection.h and
// shaders_cpp/math/sh_irradiance.h, the file reading core/image_io.h.
//   xenoscope sh ENVMAP [--json] [--layout auto|equirect|cube-cross|cube-strip|exr-cube|exr-latlong]
// Layouts (R, G, B are used; alpha is ignored):
//   exr-cube    W = N, H = 6N: OpenEXR's cube map (ImfEnvmap.h CubeMap), six N×N faces stacked top to
//               bottom +X, −X, +Y, −Y, +Z, −Z, face orientation and texel positions (2i/(N−1) − 1, edge
//               texels on the cube's edges) as shaders_cpp/math/sh_projection_openexr.h transcribes them.
//   exr-latlong any W×H: OpenEXR's latitude-longitude map (ImfEnvmap.h LatLongMap), the equirect axes
//               but texels at points (first/last row on the poles, first/last column on the ±π seam).
//   equirect    W = 2H, OpenEXR latitude-longitude axes (+Y up, centre of the image along +Z, a quarter of
//               the way across along +X), exactly as sh_projection.h's ProjectEquirectToSh.
//   cube-strip  W = 6N, H = N: six N×N faces side by side in D3D order +X, −X, +Y, −Y, +Z, −Z.
//   cube-cross  W = 4N, H = 3N, the horizontal cross
//                        [+Y]
//                  [−X] [+Z] [+X] [−Z]
//                        [−Y]
//               the six other N×N cells unused (their pixels are not read, not even for NaN).
//   In both cube layouts every face is stored as sh_projection.h's cube convention stores it (the
//   D3D/OpenGL SelectCubeFace table, top row first, no rotation or flip): face texel (u, v) has the
//   direction listed there. With that table the cross above is seamless — every shared edge of two cells
//   is the same cube edge. Note that the D3D table views the cube from inside in a left-handed frame: a
//   cross looks like the mirror image of an equirect of the same directions (in the equirect +X is left of
//   +Z, in the cross right of it).
//   auto        an OpenEXR file's `envmap` header attribute first: cube -> exr-cube (an error unless
//               H = 6W), latlong -> exr-latlong. Without the attribute: equirect when W = 2H, cube-strip
//               when W = 6H, cube-cross when 3W = 4H, exr-cube when H = 6W; otherwise an error. An explicit
//               --layout overrides the attribute.
// Output: the 9 RGB coefficients L_i = ∮ L y_i dω of the CS-phase basis (sh_basis.h, i = l(l+1)+m) and
// E(n)/π (IrradianceZonal, LambertianExitRadiance) at ±X, ±Y, ±Z; text with %.9g, or JSON whose numbers
// are the same doubles printed to round-trip precision.
// Exit status: 0, or 2 with one line "xenoscope sh: ..." naming the file for a missing/unreadable file, an
// aspect the layout does not accept, or NaN/Inf in R, G or B of a used pixel.
// Progress stage lines go to stderr only when it is a terminal, and only for large maps (reading: a file of
// at least 4 MiB; projecting: at least 2^20 pixels).
#include <unistd.h>

#include <array>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <filesystem>
#include <memory>
#include <nlohmann/json.hpp>
#include <optional>
#include <span>
#include <string>
#include <vector>

#include "cli/cli_common.h"
#include "cli/commands.h"
#include "core/image_header.h"
#include "core/image_io.h"
#include "core/terminal_progress.h"
#include "raster/sampler.h"
#include "scenes/environment_map_layout.h"
#include "shaders_cpp/math/sh_basis.h"
#include "shaders_cpp/math/sh_irradiance.h"
#include "shaders_cpp/math/sh_projection.h"
#include "shaders_cpp/math/sh_projection_openexr.h"

namespace xs::cli {
namespace {

constexpr const char* kCommand = "sh";  // as in "xenoscope sh: ..."

constexpr int64_t kProgressMinPixels = int64_t{1} << 20;
constexpr std::uintmax_t kProgressMinFileBytes = std::uintmax_t{1} << 22;

struct ShOptions {
  std::string envmap;
  std::string layout = "auto";
  bool json = false;
};

std::string SizeText(int width, int height) {
  return std::to_string(width) + "x" + std::to_string(height) + " px";
}

// "N pixels ... first at (x, y)" when a used pixel has NaN or Inf in R, G or B.
std::optional<std::string> FindNonFinite(const core::ImageRgba32f& image, scenes::EnvLayout layout,
                                         int face_size) {
  int64_t count = 0;
  int first_x = 0, first_y = 0;
  for (int y = 0; y < image.height; ++y) {
    for (int x = 0; x < image.width; ++x) {
      const size_t base =
          (static_cast<size_t>(y) * static_cast<size_t>(image.width) + static_cast<size_t>(x)) * 4;
      const bool finite = std::isfinite(image.pixels[base]) && std::isfinite(image.pixels[base + 1]) &&
                          std::isfinite(image.pixels[base + 2]);
      if (finite || !scenes::EnvPixelUsed(layout, face_size, x, y)) continue;
      if (count == 0) {
        first_x = x;
        first_y = y;
      }
      ++count;
    }
  }
  if (count == 0) return std::nullopt;
  return std::to_string(count) + (count == 1 ? " pixel has" : " pixels have") +
         " NaN or Inf in R, G or B; the first at (x, y) = (" + std::to_string(first_x) + ", " +
         std::to_string(first_y) + ")";
}

struct AxisRadiance {
  const char* name;
  glm::dvec3 direction;
  glm::dvec3 rgb;
};

std::array<AxisRadiance, 6> ExitRadianceOnAxes(const shaders::ShRgb9& sh) {
  std::array<AxisRadiance, 6> axes = {{{"+X", {1, 0, 0}, {}},
                                       {"-X", {-1, 0, 0}, {}},
                                       {"+Y", {0, 1, 0}, {}},
                                       {"-Y", {0, -1, 0}, {}},
                                       {"+Z", {0, 0, 1}, {}},
                                       {"-Z", {0, 0, -1}, {}}}};
  for (AxisRadiance& axis : axes) {
    axis.rgb = shaders::LambertianExitRadiance(shaders::IrradianceZonal<double>(sh, axis.direction));
  }
  return axes;
}

nlohmann::ordered_json Rgb(const glm::dvec3& v) { return nlohmann::ordered_json::array({v.r, v.g, v.b}); }

void PrintJson(const ShOptions& options, const core::ImageRgba32f& image, scenes::EnvLayout layout,
               int face_size, const shaders::ShRgb9& sh) {
  nlohmann::ordered_json out;
  out["file"] = options.envmap;
  out["layout"] = scenes::EnvLayoutName(layout);
  out["width_px"] = image.width;
  out["height_px"] = image.height;
  if (scenes::EnvLayoutHasFaces(layout)) out["face_size_px"] = face_size;
  out["basis"] = "real SH, Condon-Shortley phase, index = l(l+1)+m";
  out["coefficients"] = nlohmann::ordered_json::array();
  for (int i = 0; i < 9; ++i) {
    out["coefficients"].push_back({{"index", i},
                                   {"l", shaders::ShBand(i)},
                                   {"m", shaders::ShOrder(i)},
                                   {"rgb", Rgb(sh[static_cast<size_t>(i)])}});
  }
  nlohmann::ordered_json exit;
  for (const AxisRadiance& axis : ExitRadianceOnAxes(sh)) exit[axis.name] = Rgb(axis.rgb);
  out["exit_radiance_over_pi"] = exit;
  std::printf("%s\n", out.dump(2).c_str());
}

void PrintText(const ShOptions& options, const core::ImageRgba32f& image, scenes::EnvLayout layout,
               int face_size, const shaders::ShRgb9& sh) {
  std::printf("%s: %s, %s", options.envmap.c_str(), scenes::EnvLayoutName(layout),
              SizeText(image.width, image.height).c_str());
  if (scenes::EnvLayoutHasFaces(layout)) std::printf(", faces %dx%d px", face_size, face_size);
  std::printf("\nSH coefficients L_i = integral of L y_i (real SH, Condon-Shortley phase, i = l(l+1)+m):\n");
  std::printf("%5s %2s %3s %16s %16s %16s\n", "index", "l", "m", "R", "G", "B");
  for (int i = 0; i < 9; ++i) {
    const glm::dvec3& c = sh[static_cast<size_t>(i)];
    std::printf("%5d %2d %3d %16.9g %16.9g %16.9g\n", i, shaders::ShBand(i), shaders::ShOrder(i), c.r, c.g,
                c.b);
  }
  std::printf("Lambertian exit radiance E(n)/pi (albedo 1):\n");
  std::printf("%5s %16s %16s %16s\n", "n", "R", "G", "B");
  for (const AxisRadiance& axis : ExitRadianceOnAxes(sh)) {
    std::printf("%5s %16.9g %16.9g %16.9g\n", axis.name, axis.rgb.r, axis.rgb.g, axis.rgb.b);
  }
}

int RunSh(const ShOptions& options) {
  core::TerminalProgress progress("xenoscope sh");
  std::error_code size_error;
  const std::uintmax_t file_bytes = std::filesystem::file_size(options.envmap, size_error);
  if (!size_error && file_bytes >= kProgressMinFileBytes) progress.Stage("reading " + options.envmap);
  core::Expected<core::ImageRgba32f> image = core::ReadImage(options.envmap);
  progress.Done();
  if (!image) {
    PrintError(kCommand, image.error().message);
    return kExitBadInput;
  }
  const int width = image->width, height = image->height;
  core::EnvmapAttribute envmap = core::EnvmapAttribute::kNone;
  if (options.layout == "auto") {
    core::Expected<core::ImageHeader> header = core::ReadImageHeader(options.envmap);
    if (!header) {
      PrintError(kCommand, header.error().message);
      return kExitBadInput;
    }
    envmap = header->envmap;
  }
  std::string why;
  const std::optional<scenes::EnvLayout> layout =
      scenes::ChooseEnvLayout(options.layout, envmap, width, height, why);
  if (!layout) {
    if (options.layout == "auto" && envmap == core::EnvmapAttribute::kNone) why += "; pick one with --layout";
    PrintError(kCommand, "'" + options.envmap + "': " + why);
    return kExitBadInput;
  }
  const int face_size = scenes::EnvLayoutFaceSize(*layout, width, height);
  if (const std::optional<std::string> bad = FindNonFinite(*image, *layout, face_size)) {
    PrintError(kCommand, "'" + options.envmap + "': " + *bad);
    return kExitBadInput;
  }
  const bool large = int64_t{width} * height >= kProgressMinPixels;
  if (large)
    progress.Stage("projecting " + SizeText(width, height) + " (" + scenes::EnvLayoutName(*layout) + ")");
  const std::vector<float> rgb = scenes::GatherEnvRgb(*image, *layout, face_size);
  shaders::ShRgb9 sh{};
  switch (*layout) {
    case scenes::EnvLayout::kEquirect:
      sh = shaders::ProjectEquirectToSh(width, height, rgb);
      break;
    case scenes::EnvLayout::kExrLatLong:
      sh = shaders::ProjectOpenExrLatLongToSh(width, height, rgb);
      break;
    case scenes::EnvLayout::kExrCube:
      sh = shaders::ProjectOpenExrCubeToSh(face_size, rgb);
      break;
    case scenes::EnvLayout::kCubeStrip:
    case scenes::EnvLayout::kCubeCross:
      sh = shaders::ProjectCubeToSh(face_size, rgb);
      break;
  }
  progress.Done();
  if (options.json) {
    PrintJson(options, *image, *layout, face_size, sh);
  } else {
    PrintText(options, *image, *layout, face_size, sh);
  }
  return 0;
}

}  // namespace

void AddShCommand(CLI::App& app, int& exit_code) {
  auto options = std::make_shared<ShOptions>();
  auto* cmd =
      app.add_subcommand("sh", "order-2 SH projection of an environment map and its diffuse radiance");
  cmd->add_option("ENVMAP", options->envmap, "environment map (EXR, HDR, PNG, ... anything OIIO reads)")
      ->required();
  cmd->add_option(
         "--layout", options->layout,
         "auto (default: the EXR envmap attribute, else the aspect), equirect (2:1), cube-strip (6:1, +X -X "
         "+Y -Y +Z -Z), cube-cross (4:3), exr-cube (1:6, OpenEXR) or exr-latlong (OpenEXR)")
      ->check(CLI::IsMember({"auto", "equirect", "cube-cross", "cube-strip", "exr-cube", "exr-latlong"}));
  cmd->add_flag("--json", options->json, "print JSON instead of a table");
  cmd->callback([options, &exit_code] { exit_code = RunSh(*options); });
}

}  // namespace xs::cli
