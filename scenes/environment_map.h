// An environment map as read from a file (the `--envmap FILE` option): linear RGB radiance per texel in one
// of four sampling layouts, the file's values unscaled. Owns: the data type, the layouts' meaning and reading
// a file into it. Does not own: sampling, rotation, scale or rendering (frame/environment.h), the direction
// conventions themselves (shaders_cpp/math/sky_map.h and sh_projection_openexr.h, which this follows
// exactly), the layout detection (scenes/environment_map_layout.h, shared with `xenoscope sh`).
//
// Layouts accepted from a file, chosen exactly as `xenoscope sh --layout auto` chooses them
// (ChooseEnvLayout): an OpenEXR file's `envmap` header attribute first (cube: OpenEXR cube, an error unless
// H = 6W; latlong: OpenEXR lat-long, any size), then the shape:
//   W = 2H       equirect (latitude-longitude, texels at cell centres), sky_map.h "Equirectangular layout"
//   W = 6H       cube strip: six H x H faces side by side in D3D order +X, -X, +Y, -Y, +Z, -Z
//   3W = 4H      cube cross (horizontal): [+Y] above, [-X][+Z][+X][-Z] in the middle row, [-Y] below
//   H = 6W       OpenEXR cube (ImfEnvmap.h CubeMap): six W x W faces stacked +X, -X, +Y, -Y, +Z, -Z, texels
//                at points 2i/(W-1) - 1 (sh_projection_openexr.h)
// Strip and cross faces are stored as sky_map.h's cube convention stores them (the D3D SelectCubeFace
// table, top row first); the OpenEXR layouts keep their own texel positions and face orientation. R, G, B
// are used; alpha is ignored; NaN or Inf in a used pixel is an error.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "core/expected.h"
#include "core/image_header.h"
#include "core/image_io.h"

namespace xs::scenes {

enum class EnvironmentMapLayout : uint8_t {
  kEquirect,       // cell-centred latitude-longitude (sky_map.h)
  kCube,           // six faces in sky_map.h's D3D convention (from a strip or a cross)
  kOpenExrCube,    // ImfEnvmap.h CubeMap: point texels, OpenEXR's face orientation
  kOpenExrLatLong  // ImfEnvmap.h LatLongMap: point texels (first/last row the poles, first/last column the
                   // seam)
};

struct EnvironmentMapImage {
  std::string source;  // the file, for messages
  EnvironmentMapLayout layout = EnvironmentMapLayout::kEquirect;
  uint32_t width_px = 0;   // lat-long layouts: W; cube layouts: the face size N
  uint32_t height_px = 0;  // lat-long layouts: H; cube layouts: N
  // Lat-long: rgb[(y * W + x) * 3 + c]. Cube layouts: six faces one after another in the order +X, -X, +Y,
  // -Y, +Z, -Z, each top row first, rgb[((face * N + y) * N + x) * 3 + c] (kCube: sky_map.h SkyCubeRgb32f;
  // kOpenExrCube: the file's rows as they are).
  std::vector<float> rgb;
};

// Whether the layout has six faces.
bool IsCubeLayout(EnvironmentMapLayout layout);

// The size of a face of the map, or of the cube face an equal-resolution cube would have (W/4, at least 1,
// for the lat-long layouts).
uint32_t EnvironmentMapFaceSize(const EnvironmentMapImage& map);

// The map of a decoded image whose header carried `envmap` (kNone when it had no attribute); `name` names it
// in errors ("environment map '<name>': ...").
core::Expected<EnvironmentMapImage> EnvironmentMapFromImage(
    const core::ImageRgba32f& image, const std::string& name,
    core::EnvmapAttribute envmap = core::EnvmapAttribute::kNone);

// The single entry point every command uses to read an environment map file (so another layout reader
// plugs in here only): ReadImageHeader (the `envmap` attribute) and ReadImage (core/, any OIIO format:
// .exr, .hdr, ...), then EnvironmentMapFromImage. Errors name the file.
core::Expected<EnvironmentMapImage> ReadEnvironmentMap(const std::string& path);

}  // namespace xs::scenes
