// An environment map as read from a file (the `--envmap FILE` option): linear RGB radiance per texel in one
// of two sampling layouts, the file's values unscaled. Owns: the data type, the layouts' meaning and reading
// a file into it. Does not own: sampling, rotation, scale or rendering (frame/environment.h), the direction
// conventions themselves (shaders_cpp/math/sky_map.h, which this follows exactly).
//
// Layouts accepted from a file, chosen by shape as `xenoscope sh --layout auto` chooses them:
//   W = 2H       equirect (latitude-longitude), OpenEXR's axes: sky_map.h "Equirectangular layout"
//   W = 6H       cube strip: six H x H faces side by side in D3D order +X, -X, +Y, -Y, +Z, -Z
//   3W = 4H      cube cross (horizontal): [+Y] above, [-X][+Z][+X][-Z] in the middle row, [-Y] below
// Cube faces are stored as sky_map.h's cube convention stores them (the D3D SelectCubeFace table, top row
// first), the same reading as `xenoscope sh`. R, G, B are used; alpha is ignored; NaN or Inf in a used pixel
// is an error.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "core/expected.h"
#include "core/image_io.h"

namespace xs {

enum class EnvironmentMapLayout : uint8_t { kEquirect, kCube };

struct EnvironmentMapImage {
  std::string source;  // the file, for messages
  EnvironmentMapLayout layout = EnvironmentMapLayout::kEquirect;
  uint32_t width_px = 0;   // equirect: W; cube: the face size N
  uint32_t height_px = 0;  // equirect: H; cube: N
  // Equirect: rgb[(y * W + x) * 3 + c]. Cube: six faces one after another in D3D order, each top row first,
  // rgb[((face * N + y) * N + x) * 3 + c] (sky_map.h SkyCubeRgb32f).
  std::vector<float> rgb;
};

// The map of a decoded image; `name` names it in errors ("'<name>': ...").
Expected<EnvironmentMapImage> EnvironmentMapFromImage(const ImageRgba32f& image, const std::string& name);

// The single entry point every command uses to read an environment map file (so another layout reader
// plugs in here only): ReadImage (core/image_io.h, any OIIO format: .exr, .hdr, ...) then
// EnvironmentMapFromImage. Errors name the file.
Expected<EnvironmentMapImage> ReadEnvironmentMap(const std::string& path);

}  // namespace xs
