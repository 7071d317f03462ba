// Internal to scenes/gltf_loader*.cpp (not part of the module's interface): the converter from a parsed
// tinygltf model to a Scene, whose members live in four files along the loader's seams —
//   gltf_loader.cpp        extensions check, the node traversal (Run) and LoadGltf
//   gltf_materials.cpp     images, samplers, texture references and materials
//   gltf_geometry.cpp      the node graph, local matrices, primitives and their instancing
//   gltf_camera_light.cpp  cameras and KHR_lights_punctual lights
// — and the small number and transform helpers they share. What the loader accepts is gltf_loader.h's.
#pragma once

// Debian ships tinygltf as a shared library: the header only, without TINYGLTF_IMPLEMENTATION.
#include <tiny_gltf.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <limits>
#include <map>
#include <optional>
#include <set>
#include <string>
#include <utility>
#include <vector>

#include <glm/glm.hpp>

#include "core/status.h"
#include "scenes/gltf_accessors.h"
#include "scenes/gltf_io.h"
#include "scenes/scene.h"

namespace xs::scenes::gltf {

// "a, b, c" of the names, in order.
inline std::string Join(const std::set<std::string>& names) {
  std::string out;
  for (const std::string& name : names) {
    if (!out.empty()) out += ", ";
    out += name;
  }
  return out;
}

inline std::string Str(uint64_t value) { return std::to_string(value); }

inline std::string FormatNumber(double value) {
  char text[32];
  std::snprintf(text, sizeof(text), "%.17g", value);
  return text;
}
inline std::string Str(int value) { return std::to_string(value); }

// ---- Transforms ---------------------------------------------------------------------------------

inline bool AllFinite(const std::vector<double>& values) {
  return std::all_of(values.begin(), values.end(), [](double v) { return std::isfinite(v); });
}

// Finite and within float's range, so static_cast<float> is defined.
inline bool FitsFloat(double v) {
  return std::isfinite(v) && std::abs(v) <= static_cast<double>(std::numeric_limits<float>::max());
}

inline bool AllFitFloat(const std::vector<double>& values) {
  return std::all_of(values.begin(), values.end(), FitsFloat);
}

inline glm::dmat3 Upper3x3(const glm::dmat4& m) {
  return glm::dmat3(glm::dvec3(m[0]), glm::dvec3(m[1]), glm::dvec3(m[2]));
}

// det(M) * M^-T, defined for singular M too: columns (b x c, c x a, a x b) of M = [a b c].
inline glm::dmat3 Cofactor(const glm::dmat3& m) {
  return glm::dmat3(glm::cross(m[1], m[2]), glm::cross(m[2], m[0]), glm::cross(m[0], m[1]));
}

inline glm::vec3 NormalizeOrZero(const glm::dvec3& v) {
  const double length = glm::length(v);
  if (!(length > 0.0) || !std::isfinite(length)) return glm::vec3(0.0f);
  return glm::vec3(v / length);
}

// A JSON number from a tinygltf Value, when it is one and finite.
// (Every such number ends up in a float: one beyond float's range would make the conversion undefined.)
inline std::optional<double> Number(const tinygltf::Value& value) {
  if (!value.IsNumber()) return std::nullopt;
  const double v = value.GetNumberAsDouble();
  if (!FitsFloat(v)) return std::nullopt;
  return v;
}

inline std::optional<glm::vec2> Vec2(const tinygltf::Value& value) {
  if (!value.IsArray() || value.ArrayLen() != 2) return std::nullopt;
  const std::optional<double> x = Number(value.Get(0));
  const std::optional<double> y = Number(value.Get(1));
  if (!x || !y) return std::nullopt;
  return glm::vec2(static_cast<float>(*x), static_cast<float>(*y));
}

// ---- The converter ------------------------------------------------------------------------------

// A primitive converted once in its mesh's local space, then placed by every node that instances it.
struct LocalPrimitive {
  bool skipped = false;
  std::vector<glm::vec3> positions;
  std::vector<glm::vec3> normals;
  std::vector<glm::vec4> tangents;
  std::vector<glm::vec2> texcoords0;
  std::vector<glm::vec2> texcoords1;
  std::vector<glm::vec4> colors;
  std::vector<uint32_t> indices;  // triangle list
  int material = -1;              // -1: the glTF default material
};

class Converter {
 public:
  Converter(const tinygltf::Model& model, const ImageFailures& failures, Scene& scene)
      : model_(model), failures_(failures), scene_(scene) {}

  core::Status Run();

 private:
  void Warn(std::string line) { scene_.warnings.push_back(std::move(line)); }
  // NaN and infinite texture coordinates and colours become 0, with one warning per attribute (NaN and
  // infinite normals and tangents become zero vectors when placed; positions are errors).
  void ReplaceNonFinite(std::vector<float>& values, const std::string& what) {
    std::size_t replaced = 0;
    for (float& v : values) {
      if (!std::isfinite(v)) {
        v = 0.0f;
        ++replaced;
      }
    }
    if (replaced > 0) Warn(what + ": " + Str(uint64_t{replaced}) + " non-finite value(s) replaced by 0");
  }

  void WarnMissingTexcoords(const LocalPrimitive& primitive, const std::string& what);
  core::Status CheckExtensions();
  core::Status ConvertImages();
  void ConvertSamplers();
  core::Status ConvertMaterials();
  core::Expected<SceneTextureRef> TextureRef(const tinygltf::TextureInfo& info, const std::string& what);
  core::Expected<SceneTextureRef> TextureRef(int texture, int texcoord,
                                             const tinygltf::ExtensionMap& extensions, float scale,
                                             const std::string& what);
  core::Expected<std::vector<int>> CheckNodeGraphAndRoots();
  core::Expected<glm::dmat4> LocalMatrix(int node_index) const;
  core::Expected<const LocalPrimitive*> Primitive(int mesh_index, int primitive_index);
  core::Expected<LocalPrimitive> ConvertPrimitive(int mesh_index, int primitive_index);
  core::Status Instance(int node_index, int mesh_index, int primitive_index, const LocalPrimitive& local,
                        const glm::dmat4& world);
  void AddCamera(int node_index, const glm::dmat4& world);
  core::Status AddLight(int node_index, const glm::dmat4& world);
  int DefaultMaterial();

  const tinygltf::Model& model_;
  const ImageFailures& failures_;
  Scene& scene_;
  std::vector<bool> image_ok_;
  std::map<std::pair<int, int>, LocalPrimitive> primitives_;
  std::set<std::string> ignored_attributes_;
  std::set<int> warned_sourceless_;  // textures already warned about for having no core image source
  bool quantized_ = false;           // KHR_mesh_quantization declared: integer attribute encodings allowed
  bool ignored_morph_targets_ = false;
  bool ignored_skins_ = false;
  int default_material_ = -1;
  uint64_t total_vertices_ = 0;
  uint64_t total_triangles_ = 0;
};

}  // namespace xs::scenes::gltf
