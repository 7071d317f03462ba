// The built-in scenes' procedural textures (scenes/builtin_scenes.h): 256 x 256 px images made from
// hashed fixed seeds, so every run and machine makes the same bytes.
// Owns: the four images and the panels' height field. Does not own: the value noise they are made from
// (value_noise.h), the image and sampler types (scene.h), which scene uses which image (builtin_assembly.h).
#pragma once

#include "scenes/scene.h"

namespace xs::scenes::builtin_detail {

// Cast concrete, sRGB-encoded: a mottled grey (linear albedo about 0.22 ... 0.46) with darker speckles and
// broad stains; tiles seamlessly.
SceneImage ConcreteAlbedo();

// Polished dark stone floor tiles, sRGB-encoded: 2 x 2 tiles of 128 px, each with its own shade and veining,
// separated by light grout 3 px either side of the joint.
SceneImage TileAlbedo();

// Tangent-space normal map of the panels (glTF: rgb = n * 0.5 + 0.5, +X = +u, +Y = up in the image): from
// the height field h(x, y) with y down the image, n = normalize(-k dh/dx, +k dh/dy, 1).
SceneImage PanelNormal();

// Height of the metal panels at pixel (x, y) of the 256 px normal map, wrapping: a 2 px groove (-1) at every
// joint of the 128 px grid, a 4 px bevel up to the panel face (0), and domed rivets (up to 0.6, radius 4 px)
// every 32 px along each edge, 12 px inside it. PanelNormal takes its central differences.
float PanelHeight(int x, int y);

// glTF metallic-roughness texture of the panels (linear: G = roughness, B = metallic, R unused = 255):
// glossy paint (metallic 0, roughness about 0.2 ... 0.35 with vertical streaks) worn through to bare,
// polished metal (metallic 1, roughness 0.15) on the bevels, the rivets and in scattered scratches.
SceneImage PanelMetalRoughness();

}  // namespace xs::scenes::builtin_detail
