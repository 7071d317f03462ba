// glTF 2.0 (.gltf with external or data: buffers, and binary .glb) -> Scene, through tinygltf. Owns:
// validation of everything the file says (bounds of every buffer, view and accessor, index ranges, finite
// positions, a node graph that is a forest), the flattening of the node hierarchy into world-space triangle
// lists, and which extensions are understood. Does not own: the Scene types (scene.h) or material mapping.
//
// Supported extensions: KHR_lights_punctual, KHR_materials_emissive_strength, KHR_mesh_quantization (integer
// attribute encodings, gltf_accessors.h AttributeRule), KHR_texture_transform. Any
// other extension in extensionsRequired is an error; every other one in extensionsUsed or found on any object
// (declared or not) is ignored, all named in one warning line. A texture whose only source is an
// extension's (KHR_texture_basisu, EXT_texture_webp without a PNG/JPEG fallback) is dropped with one warning;
// images that stb cannot decode (WebP, KTX2) are kept empty with one warning each.
// URIs are relative to the file's folder only (never the working directory), percent-decoded; a raw '+' is
// a plus. NaN/inf positions are errors; NaN/inf texture coordinates and colours become 0 with a warning. A
// texture reading a TEXCOORD set its primitive lacks is kept and warned. Spot cones with inner == outer
// (Blender, spot blend 0) are kept.
// Primitive modes TRIANGLES, TRIANGLE_STRIP and TRIANGLE_FAN become triangle lists; points and lines are
// skipped with a warning. Skins, morph targets and animations are ignored (bind pose, base shape) with a
// warning. The scene is the file's "scene", else scenes[0], else (no scenes at all) every root node.
#pragma once

#include <string>

#include "core/expected.h"
#include "scenes/scene.h"

namespace xs::scenes {

// Loads `path`; the format is chosen by content (the GLB magic "glTF"), not by the extension. Errors are
// one line naming the file: "cannot load '<path>': <reason>". Never aborts on malformed input.
core::Expected<Scene> LoadGltf(const std::string& path);

}  // namespace xs::scenes
