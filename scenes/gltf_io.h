// Reading a glTF file into a tinygltf::Model for the loader (gltf_loader.cpp): size-limited reads of the
// file and of every buffer and image it names, tinygltf's file-system and image callbacks (URIs relative to
// the file's folder only), the GLB container framing, the JSON depth limit, and the decoding of images
// stored in bufferViews once those views are checked. Owns: those steps and their error messages. Does not
// own: what the model means (gltf_loader.cpp) or accessor decoding (gltf_accessors.h). Internal to scenes/:
// it exposes tinygltf types, so only the loader's .cpp files include it.
#pragma once

#include <tiny_gltf.h>

#include <map>
#include <string>
#include <string_view>
#include <vector>

#include "core/expected.h"

namespace xs::scenes::gltf {

// Joins the lines of a multi-line message with "; " and writes other control characters (a NUL that
// tinygltf decoded from "%00" in a URI, say) as \xNN, so the message prints whole on one line.
std::string OneLine(std::string_view text);

// Images stb could not decode, by image index, with the reason (a warning: textures using them are ignored),
// and images refused before decoding because their header claims more than MaxImagePixels() (an error).
struct ImageFailures {
  std::map<int, std::string> reasons;
  std::map<int, std::string> refused;
};

struct ParsedGltf {
  tinygltf::Model model;
  ImageFailures image_failures;
  std::vector<std::string> warnings;  // tinygltf's, one line each, prefixed "tinygltf: "
};

// Reads and parses `path` (.gltf or .glb, chosen by the GLB magic). Errors carry the reason only; the
// caller names the file.
core::Expected<ParsedGltf> ParseGltfFile(const std::string& path);

}  // namespace xs::scenes::gltf
