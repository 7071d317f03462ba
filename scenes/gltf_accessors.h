// glTF accessor decoding for the loader (gltf_loader.cpp): bounds checks of buffers, bufferViews and
// accessors (component types, byteStride, byteOffset, counts, sparse substitutions) and the conversion of
// elements to floats (normalized integers as in the glTF 2.0 spec) and to indices. Owns: those checks and
// conversions. Does not own: which attributes a primitive may have or what they mean (gltf_loader.cpp), the
// size limits (scene_limits.h). Internal to scenes/: it exposes tinygltf types, so only the loader's .cpp
// files include it. Errors are one line prefixed with the caller's `what` and the accessor's index.
#pragma once

#include <tiny_gltf.h>

#include <cstddef>
#include <cstdint>
#include <span>
#include <string>
#include <vector>

#include "core/expected.h"
#include "core/status.h"

namespace xs::scenes::gltf {

// One accessor, checked against its bufferView: element i starts at base + i * stride.
struct AccessorView {
  const tinygltf::Accessor* accessor = nullptr;
  std::size_t count = 0;
  std::size_t components = 0;
  std::size_t element_bytes = 0;
  std::size_t stride = 0;
  const uint8_t* base = nullptr;  // nullptr: no bufferView, every element is zero (before sparse)
};

// What an attribute accessor may hold: FLOAT always, and the integer encodings allowed here. The glTF 2.0
// core allows normalized UNSIGNED_BYTE/UNSIGNED_SHORT for TEXCOORD_n and COLOR_n; KHR_mesh_quantization adds
// normalized BYTE/SHORT (POSITION, NORMAL, TANGENT, TEXCOORD_n) and non-normalized BYTE, UNSIGNED_BYTE,
// SHORT, UNSIGNED_SHORT (POSITION, TEXCOORD_n).
struct AttributeRule {
  std::vector<int> types;             // TINYGLTF_TYPE_*
  bool normalized_unsigned_ok;        // UNSIGNED_BYTE / UNSIGNED_SHORT with normalized: true
  bool normalized_signed_ok = false;  // BYTE / SHORT with normalized: true
  bool integer_ok = false;            // BYTE, UNSIGNED_BYTE, SHORT, UNSIGNED_SHORT with normalized: false
};

// The bytes of bufferView `view_index`, checked against its buffer.
core::Expected<std::span<const uint8_t>> ViewBytes(const tinygltf::Model& model, int view_index,
                                                   const std::string& what);

// Accessor `accessor_index`, checked: a glTF type and component type, a count within kMaxAccessorElements,
// every element inside its bufferView at the view's byteStride.
core::Expected<AccessorView> ViewAccessor(const tinygltf::Model& model, int accessor_index,
                                          const std::string& what);

// Every element of an attribute accessor as floats (count x components, sparse values substituted), after
// checking its type against `rule`; `components` receives the accessor's component count.
core::Expected<std::vector<float>> ReadFloats(const tinygltf::Model& model, int accessor_index,
                                              const std::string& what, const AttributeRule& rule,
                                              std::size_t& components);

// Every element of a SCALAR UNSIGNED_BYTE/SHORT/INT accessor (sparse values substituted). Not checked against
// a vertex count.
core::Expected<std::vector<uint32_t>> ReadIndices(const tinygltf::Model& model, int accessor_index,
                                                  const std::string& what);

}  // namespace xs::scenes::gltf
