// The environment-map layouts every reader of an environment map shares (`xenoscope sh`, `--envmap` of
// render / compare / bake through scenes/environment_map.h; sh_command.cpp's header comment and the README
// describe them): which layout a W x H map with an optional OpenEXR `envmap` attribute has, and the RGB of
// its texels in the order shaders_cpp/math/sh_projection.h and sh_projection_openexr.h take them. Owns: the
// layout names, the detection rules and the cross's cell table. Does not own: file reading (core/), the
// projections (shaders_cpp/), sampling (frame/environment.h).
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "core/image_header.h"
#include "core/image_io.h"

namespace xs::scenes {

enum class EnvLayout { kEquirect, kCubeStrip, kCubeCross, kExrCube, kExrLatLong };

// "equirect", "cube-strip", "cube-cross", "exr-cube", "exr-latlong".
const char* EnvLayoutName(EnvLayout layout);

// The layout of a W x H map for `requested` ("auto" or a layout name), or nullopt with `why` (one line,
// without the file name) when the shape does not fit. "auto": the envmap attribute first, then the shape
// (`sh` adds "; pick one with --layout" to an auto failure).
std::optional<EnvLayout> ChooseEnvLayout(const std::string& requested, core::EnvmapAttribute envmap,
                                         int width, int height, std::string& why);

// Whether the layout has cube faces, and their size in pixels (0 for lat-long layouts).
bool EnvLayoutHasFaces(EnvLayout layout);
int EnvLayoutFaceSize(EnvLayout layout, int width, int height);

// Whether pixel (x, y) of the image is read by the layout (the cross's six unused cells are not).
bool EnvPixelUsed(EnvLayout layout, int face_size, int x, int y);

// RGB of the whole image (lat-long layouts, exr-cube whose faces already follow one another row-major) or
// of the six faces one after another (cube-strip, cube-cross).
std::vector<float> GatherEnvRgb(const core::ImageRgba32f& image, EnvLayout layout, int face_size);

}  // namespace xs::scenes
