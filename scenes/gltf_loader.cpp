#include "scenes/gltf_loader.h"

// Debian ships tinygltf as a shared library: the header only, without TINYGLTF_IMPLEMENTATION.
#include <tiny_gltf.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <exception>
#include <limits>
#include <map>
#include <new>
#include <optional>
#include <set>
#include <string_view>
#include <utility>

#include "core/status.h"
#include "scenes/gltf_accessors.h"
#include "scenes/gltf_io.h"
#include "scenes/scene_limits.h"

namespace xs {

namespace {

using gltf::AttributeRule;
using gltf::ImageFailures;
using gltf::OneLine;
using gltf::ReadFloats;
using gltf::ReadIndices;

constexpr std::array<std::string_view, 5> kSupportedExtensions = {
    "KHR_lights_punctual", "KHR_materials_emissive_strength", "KHR_materials_unlit", "KHR_mesh_quantization",
    "KHR_texture_transform"};

bool IsSupportedExtension(const std::string& name) {
  return std::find(kSupportedExtensions.begin(), kSupportedExtensions.end(), name) !=
         kSupportedExtensions.end();
}

std::string Join(const std::set<std::string>& names) {
  std::string out;
  for (const std::string& name : names) {
    if (!out.empty()) out += ", ";
    out += name;
  }
  return out;
}

std::string Str(uint64_t value) { return std::to_string(value); }

std::string FormatNumber(double value) {
  char text[32];
  std::snprintf(text, sizeof(text), "%.17g", value);
  return text;
}
std::string Str(int value) { return std::to_string(value); }

// ---- Transforms ---------------------------------------------------------------------------------

bool AllFinite(const std::vector<double>& values) {
  return std::all_of(values.begin(), values.end(), [](double v) { return std::isfinite(v); });
}

// Finite and within float's range, so static_cast<float> is defined.
bool FitsFloat(double v) {
  return std::isfinite(v) && std::abs(v) <= static_cast<double>(std::numeric_limits<float>::max());
}

bool AllFitFloat(const std::vector<double>& values) {
  return std::all_of(values.begin(), values.end(), FitsFloat);
}

glm::dmat3 Upper3x3(const glm::dmat4& m) {
  return glm::dmat3(glm::dvec3(m[0]), glm::dvec3(m[1]), glm::dvec3(m[2]));
}

// det(M) * M^-T, defined for singular M too: columns (b x c, c x a, a x b) of M = [a b c].
glm::dmat3 Cofactor(const glm::dmat3& m) {
  return glm::dmat3(glm::cross(m[1], m[2]), glm::cross(m[2], m[0]), glm::cross(m[0], m[1]));
}

glm::vec3 NormalizeOrZero(const glm::dvec3& v) {
  const double length = glm::length(v);
  if (!(length > 0.0) || !std::isfinite(length)) return glm::vec3(0.0f);
  return glm::vec3(v / length);
}

// ---- Extensions ---------------------------------------------------------------------------------

// The names of the extensions found on the model and on any of its objects.
std::set<std::string> ExtensionsOnObjects(const tinygltf::Model& model) {
  std::set<std::string> names;
  const auto add = [&](const tinygltf::ExtensionMap& extensions) {
    for (const auto& entry : extensions) names.insert(entry.first);
  };
  const auto add_all = [&](const auto& objects) {
    for (const auto& object : objects) add(object.extensions);
  };
  add(model.extensions);
  add(model.asset.extensions);
  add_all(model.accessors);
  add_all(model.animations);
  add_all(model.buffers);
  add_all(model.bufferViews);
  add_all(model.cameras);
  add_all(model.images);
  add_all(model.lights);
  add_all(model.meshes);
  add_all(model.nodes);
  add_all(model.samplers);
  add_all(model.scenes);
  add_all(model.skins);
  add_all(model.textures);
  for (const tinygltf::Mesh& mesh : model.meshes) add_all(mesh.primitives);
  for (const tinygltf::Material& material : model.materials) {
    add(material.extensions);
    add(material.pbrMetallicRoughness.extensions);
    add(material.pbrMetallicRoughness.baseColorTexture.extensions);
    add(material.pbrMetallicRoughness.metallicRoughnessTexture.extensions);
    add(material.normalTexture.extensions);
    add(material.occlusionTexture.extensions);
    add(material.emissiveTexture.extensions);
  }
  return names;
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

  Status Run();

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
  Status CheckExtensions();
  Status ConvertImages();
  void ConvertSamplers();
  Status ConvertMaterials();
  Expected<SceneTextureRef> TextureRef(const tinygltf::TextureInfo& info, const std::string& what);
  Expected<SceneTextureRef> TextureRef(int texture, int texcoord, const tinygltf::ExtensionMap& extensions,
                                       float scale, const std::string& what);
  Expected<std::vector<int>> CheckNodeGraphAndRoots();
  Expected<glm::dmat4> LocalMatrix(int node_index) const;
  Expected<const LocalPrimitive*> Primitive(int mesh_index, int primitive_index);
  Expected<LocalPrimitive> ConvertPrimitive(int mesh_index, int primitive_index);
  Status Instance(int node_index, int mesh_index, int primitive_index, const LocalPrimitive& local,
                  const glm::dmat4& world);
  void AddCamera(int node_index, const glm::dmat4& world);
  Status AddLight(int node_index, const glm::dmat4& world);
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

// A material's texture that reads a TEXCOORD set the primitive does not have (glTF requires it; exporters
// sometimes drop the second set of a light-mapped mesh): one warning per missing set, naming the slots.
void Converter::WarnMissingTexcoords(const LocalPrimitive& primitive, const std::string& what) {
  if (primitive.material < 0) return;
  const SceneMaterial& material = scene_.materials[static_cast<std::size_t>(primitive.material)];
  const std::pair<const SceneTextureRef*, const char*> slots[] = {
      {&material.base_color_texture, "baseColorTexture"},
      {&material.metallic_roughness_texture, "metallicRoughnessTexture"},
      {&material.normal_texture, "normalTexture"},
      {&material.occlusion_texture, "occlusionTexture"},
      {&material.emissive_texture, "emissiveTexture"}};
  for (int set = 0; set < 2; ++set) {
    if (!(set == 0 ? primitive.texcoords0 : primitive.texcoords1).empty()) continue;
    std::string users;
    for (const auto& [ref, name] : slots) {
      if (ref->present() && ref->texcoord == set) users += std::string(users.empty() ? "" : ", ") + name;
    }
    if (!users.empty()) {
      Warn(what + ": material " + Str(primitive.material) + " samples TEXCOORD_" + Str(set) + " (" + users +
           "), which the primitive does not have");
    }
  }
}

Status Converter::CheckExtensions() {
  std::set<std::string> unsupported_required;
  for (const std::string& name : model_.extensionsRequired) {
    if (!IsSupportedExtension(name)) unsupported_required.insert(name);
  }
  if (!unsupported_required.empty()) {
    return MakeError("requires unsupported extension(s): " + Join(unsupported_required));
  }
  const auto declared = [&](const std::vector<std::string>& names) {
    return std::find(names.begin(), names.end(), "KHR_mesh_quantization") != names.end();
  };
  quantized_ = declared(model_.extensionsUsed) || declared(model_.extensionsRequired);
  // extensionsUsed, and every extension an object carries even when the file forgot to declare it.
  std::set<std::string> unsupported_used;
  for (const std::string& name : model_.extensionsUsed) {
    if (!IsSupportedExtension(name)) unsupported_used.insert(name);
  }
  for (const std::string& name : ExtensionsOnObjects(model_)) {
    if (!IsSupportedExtension(name)) unsupported_used.insert(name);
  }
  if (!unsupported_used.empty()) Warn("unsupported extensions ignored: " + Join(unsupported_used));
  return OkStatus();
}

Status Converter::ConvertImages() {
  image_ok_.assign(model_.images.size(), false);
  for (std::size_t i = 0; i < model_.images.size(); ++i) {
    const tinygltf::Image& image = model_.images[i];
    SceneImage scene_image;
    scene_image.name = !image.name.empty() ? image.name
                       : (!image.uri.empty() && image.uri.rfind("data:", 0) != 0)
                           ? image.uri
                           : "image " + Str(uint64_t{i});
    if (const auto refused = failures_.refused.find(static_cast<int>(i));
        refused != failures_.refused.end()) {
      return MakeError("image " + Str(uint64_t{i}) + " ('" + scene_image.name + "'): " + refused->second);
    }
    const std::size_t bytes_per_channel = image.bits == 16 ? 2 : 1;
    const bool decoded = !image.image.empty() && image.width > 0 && image.height > 0 &&
                         image.component == 4 && (image.bits == 8 || image.bits == 16) &&
                         image.image.size() == static_cast<std::size_t>(image.width) *
                                                   static_cast<std::size_t>(image.height) * 4 *
                                                   bytes_per_channel;
    if (decoded) {
      scene_image.pixels.width = image.width;
      scene_image.pixels.height = image.height;
      const std::size_t values = image.image.size() / bytes_per_channel;
      scene_image.pixels.pixels.resize(values);
      for (std::size_t v = 0; v < values; ++v) {
        if (bytes_per_channel == 1) {
          scene_image.pixels.pixels[v] = image.image[v];
        } else {
          uint16_t code;  // stb returns native-endian 16-bit codes; round to the nearest 8-bit code
          std::memcpy(&code, &image.image[v * 2], 2);
          scene_image.pixels.pixels[v] = static_cast<uint8_t>((uint32_t{code} * 255u + 32767u) / 65535u);
        }
      }
      image_ok_[i] = true;
    } else {
      const auto failure = failures_.reasons.find(static_cast<int>(i));
      const std::string reason = failure != failures_.reasons.end() ? failure->second
                                 : image.image.empty()              ? "not found or unreadable"
                                                                    : "unexpected decoded layout";
      Warn("image " + Str(uint64_t{i}) + " ('" + scene_image.name + "') not decoded (" + reason +
           "); textures using it are ignored");
    }
    scene_.images.push_back(std::move(scene_image));
  }
  return OkStatus();
}

void Converter::ConvertSamplers() {
  const auto filter = [&](int value, bool min, std::size_t index) {
    switch (value) {
      case -1:
        return GltfFilter::kUnset;
      case 9728:
        return GltfFilter::kNearest;
      case 9729:
        return GltfFilter::kLinear;
      case 9984:
      case 9985:
      case 9986:
      case 9987:
        if (min) return static_cast<GltfFilter>(value);
        break;
      default:
        break;
    }
    Warn("sampler " + Str(uint64_t{index}) + ": invalid " + (min ? "minFilter " : "magFilter ") + Str(value) +
         ", left unset");
    return GltfFilter::kUnset;
  };
  const auto wrap = [&](int value, std::size_t index) {
    switch (value) {
      case 33071:
        return GltfWrap::kClampToEdge;
      case 33648:
        return GltfWrap::kMirroredRepeat;
      case 10497:
        return GltfWrap::kRepeat;
      default:
        break;
    }
    Warn("sampler " + Str(uint64_t{index}) + ": invalid wrap mode " + Str(value) + ", using REPEAT");
    return GltfWrap::kRepeat;
  };
  for (std::size_t i = 0; i < model_.samplers.size(); ++i) {
    const tinygltf::Sampler& sampler = model_.samplers[i];
    SceneSampler out;
    out.name = sampler.name;
    out.mag_filter = filter(sampler.magFilter, false, i);
    out.min_filter = filter(sampler.minFilter, true, i);
    out.wrap_s = wrap(sampler.wrapS, i);
    out.wrap_t = wrap(sampler.wrapT, i);
    scene_.samplers.push_back(out);
  }
}

// A JSON number from a tinygltf Value, when it is one and finite.
// (Every such number ends up in a float: one beyond float's range would make the conversion undefined.)
std::optional<double> Number(const tinygltf::Value& value) {
  if (!value.IsNumber()) return std::nullopt;
  const double v = value.GetNumberAsDouble();
  if (!FitsFloat(v)) return std::nullopt;
  return v;
}

std::optional<glm::vec2> Vec2(const tinygltf::Value& value) {
  if (!value.IsArray() || value.ArrayLen() != 2) return std::nullopt;
  const std::optional<double> x = Number(value.Get(0));
  const std::optional<double> y = Number(value.Get(1));
  if (!x || !y) return std::nullopt;
  return glm::vec2(static_cast<float>(*x), static_cast<float>(*y));
}

Expected<SceneTextureRef> Converter::TextureRef(const tinygltf::TextureInfo& info, const std::string& what) {
  return TextureRef(info.index, info.texCoord, info.extensions, 1.0f, what);
}

Expected<SceneTextureRef> Converter::TextureRef(int texture, int texcoord,
                                                const tinygltf::ExtensionMap& extensions, float scale,
                                                const std::string& what) {
  SceneTextureRef ref;
  if (texture < 0) return ref;
  if (static_cast<std::size_t>(texture) >= model_.textures.size()) {
    return MakeError(what + ": texture " + Str(texture) + " out of range (" +
                     Str(uint64_t{model_.textures.size()}) + " textures)");
  }
  const tinygltf::Texture& tex = model_.textures[static_cast<std::size_t>(texture)];
  if (tex.sampler >= 0 && static_cast<std::size_t>(tex.sampler) >= model_.samplers.size()) {
    return MakeError("texture " + Str(texture) + ": sampler " + Str(tex.sampler) + " out of range");
  }
  if (tex.source >= 0 && static_cast<std::size_t>(tex.source) >= model_.images.size()) {
    return MakeError("texture " + Str(texture) + ": image " + Str(tex.source) + " out of range");
  }
  if (tex.source < 0) {
    // KHR_texture_basisu, EXT_texture_webp, MSFT_texture_dds... without a PNG/JPEG fallback: one warning per
    // texture, naming the extensions that carry its only source.
    if (warned_sourceless_.insert(texture).second) {
      std::set<std::string> carriers;
      for (const auto& entry : tex.extensions) carriers.insert(entry.first);
      Warn("texture " + Str(texture) + " has no PNG or JPEG source" +
           (carriers.empty() ? std::string() : " (only " + Join(carriers) + ")") + ", ignored wherever used");
    }
    return ref;
  }
  if (!image_ok_[static_cast<std::size_t>(tex.source)]) return ref;  // already warned

  ref.scale = scale;
  ref.texcoord = texcoord;
  const auto transform = extensions.find("KHR_texture_transform");
  if (transform != extensions.end() && transform->second.IsObject()) {
    const tinygltf::Value& t = transform->second;
    const auto invalid = [&](const char* field) {
      Warn(what + ": KHR_texture_transform " + field + " is not valid (finite floats), ignored");
    };
    if (t.Has("offset")) {
      if (const auto offset = Vec2(t.Get("offset"))) {
        ref.transform.offset = *offset;
      } else {
        invalid("offset");
      }
    }
    if (t.Has("rotation")) {
      if (const auto rotation = Number(t.Get("rotation"))) {
        ref.transform.rotation_rad = static_cast<float>(*rotation);
      } else {
        invalid("rotation");
      }
    }
    if (t.Has("scale")) {
      if (const auto uv_scale = Vec2(t.Get("scale"))) {
        ref.transform.scale = *uv_scale;
      } else {
        invalid("scale");
      }
    }
    if (t.Has("texCoord")) {
      const auto set = Number(t.Get("texCoord"));
      if (set && *set >= 0.0 && *set <= 255.0 && *set == std::floor(*set)) {
        ref.texcoord = static_cast<int>(*set);
      } else {
        invalid("texCoord");
      }
    }
  }
  if (ref.texcoord != 0 && ref.texcoord != 1) {
    Warn(what + ": uses TEXCOORD_" + Str(ref.texcoord) +
         ", only TEXCOORD_0 and TEXCOORD_1 are loaded; ignored");
    return SceneTextureRef{};
  }
  ref.image = tex.source;
  ref.sampler = tex.sampler;
  return ref;
}

Status Converter::ConvertMaterials() {
  for (std::size_t i = 0; i < model_.materials.size(); ++i) {
    const tinygltf::Material& material = model_.materials[i];
    const std::string what = "material " + Str(uint64_t{i});
    const tinygltf::PbrMetallicRoughness& pbr = material.pbrMetallicRoughness;
    SceneMaterial out;
    out.name = material.name;
    const auto factor = [&](double value, float fallback, const char* name) {
      if (FitsFloat(value)) return static_cast<float>(value);
      Warn(what + ": " + name + " is not a finite float, using the default");
      return fallback;
    };
    if (pbr.baseColorFactor.size() == 4 && AllFitFloat(pbr.baseColorFactor)) {
      out.base_color_factor = glm::vec4(glm::dvec4(pbr.baseColorFactor[0], pbr.baseColorFactor[1],
                                                   pbr.baseColorFactor[2], pbr.baseColorFactor[3]));
    } else if (!pbr.baseColorFactor.empty()) {
      Warn(what + ": baseColorFactor is not 4 finite numbers, using white");
    }
    out.metallic_factor = factor(pbr.metallicFactor, 1.0f, "metallicFactor");
    out.roughness_factor = factor(pbr.roughnessFactor, 1.0f, "roughnessFactor");
    if (material.emissiveFactor.size() == 3 && AllFitFloat(material.emissiveFactor)) {
      out.emissive_factor = glm::vec3(
          glm::dvec3(material.emissiveFactor[0], material.emissiveFactor[1], material.emissiveFactor[2]));
    } else if (!material.emissiveFactor.empty()) {
      Warn(what + ": emissiveFactor is not 3 finite numbers, using black");
    }
    const auto strength = material.extensions.find("KHR_materials_emissive_strength");
    if (strength != material.extensions.end() && strength->second.IsObject() &&
        strength->second.Has("emissiveStrength")) {
      const std::optional<double> value = Number(strength->second.Get("emissiveStrength"));
      if (value && *value >= 0.0) {
        out.emissive_strength = static_cast<float>(*value);
      } else {
        Warn(what + ": emissiveStrength is not a finite number >= 0, using 1");
      }
    }
    out.unlit = material.extensions.count("KHR_materials_unlit") > 0;
    if (material.alphaMode == "OPAQUE") {
      out.alpha_mode = AlphaMode::kOpaque;
    } else if (material.alphaMode == "MASK") {
      out.alpha_mode = AlphaMode::kMask;
    } else if (material.alphaMode == "BLEND") {
      out.alpha_mode = AlphaMode::kBlend;
    } else {
      Warn(what + ": unknown alphaMode '" + material.alphaMode + "', using OPAQUE");
    }
    out.alpha_cutoff = factor(material.alphaCutoff, 0.5f, "alphaCutoff");
    out.double_sided = material.doubleSided;

    const auto texture = [&](Expected<SceneTextureRef> ref, SceneTextureRef& slot) -> Status {
      if (!ref) return ref.error();
      slot = *ref;
      return OkStatus();
    };
    if (Status s =
            texture(TextureRef(pbr.baseColorTexture, what + " baseColorTexture"), out.base_color_texture);
        !s) {
      return s;
    }
    if (Status s = texture(TextureRef(pbr.metallicRoughnessTexture, what + " metallicRoughnessTexture"),
                           out.metallic_roughness_texture);
        !s) {
      return s;
    }
    if (Status s = texture(TextureRef(material.normalTexture.index, material.normalTexture.texCoord,
                                      material.normalTexture.extensions,
                                      factor(material.normalTexture.scale, 1.0f, "normalTexture.scale"),
                                      what + " normalTexture"),
                           out.normal_texture);
        !s) {
      return s;
    }
    if (Status s =
            texture(TextureRef(material.occlusionTexture.index, material.occlusionTexture.texCoord,
                               material.occlusionTexture.extensions,
                               factor(material.occlusionTexture.strength, 1.0f, "occlusionTexture.strength"),
                               what + " occlusionTexture"),
                    out.occlusion_texture);
        !s) {
      return s;
    }
    if (Status s =
            texture(TextureRef(material.emissiveTexture, what + " emissiveTexture"), out.emissive_texture);
        !s) {
      return s;
    }
    scene_.materials.push_back(std::move(out));
  }
  return OkStatus();
}

int Converter::DefaultMaterial() {
  if (default_material_ < 0) {
    SceneMaterial material;
    material.name = "default";
    default_material_ = static_cast<int>(scene_.materials.size());
    scene_.materials.push_back(material);
  }
  return default_material_;
}

// The node graph must be a forest (glTF 2.0 spec section 3.5.3: "node hierarchy MUST be a set of disjoint
// strict trees"); the scene's nodes must be roots. Returns the roots to traverse.
Expected<std::vector<int>> Converter::CheckNodeGraphAndRoots() {
  const std::size_t node_count = model_.nodes.size();
  std::vector<int> parent(node_count, -1);
  for (std::size_t n = 0; n < node_count; ++n) {
    for (int child : model_.nodes[n].children) {
      if (child < 0 || static_cast<std::size_t>(child) >= node_count) {
        return MakeError("node " + Str(uint64_t{n}) + ": child " + Str(child) + " out of range (" +
                         Str(uint64_t{node_count}) + " nodes)");
      }
      if (static_cast<std::size_t>(child) == n) {
        return MakeError("node " + Str(uint64_t{n}) + " is its own child");
      }
      int& p = parent[static_cast<std::size_t>(child)];
      if (p == static_cast<int>(n)) {
        return MakeError("node " + Str(uint64_t{n}) + " lists node " + Str(child) + " as a child twice");
      }
      if (p >= 0) {
        return MakeError("node " + Str(child) + " has two parents (nodes " + Str(p) + " and " +
                         Str(uint64_t{n}) + ")");
      }
      p = static_cast<int>(n);
    }
  }
  // With one parent each, a cycle is a parent chain that never reaches a root. 0 = unknown, 1 = on the
  // current chain, 2 = reaches a root.
  std::vector<uint8_t> state(node_count, 0);
  std::vector<int> chain;
  for (std::size_t start = 0; start < node_count; ++start) {
    chain.clear();
    int n = static_cast<int>(start);
    while (n >= 0 && state[static_cast<std::size_t>(n)] == 0) {
      state[static_cast<std::size_t>(n)] = 1;
      chain.push_back(n);
      n = parent[static_cast<std::size_t>(n)];
    }
    if (n >= 0 && state[static_cast<std::size_t>(n)] == 1) {
      return MakeError("the node hierarchy has a cycle through node " + Str(n));
    }
    for (int c : chain) state[static_cast<std::size_t>(c)] = 2;
  }

  std::vector<int> roots;
  if (model_.scenes.empty()) {
    if (model_.defaultScene >= 0) {
      return MakeError("scene " + Str(model_.defaultScene) + " out of range (0 scenes)");
    }
    for (std::size_t n = 0; n < node_count; ++n) {
      if (parent[n] < 0) roots.push_back(static_cast<int>(n));
    }
    if (!roots.empty()) Warn("no scenes defined: drawing every root node");
    return roots;
  }
  if (model_.defaultScene >= 0 && static_cast<std::size_t>(model_.defaultScene) >= model_.scenes.size()) {
    return MakeError("scene " + Str(model_.defaultScene) + " out of range (" +
                     Str(uint64_t{model_.scenes.size()}) + " scenes)");
  }
  const std::size_t scene_index =
      model_.defaultScene >= 0 ? static_cast<std::size_t>(model_.defaultScene) : 0;
  std::vector<bool> listed(node_count, false);
  for (int n : model_.scenes[scene_index].nodes) {
    if (n < 0 || static_cast<std::size_t>(n) >= node_count) {
      return MakeError("scene " + Str(uint64_t{scene_index}) + ": node " + Str(n) + " out of range (" +
                       Str(uint64_t{node_count}) + " nodes)");
    }
    if (parent[static_cast<std::size_t>(n)] >= 0) {
      return MakeError("scene " + Str(uint64_t{scene_index}) + " lists node " + Str(n) +
                       ", a child of node " + Str(parent[static_cast<std::size_t>(n)]) + ", as a root");
    }
    if (listed[static_cast<std::size_t>(n)]) {
      return MakeError("scene " + Str(uint64_t{scene_index}) + " lists node " + Str(n) + " twice");
    }
    listed[static_cast<std::size_t>(n)] = true;
    roots.push_back(n);
  }
  return roots;
}

// glTF 2.0 spec section 3.5.2: `matrix` (column-major) or T * R * S, rotation a unit quaternion (x, y, z, w).
Expected<glm::dmat4> Converter::LocalMatrix(int node_index) const {
  const tinygltf::Node& node = model_.nodes[static_cast<std::size_t>(node_index)];
  const std::string what = "node " + Str(node_index);
  if (!node.matrix.empty()) {
    if (node.matrix.size() != 16) {
      return MakeError(what + ": matrix has " + Str(uint64_t{node.matrix.size()}) + " numbers, not 16");
    }
    if (!AllFinite(node.matrix)) return MakeError(what + ": matrix is not finite");
    glm::dmat4 m(1.0);
    for (int c = 0; c < 4; ++c) {
      for (int r = 0; r < 4; ++r) m[c][r] = node.matrix[static_cast<std::size_t>(c * 4 + r)];
    }
    return m;
  }
  const auto check = [&](const std::vector<double>& values, std::size_t size, const char* name) -> Status {
    if (values.empty()) return OkStatus();
    if (values.size() != size) {
      return MakeError(what + ": " + name + " has " + Str(uint64_t{values.size()}) + " numbers, not " +
                       Str(uint64_t{size}));
    }
    if (!AllFinite(values)) return MakeError(what + ": " + name + " is not finite");
    return OkStatus();
  };
  if (Status s = check(node.translation, 3, "translation"); !s) return s.error();
  if (Status s = check(node.rotation, 4, "rotation"); !s) return s.error();
  if (Status s = check(node.scale, 3, "scale"); !s) return s.error();

  const glm::dvec3 t = node.translation.empty()
                           ? glm::dvec3(0.0)
                           : glm::dvec3(node.translation[0], node.translation[1], node.translation[2]);
  const glm::dvec3 s =
      node.scale.empty() ? glm::dvec3(1.0) : glm::dvec3(node.scale[0], node.scale[1], node.scale[2]);
  double x = 0.0, y = 0.0, z = 0.0, w = 1.0;
  if (!node.rotation.empty()) {
    x = node.rotation[0];
    y = node.rotation[1];
    z = node.rotation[2];
    w = node.rotation[3];
    const double length = std::sqrt(x * x + y * y + z * z + w * w);
    if (!(length > 0.0) || !std::isfinite(length)) {
      return MakeError(what + ": rotation is not a unit quaternion");
    }
    x /= length;
    y /= length;
    z /= length;
    w /= length;
  }
  // Rotation matrix of a unit quaternion, written as columns.
  const glm::dvec3 r0(1.0 - 2.0 * (y * y + z * z), 2.0 * (x * y + w * z), 2.0 * (x * z - w * y));
  const glm::dvec3 r1(2.0 * (x * y - w * z), 1.0 - 2.0 * (x * x + z * z), 2.0 * (y * z + w * x));
  const glm::dvec3 r2(2.0 * (x * z + w * y), 2.0 * (y * z - w * x), 1.0 - 2.0 * (x * x + y * y));
  glm::dmat4 m(1.0);
  m[0] = glm::dvec4(r0 * s.x, 0.0);
  m[1] = glm::dvec4(r1 * s.y, 0.0);
  m[2] = glm::dvec4(r2 * s.z, 0.0);
  m[3] = glm::dvec4(t, 1.0);
  return m;
}

Expected<LocalPrimitive> Converter::ConvertPrimitive(int mesh_index, int primitive_index) {
  const tinygltf::Primitive& primitive = model_.meshes[static_cast<std::size_t>(mesh_index)]
                                             .primitives[static_cast<std::size_t>(primitive_index)];
  const std::string what = "mesh " + Str(mesh_index) + " primitive " + Str(primitive_index);
  LocalPrimitive out;

  static constexpr std::array<const char*, 4> kSkippedModes = {"POINTS", "LINES", "LINE_LOOP", "LINE_STRIP"};
  if (primitive.mode >= 0 && primitive.mode <= 3) {
    Warn(what + ": mode " + kSkippedModes[static_cast<std::size_t>(primitive.mode)] +
         " is not triangles, skipped");
    out.skipped = true;
    return out;
  }
  if (primitive.mode < 4 || primitive.mode > 6) {
    return MakeError(what + ": invalid mode " + Str(primitive.mode));
  }

  if (primitive.material >= 0 && static_cast<std::size_t>(primitive.material) >= model_.materials.size()) {
    return MakeError(what + ": material " + Str(primitive.material) + " out of range (" +
                     Str(uint64_t{model_.materials.size()}) + " materials)");
  }
  out.material = primitive.material;
  if (!primitive.targets.empty()) ignored_morph_targets_ = true;

  const auto position_it = primitive.attributes.find("POSITION");
  if (position_it == primitive.attributes.end()) return MakeError(what + ": no POSITION attribute");

  // Counts are checked against the scene limits before anything is read or allocated.
  const auto count_of = [&](int accessor) -> uint64_t {
    return accessor >= 0 && static_cast<std::size_t>(accessor) < model_.accessors.size()
               ? uint64_t{model_.accessors[static_cast<std::size_t>(accessor)].count}
               : 0;
  };
  if (count_of(position_it->second) > kMaxSceneVertices) {
    return MakeError(what + ": " + Str(count_of(position_it->second)) +
                     " vertices exceed the scene limit of " + Str(kMaxSceneVertices));
  }
  std::size_t components = 0;
  Expected<std::vector<float>> positions =
      ReadFloats(model_, position_it->second, what + " POSITION",
                 AttributeRule{{TINYGLTF_TYPE_VEC3}, quantized_, quantized_, quantized_}, components);
  if (!positions) return positions.error();
  const std::size_t vertex_count = positions->size() / 3;
  out.positions.resize(vertex_count);
  for (std::size_t v = 0; v < vertex_count; ++v) {
    const float* p = &(*positions)[v * 3];
    if (!std::isfinite(p[0]) || !std::isfinite(p[1]) || !std::isfinite(p[2])) {
      return MakeError(what + ": POSITION " + Str(uint64_t{v}) + " is not finite");
    }
    out.positions[v] = glm::vec3(p[0], p[1], p[2]);
  }

  // Optional attributes; each must have one element per vertex.
  const auto read = [&](const std::string& name, const AttributeRule& rule,
                        std::size_t& n_components) -> Expected<std::vector<float>> {
    const auto it = primitive.attributes.find(name);
    if (it == primitive.attributes.end()) return std::vector<float>{};
    const bool known = it->second >= 0 && static_cast<std::size_t>(it->second) < model_.accessors.size();
    if (known && count_of(it->second) != vertex_count) {
      return MakeError(what + ": " + name + " has " + Str(count_of(it->second)) + " elements, POSITION has " +
                       Str(uint64_t{vertex_count}));
    }
    return ReadFloats(model_, it->second, what + " " + name, rule, n_components);
  };
  std::size_t n = 0;
  Expected<std::vector<float>> normals =
      read("NORMAL", AttributeRule{{TINYGLTF_TYPE_VEC3}, false, quantized_}, n);
  if (!normals) return normals.error();
  for (std::size_t v = 0; v < normals->size() / 3; ++v) {
    out.normals.emplace_back((*normals)[v * 3], (*normals)[v * 3 + 1], (*normals)[v * 3 + 2]);
  }
  Expected<std::vector<float>> tangents =
      read("TANGENT", AttributeRule{{TINYGLTF_TYPE_VEC4}, false, quantized_}, n);
  if (!tangents) return tangents.error();
  for (std::size_t v = 0; v < tangents->size() / 4; ++v) {
    const float* t = &(*tangents)[v * 4];
    out.tangents.emplace_back(t[0], t[1], t[2], t[3] < 0.0f ? -1.0f : 1.0f);
  }
  for (int set = 0; set < 2; ++set) {
    Expected<std::vector<float>> uv =
        read("TEXCOORD_" + Str(set), AttributeRule{{TINYGLTF_TYPE_VEC2}, true, quantized_, quantized_}, n);
    if (!uv) return uv.error();
    ReplaceNonFinite(uv.value(), what + " TEXCOORD_" + Str(set));
    std::vector<glm::vec2>& target = set == 0 ? out.texcoords0 : out.texcoords1;
    for (std::size_t v = 0; v < uv->size() / 2; ++v) target.emplace_back((*uv)[v * 2], (*uv)[v * 2 + 1]);
  }
  WarnMissingTexcoords(out, what);
  std::size_t color_components = 0;
  Expected<std::vector<float>> colors =
      read("COLOR_0", AttributeRule{{TINYGLTF_TYPE_VEC3, TINYGLTF_TYPE_VEC4}, true}, color_components);
  if (!colors) return colors.error();
  ReplaceNonFinite(colors.value(), what + " COLOR_0");
  if (colors->empty()) {
    out.colors.assign(vertex_count, glm::vec4(1.0f));
  } else {
    for (std::size_t v = 0; v < vertex_count; ++v) {
      const float* c = &(*colors)[v * color_components];
      out.colors.emplace_back(c[0], c[1], c[2], color_components == 4 ? c[3] : 1.0f);
    }
  }
  for (const auto& [name, accessor] : primitive.attributes) {
    if (name != "POSITION" && name != "NORMAL" && name != "TANGENT" && name != "TEXCOORD_0" &&
        name != "TEXCOORD_1" && name != "COLOR_0") {
      ignored_attributes_.insert(name);
    }
  }

  // Indices: given (checked against the vertex count) or implicit 0..n-1.
  std::vector<uint32_t> given;
  const bool indexed = primitive.indices >= 0;
  if (indexed) {
    if (count_of(primitive.indices) > 3 * kMaxSceneTriangles + 2) {
      return MakeError(what + ": " + Str(count_of(primitive.indices)) + " indices exceed the scene limit");
    }
    Expected<std::vector<uint32_t>> indices = ReadIndices(model_, primitive.indices, what + " indices");
    if (!indices) return indices.error();
    given = std::move(indices).value();
    for (std::size_t k = 0; k < given.size(); ++k) {
      if (given[k] >= vertex_count) {
        return MakeError(what + ": index " + Str(uint64_t{given[k]}) + " (element " + Str(uint64_t{k}) +
                         ") out of range of " + Str(uint64_t{vertex_count}) + " vertices");
      }
    }
  }
  const std::size_t index_count = indexed ? given.size() : vertex_count;
  const auto vertex_at = [&](std::size_t k) { return indexed ? given[k] : static_cast<uint32_t>(k); };

  // glTF 2.0 spec section 3.7.2.1 "Topology Types": strip triangle i = (v_i, v_{i+1+i%2}, v_{i+2-i%2}),
  // fan triangle i = (v_{i+1}, v_{i+2}, v_0).
  std::size_t triangles = 0;
  if (primitive.mode == TINYGLTF_MODE_TRIANGLES) {
    triangles = index_count / 3;
    if (index_count % 3 != 0) {
      Warn(what + ": " + Str(uint64_t{index_count}) + " vertices is not a multiple of 3, the last " +
           Str(uint64_t{index_count % 3}) + " ignored");
    }
  } else {
    triangles = index_count >= 3 ? index_count - 2 : 0;
  }
  if (triangles > kMaxSceneTriangles) {
    return MakeError(what + ": more than " + Str(kMaxSceneTriangles) + " triangles");
  }
  out.indices.reserve(triangles * 3);
  for (std::size_t i = 0; i < triangles; ++i) {
    if (primitive.mode == TINYGLTF_MODE_TRIANGLES) {
      out.indices.insert(out.indices.end(), {vertex_at(3 * i), vertex_at(3 * i + 1), vertex_at(3 * i + 2)});
    } else if (primitive.mode == TINYGLTF_MODE_TRIANGLE_STRIP) {
      const std::size_t odd = i % 2;
      out.indices.insert(out.indices.end(), {vertex_at(i), vertex_at(i + 1 + odd), vertex_at(i + 2 - odd)});
    } else {
      out.indices.insert(out.indices.end(), {vertex_at(i + 1), vertex_at(i + 2), vertex_at(0)});
    }
  }

  // No normals: flat normals, one vertex per triangle corner (spec section 3.7.2.1: "client implementations
  // MUST calculate flat normals and the provided tangents (if present) MUST be ignored").
  if (out.normals.empty()) {
    const std::size_t corners = out.indices.size();
    if (corners > kMaxSceneVertices) {
      return MakeError(what + ": " + Str(uint64_t{corners}) +
                       " vertices after unwelding for flat normals exceed " + Str(kMaxSceneVertices));
    }
    LocalPrimitive flat;
    flat.material = out.material;
    flat.positions.reserve(corners);
    flat.normals.reserve(corners);
    flat.colors.reserve(corners);
    for (std::size_t k = 0; k < corners; ++k) {
      const uint32_t v = out.indices[k];
      flat.positions.push_back(out.positions[v]);
      flat.colors.push_back(out.colors[v]);
      if (!out.texcoords0.empty()) flat.texcoords0.push_back(out.texcoords0[v]);
      if (!out.texcoords1.empty()) flat.texcoords1.push_back(out.texcoords1[v]);
      flat.indices.push_back(static_cast<uint32_t>(k));
    }
    for (std::size_t t = 0; t < corners / 3; ++t) {
      const glm::dvec3 p0(flat.positions[3 * t]);
      const glm::dvec3 p1(flat.positions[3 * t + 1]);
      const glm::dvec3 p2(flat.positions[3 * t + 2]);
      glm::vec3 normal = NormalizeOrZero(glm::cross(p1 - p0, p2 - p0));
      if (normal == glm::vec3(0.0f)) normal = glm::vec3(0.0f, 0.0f, 1.0f);  // degenerate triangle
      flat.normals.insert(flat.normals.end(), {normal, normal, normal});
    }
    return flat;
  }
  return out;
}

Expected<const LocalPrimitive*> Converter::Primitive(int mesh_index, int primitive_index) {
  const auto key = std::make_pair(mesh_index, primitive_index);
  auto it = primitives_.find(key);
  if (it == primitives_.end()) {
    Expected<LocalPrimitive> converted = ConvertPrimitive(mesh_index, primitive_index);
    if (!converted) return converted.error();
    it = primitives_.emplace(key, std::move(converted).value()).first;
  }
  return &it->second;
}

Status Converter::Instance(int node_index, int mesh_index, int primitive_index, const LocalPrimitive& local,
                           const glm::dmat4& world) {
  const std::size_t vertex_count = local.positions.size();
  total_vertices_ += vertex_count;
  total_triangles_ += local.indices.size() / 3;
  if (total_vertices_ > kMaxSceneVertices || total_triangles_ > kMaxSceneTriangles) {
    return MakeError("the flattened scene exceeds " + Str(kMaxSceneVertices) + " vertices or " +
                     Str(kMaxSceneTriangles) + " triangles");
  }
  const tinygltf::Node& node = model_.nodes[static_cast<std::size_t>(node_index)];
  const tinygltf::Mesh& mesh = model_.meshes[static_cast<std::size_t>(mesh_index)];
  MeshInstance out;
  out.name = (node.name.empty() ? "node " + Str(node_index) : node.name) + "/" +
             (mesh.name.empty() ? "mesh " + Str(mesh_index) : mesh.name) + "/primitive " +
             Str(primitive_index);
  out.node = node_index;
  out.mesh = mesh_index;
  out.primitive = primitive_index;
  out.world_from_local = glm::mat4(world);
  out.material = local.material >= 0 ? local.material : DefaultMaterial();

  const glm::dmat3 linear = Upper3x3(world);
  const double det = glm::determinant(linear);
  const glm::dmat3 normal_matrix = det < 0.0 ? -Cofactor(linear) : Cofactor(linear);  // ~ M^-T, sign kept
  const bool mirrored = det < 0.0;

  out.positions.reserve(vertex_count);
  for (const glm::vec3& p : local.positions) {
    const glm::dvec4 w = world * glm::dvec4(glm::dvec3(p), 1.0);
    if (!FitsFloat(w.x) || !FitsFloat(w.y) || !FitsFloat(w.z)) {
      return MakeError("node " + Str(node_index) + ": a world position of mesh " + Str(mesh_index) +
                       " is not finite (transform overflows)");
    }
    out.positions.push_back(glm::vec3(w));
  }
  out.normals.reserve(vertex_count);
  for (const glm::vec3& n : local.normals) {
    out.normals.push_back(NormalizeOrZero(normal_matrix * glm::dvec3(n)));
  }
  if (!local.normals.empty() && !local.tangents.empty()) {
    out.tangents.reserve(vertex_count);
    for (const glm::vec4& t : local.tangents) {
      out.tangents.emplace_back(NormalizeOrZero(linear * glm::dvec3(glm::vec3(t))), mirrored ? -t.w : t.w);
    }
  }
  out.texcoords0 = local.texcoords0;
  out.texcoords1 = local.texcoords1;
  out.colors = local.colors;
  out.indices = local.indices;
  if (mirrored) {  // keep counter-clockwise front faces in world space
    for (std::size_t k = 0; k + 2 < out.indices.size(); k += 3) {
      std::swap(out.indices[k + 1], out.indices[k + 2]);
    }
  }
  scene_.meshes.push_back(std::move(out));
  return OkStatus();
}

void Converter::AddCamera(int node_index, const glm::dmat4& world) {
  const int camera_index = model_.nodes[static_cast<std::size_t>(node_index)].camera;
  const tinygltf::Camera& camera = model_.cameras[static_cast<std::size_t>(camera_index)];
  const std::string what = "camera " + Str(camera_index) + " (node " + Str(node_index) + ")";
  SceneCamera out;
  out.name = camera.name.empty() ? "camera " + Str(camera_index) : camera.name;
  out.from_file = true;
  if (camera.type == "perspective") {
    const tinygltf::PerspectiveCamera& p = camera.perspective;
    const bool ok = std::isfinite(p.yfov) && p.yfov > 0.0 && p.yfov < 3.14159265358979 &&
                    FitsFloat(p.znear) && p.znear > 0.0 && FitsFloat(p.zfar) &&
                    (p.zfar == 0.0 || p.zfar > p.znear) && FitsFloat(p.aspectRatio) && p.aspectRatio >= 0.0;
    if (!ok) {
      Warn(what + ": invalid perspective parameters, ignored");
      return;
    }
    out.projection = CameraProjection::kPerspective;
    out.yfov_rad = static_cast<float>(p.yfov);
    out.aspect_ratio = static_cast<float>(p.aspectRatio);
    out.znear_m = static_cast<float>(p.znear);
    out.zfar_m = static_cast<float>(p.zfar);
  } else if (camera.type == "orthographic") {
    const tinygltf::OrthographicCamera& o = camera.orthographic;
    const bool ok = FitsFloat(o.xmag) && o.xmag != 0.0 && FitsFloat(o.ymag) && o.ymag != 0.0 &&
                    FitsFloat(o.znear) && o.znear >= 0.0 && FitsFloat(o.zfar) && o.zfar > o.znear;
    if (!ok) {
      Warn(what + ": invalid orthographic parameters, ignored");
      return;
    }
    out.projection = CameraProjection::kOrthographic;
    out.xmag = static_cast<float>(o.xmag);
    out.ymag = static_cast<float>(o.ymag);
    out.znear_m = static_cast<float>(o.znear);
    out.zfar_m = static_cast<float>(o.zfar);
  } else {
    Warn(what + ": unknown type '" + camera.type + "', ignored");
    return;
  }
  const glm::dmat3 linear = Upper3x3(world);
  out.world_from_camera = glm::mat4(world);
  out.position = glm::vec3(world[3]);
  out.forward = NormalizeOrZero(linear * glm::dvec3(0.0, 0.0, -1.0));
  out.up = NormalizeOrZero(linear * glm::dvec3(0.0, 1.0, 0.0));
  if (out.forward == glm::vec3(0.0f) || out.up == glm::vec3(0.0f) || !std::isfinite(out.position.x) ||
      !std::isfinite(out.position.y) || !std::isfinite(out.position.z)) {
    Warn(what + ": degenerate transform, ignored");
    return;
  }
  scene_.cameras.push_back(std::move(out));
}

Status Converter::AddLight(int node_index, const glm::dmat4& world) {
  const tinygltf::Node& node = model_.nodes[static_cast<std::size_t>(node_index)];
  const auto ext = node.extensions.find("KHR_lights_punctual");
  if (ext == node.extensions.end()) return OkStatus();
  const std::string what = "node " + Str(node_index) + " KHR_lights_punctual";
  const std::optional<double> light_number =
      ext->second.IsObject() && ext->second.Has("light") ? Number(ext->second.Get("light")) : std::nullopt;
  if (!light_number) return MakeError(what + ": no light index");
  if (*light_number < 0.0 || *light_number >= static_cast<double>(model_.lights.size()) ||
      *light_number != std::floor(*light_number)) {
    return MakeError(what + ": light " + FormatNumber(*light_number) + " out of range (" +
                     Str(uint64_t{model_.lights.size()}) + " lights)");
  }
  const auto light_index = static_cast<std::size_t>(*light_number);
  const tinygltf::Light& light = model_.lights[light_index];
  const std::string light_what = "light " + Str(uint64_t{light_index});
  SceneLight out;
  out.name = light.name.empty() ? light_what : light.name;
  out.node = node_index;
  if (light.type == "directional") {
    out.type = LightType::kDirectional;
  } else if (light.type == "point") {
    out.type = LightType::kPoint;
  } else if (light.type == "spot") {
    out.type = LightType::kSpot;
  } else {
    Warn(light_what + ": unknown type '" + light.type + "', ignored");
    return OkStatus();
  }
  if (light.color.size() == 3 && AllFitFloat(light.color)) {
    out.color = glm::vec3(glm::dvec3(light.color[0], light.color[1], light.color[2]));
  } else if (!light.color.empty()) {
    Warn(light_what + ": color is not 3 finite numbers, using white");
  }
  if (FitsFloat(light.intensity) && light.intensity >= 0.0) {
    out.intensity = static_cast<float>(light.intensity);
  } else {
    Warn(light_what + ": intensity is not a finite number >= 0, using 1");
  }
  if (FitsFloat(light.range) && light.range >= 0.0) {
    out.range_m = static_cast<float>(light.range);
  } else {
    Warn(light_what + ": range is not a finite number > 0, using infinite");
  }
  if (out.type == LightType::kSpot) {
    const double inner = light.spot.innerConeAngle;
    const double outer = light.spot.outerConeAngle;
    // The README asks for 0 <= inner < outer <= pi/2. Blender writes inner == outer for a spot blend of 0,
    // and outer = float(pi/2) = pi/2 + 4.4e-8 for its widest spot: both are kept (a hard-edged cone; the
    // cone ramp's max(1e-3, cos inner - cos outer) keeps it finite), outer clamped to pi/2.
    constexpr double kHalfPi = 1.5707963267948966;
    if (std::isfinite(inner) && std::isfinite(outer) && inner >= 0.0 && inner <= outer && outer > 0.0 &&
        outer <= kHalfPi + 1e-6) {
      out.outer_cone_rad = static_cast<float>(std::min(outer, kHalfPi));
      out.inner_cone_rad = std::min(static_cast<float>(inner), out.outer_cone_rad);
    } else {
      Warn(light_what + ": spot cone angles not 0 <= inner <= outer <= pi/2, outer > 0; using 0 and pi/4");
    }
  }
  out.position = glm::vec3(world[3]);
  out.direction = NormalizeOrZero(Upper3x3(world) * glm::dvec3(0.0, 0.0, -1.0));
  if (out.direction == glm::vec3(0.0f) || !std::isfinite(out.position.x) || !std::isfinite(out.position.y) ||
      !std::isfinite(out.position.z)) {
    Warn(light_what + " (node " + Str(node_index) + "): degenerate transform, ignored");
    return OkStatus();
  }
  scene_.lights.push_back(std::move(out));
  return OkStatus();
}

Status Converter::Run() {
  if (model_.asset.version.rfind("2.", 0) != 0) {
    return MakeError("asset version '" + model_.asset.version + "' is not glTF 2.x");
  }
  if (Status s = CheckExtensions(); !s) return s;
  if (Status s = ConvertImages(); !s) return s;
  ConvertSamplers();
  if (Status s = ConvertMaterials(); !s) return s;
  Expected<std::vector<int>> roots = CheckNodeGraphAndRoots();
  if (!roots) return roots.error();

  // Depth-first, pre-order, children in file order; the forest check above guarantees termination.
  std::vector<glm::dmat4> world(model_.nodes.size(), glm::dmat4(1.0));
  std::vector<int> parent(model_.nodes.size(), -1);
  std::vector<int> stack(roots->rbegin(), roots->rend());
  while (!stack.empty()) {
    const int n = stack.back();
    stack.pop_back();
    const tinygltf::Node& node = model_.nodes[static_cast<std::size_t>(n)];
    Expected<glm::dmat4> local = LocalMatrix(n);
    if (!local) return local.error();
    const int p = parent[static_cast<std::size_t>(n)];
    world[static_cast<std::size_t>(n)] = p >= 0 ? world[static_cast<std::size_t>(p)] * *local : *local;
    const glm::dmat4& m = world[static_cast<std::size_t>(n)];
    for (int c = 0; c < 4; ++c) {
      for (int r = 0; r < 4; ++r) {
        if (!FitsFloat(m[c][r])) return MakeError("node " + Str(n) + ": world transform exceeds float range");
      }
    }

    if (node.skin >= 0) ignored_skins_ = true;
    if (node.mesh >= 0) {
      if (static_cast<std::size_t>(node.mesh) >= model_.meshes.size()) {
        return MakeError("node " + Str(n) + ": mesh " + Str(node.mesh) + " out of range (" +
                         Str(uint64_t{model_.meshes.size()}) + " meshes)");
      }
      const std::size_t primitive_count =
          model_.meshes[static_cast<std::size_t>(node.mesh)].primitives.size();
      for (std::size_t i = 0; i < primitive_count; ++i) {
        Expected<const LocalPrimitive*> primitive = Primitive(node.mesh, static_cast<int>(i));
        if (!primitive) return primitive.error();
        if ((*primitive)->skipped) continue;
        if (Status s = Instance(n, node.mesh, static_cast<int>(i), **primitive, m); !s) return s;
      }
    }
    if (node.camera >= 0) {
      if (static_cast<std::size_t>(node.camera) >= model_.cameras.size()) {
        return MakeError("node " + Str(n) + ": camera " + Str(node.camera) + " out of range (" +
                         Str(uint64_t{model_.cameras.size()}) + " cameras)");
      }
      AddCamera(n, m);
    }
    if (Status s = AddLight(n, m); !s) return s;
    for (auto child = node.children.rbegin(); child != node.children.rend(); ++child) {
      parent[static_cast<std::size_t>(*child)] = n;
      stack.push_back(*child);
    }
  }

  if (!ignored_attributes_.empty()) Warn("vertex attributes ignored: " + Join(ignored_attributes_));
  if (ignored_morph_targets_) Warn("morph targets ignored: base shapes used");
  if (ignored_skins_) Warn("skins ignored: meshes drawn in their bind pose");
  if (!model_.animations.empty()) Warn(Str(uint64_t{model_.animations.size()}) + " animation(s) ignored");

  scene_.bounds = ComputeBounds(scene_.meshes);
  scene_.camera = scene_.cameras.empty() ? DefaultCamera(scene_.bounds) : scene_.cameras.front();
  return OkStatus();
}

Expected<Scene> LoadGltfOrReason(const std::string& path) {
  Expected<gltf::ParsedGltf> parsed = gltf::ParseGltfFile(path);
  if (!parsed) return parsed.error();
  Scene scene;
  scene.source = path;
  scene.warnings = std::move(parsed->warnings);
  Converter converter(parsed->model, parsed->image_failures, scene);
  if (Status s = converter.Run(); !s) return s.error();
  return scene;
}

}  // namespace

Expected<Scene> LoadGltf(const std::string& path) {
  try {
    Expected<Scene> scene = LoadGltfOrReason(path);
    if (!scene) return MakeError("cannot load '" + path + "': " + OneLine(scene.error().message));
    return scene;
  } catch (const std::bad_alloc&) {
    return MakeError("cannot load '" + path + "': out of memory");
  } catch (const std::exception& e) {
    return MakeError("cannot load '" + path + "': " + OneLine(e.what()));
  }
}

}  // namespace xs
