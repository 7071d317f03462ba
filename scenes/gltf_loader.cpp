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
#include "scenes/gltf_converter.h"
#include "scenes/gltf_io.h"

namespace xs::scenes {
namespace gltf {
namespace {

constexpr std::array<std::string_view, 5> kSupportedExtensions = {
    "KHR_lights_punctual", "KHR_materials_emissive_strength", "KHR_materials_unlit", "KHR_mesh_quantization",
    "KHR_texture_transform"};

bool IsSupportedExtension(const std::string& name) {
  return std::find(kSupportedExtensions.begin(), kSupportedExtensions.end(), name) !=
         kSupportedExtensions.end();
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

}  // namespace

core::Status Converter::CheckExtensions() {
  std::set<std::string> unsupported_required;
  for (const std::string& name : model_.extensionsRequired) {
    if (!IsSupportedExtension(name)) unsupported_required.insert(name);
  }
  if (!unsupported_required.empty()) {
    return core::MakeError("requires unsupported extension(s): " + Join(unsupported_required));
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
  return core::OkStatus();
}

core::Status Converter::Run() {
  if (model_.asset.version.rfind("2.", 0) != 0) {
    return core::MakeError("asset version '" + model_.asset.version + "' is not glTF 2.x");
  }
  if (core::Status s = CheckExtensions(); !s) return s;
  if (core::Status s = ConvertImages(); !s) return s;
  ConvertSamplers();
  if (core::Status s = ConvertMaterials(); !s) return s;
  core::Expected<std::vector<int>> roots = CheckNodeGraphAndRoots();
  if (!roots) return roots.error();

  // Depth-first, pre-order, children in file order; the forest check above guarantees termination.
  std::vector<glm::dmat4> world(model_.nodes.size(), glm::dmat4(1.0));
  std::vector<int> parent(model_.nodes.size(), -1);
  std::vector<int> stack(roots->rbegin(), roots->rend());
  while (!stack.empty()) {
    const int n = stack.back();
    stack.pop_back();
    const tinygltf::Node& node = model_.nodes[static_cast<std::size_t>(n)];
    core::Expected<glm::dmat4> local = LocalMatrix(n);
    if (!local) return local.error();
    const int p = parent[static_cast<std::size_t>(n)];
    world[static_cast<std::size_t>(n)] = p >= 0 ? world[static_cast<std::size_t>(p)] * *local : *local;
    const glm::dmat4& m = world[static_cast<std::size_t>(n)];
    for (int c = 0; c < 4; ++c) {
      for (int r = 0; r < 4; ++r) {
        if (!FitsFloat(m[c][r]))
          return core::MakeError("node " + Str(n) + ": world transform exceeds float range");
      }
    }

    if (node.skin >= 0) ignored_skins_ = true;
    if (node.mesh >= 0) {
      if (static_cast<std::size_t>(node.mesh) >= model_.meshes.size()) {
        return core::MakeError("node " + Str(n) + ": mesh " + Str(node.mesh) + " out of range (" +
                               Str(uint64_t{model_.meshes.size()}) + " meshes)");
      }
      const std::size_t primitive_count =
          model_.meshes[static_cast<std::size_t>(node.mesh)].primitives.size();
      for (std::size_t i = 0; i < primitive_count; ++i) {
        core::Expected<const LocalPrimitive*> primitive = Primitive(node.mesh, static_cast<int>(i));
        if (!primitive) return primitive.error();
        if ((*primitive)->skipped) continue;
        if (core::Status s = Instance(n, node.mesh, static_cast<int>(i), **primitive, m); !s) return s;
      }
    }
    if (node.camera >= 0) {
      if (static_cast<std::size_t>(node.camera) >= model_.cameras.size()) {
        return core::MakeError("node " + Str(n) + ": camera " + Str(node.camera) + " out of range (" +
                               Str(uint64_t{model_.cameras.size()}) + " cameras)");
      }
      AddCamera(n, m);
    }
    if (core::Status s = AddLight(n, m); !s) return s;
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
  return core::OkStatus();
}

}  // namespace gltf

namespace {

core::Expected<Scene> LoadGltfOrReason(const std::string& path) {
  core::Expected<gltf::ParsedGltf> parsed = gltf::ParseGltfFile(path);
  if (!parsed) return parsed.error();
  Scene scene;
  scene.source = path;
  scene.warnings = std::move(parsed->warnings);
  gltf::Converter converter(parsed->model, parsed->image_failures, scene);
  if (core::Status s = converter.Run(); !s) return s.error();
  return scene;
}

}  // namespace

core::Expected<Scene> LoadGltf(const std::string& path) {
  try {
    core::Expected<Scene> scene = LoadGltfOrReason(path);
    if (!scene) return core::MakeError("cannot load '" + path + "': " + gltf::OneLine(scene.error().message));
    return scene;
  } catch (const std::bad_alloc&) {
    return core::MakeError("cannot load '" + path + "': out of memory");
  } catch (const std::exception& e) {
    return core::MakeError("cannot load '" + path + "': " + gltf::OneLine(e.what()));
  }
}

}  // namespace xs::scenes
