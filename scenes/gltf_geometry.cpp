// The glTF node graph, local matrices, primitives (attributes, indices, modes) and their placement in world
// space (gltf_converter.h; the rules are gltf_loader.h's).
#include "scenes/gltf_converter.h"
#include "scenes/scene_limits.h"

#include <cstddef>
#include <string>

namespace xs::scenes::gltf {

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

// The node graph must be a forest (glTF 2.0 spec section 3.5.3: "node hierarchy MUST be a set of disjoint
// strict trees"); the scene's nodes must be roots. Returns the roots to traverse.
core::Expected<std::vector<int>> Converter::CheckNodeGraphAndRoots() {
  const std::size_t node_count = model_.nodes.size();
  std::vector<int> parent(node_count, -1);
  for (std::size_t n = 0; n < node_count; ++n) {
    for (int child : model_.nodes[n].children) {
      if (child < 0 || static_cast<std::size_t>(child) >= node_count) {
        return core::MakeError("node " + Str(uint64_t{n}) + ": child " + Str(child) + " out of range (" +
                               Str(uint64_t{node_count}) + " nodes)");
      }
      if (static_cast<std::size_t>(child) == n) {
        return core::MakeError("node " + Str(uint64_t{n}) + " is its own child");
      }
      int& p = parent[static_cast<std::size_t>(child)];
      if (p == static_cast<int>(n)) {
        return core::MakeError("node " + Str(uint64_t{n}) + " lists node " + Str(child) +
                               " as a child twice");
      }
      if (p >= 0) {
        return core::MakeError("node " + Str(child) + " has two parents (nodes " + Str(p) + " and " +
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
      return core::MakeError("the node hierarchy has a cycle through node " + Str(n));
    }
    for (int c : chain) state[static_cast<std::size_t>(c)] = 2;
  }

  std::vector<int> roots;
  if (model_.scenes.empty()) {
    if (model_.defaultScene >= 0) {
      return core::MakeError("scene " + Str(model_.defaultScene) + " out of range (0 scenes)");
    }
    for (std::size_t n = 0; n < node_count; ++n) {
      if (parent[n] < 0) roots.push_back(static_cast<int>(n));
    }
    if (!roots.empty()) Warn("no scenes defined: drawing every root node");
    return roots;
  }
  if (model_.defaultScene >= 0 && static_cast<std::size_t>(model_.defaultScene) >= model_.scenes.size()) {
    return core::MakeError("scene " + Str(model_.defaultScene) + " out of range (" +
                           Str(uint64_t{model_.scenes.size()}) + " scenes)");
  }
  const std::size_t scene_index =
      model_.defaultScene >= 0 ? static_cast<std::size_t>(model_.defaultScene) : 0;
  std::vector<bool> listed(node_count, false);
  for (int n : model_.scenes[scene_index].nodes) {
    if (n < 0 || static_cast<std::size_t>(n) >= node_count) {
      return core::MakeError("scene " + Str(uint64_t{scene_index}) + ": node " + Str(n) + " out of range (" +
                             Str(uint64_t{node_count}) + " nodes)");
    }
    if (parent[static_cast<std::size_t>(n)] >= 0) {
      return core::MakeError("scene " + Str(uint64_t{scene_index}) + " lists node " + Str(n) +
                             ", a child of node " + Str(parent[static_cast<std::size_t>(n)]) + ", as a root");
    }
    if (listed[static_cast<std::size_t>(n)]) {
      return core::MakeError("scene " + Str(uint64_t{scene_index}) + " lists node " + Str(n) + " twice");
    }
    listed[static_cast<std::size_t>(n)] = true;
    roots.push_back(n);
  }
  return roots;
}

// glTF 2.0 spec section 3.5.2: `matrix` (column-major) or T * R * S, rotation a unit quaternion (x, y, z, w).
core::Expected<glm::dmat4> Converter::LocalMatrix(int node_index) const {
  const tinygltf::Node& node = model_.nodes[static_cast<std::size_t>(node_index)];
  const std::string what = "node " + Str(node_index);
  if (!node.matrix.empty()) {
    if (node.matrix.size() != 16) {
      return core::MakeError(what + ": matrix has " + Str(uint64_t{node.matrix.size()}) + " numbers, not 16");
    }
    if (!AllFinite(node.matrix)) return core::MakeError(what + ": matrix is not finite");
    glm::dmat4 m(1.0);
    for (int c = 0; c < 4; ++c) {
      for (int r = 0; r < 4; ++r) m[c][r] = node.matrix[static_cast<std::size_t>(c * 4 + r)];
    }
    return m;
  }
  const auto check = [&](const std::vector<double>& values, std::size_t size,
                         const char* name) -> core::Status {
    if (values.empty()) return core::OkStatus();
    if (values.size() != size) {
      return core::MakeError(what + ": " + name + " has " + Str(uint64_t{values.size()}) + " numbers, not " +
                             Str(uint64_t{size}));
    }
    if (!AllFinite(values)) return core::MakeError(what + ": " + name + " is not finite");
    return core::OkStatus();
  };
  if (core::Status s = check(node.translation, 3, "translation"); !s) return s.error();
  if (core::Status s = check(node.rotation, 4, "rotation"); !s) return s.error();
  if (core::Status s = check(node.scale, 3, "scale"); !s) return s.error();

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
      return core::MakeError(what + ": rotation is not a unit quaternion");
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

core::Expected<LocalPrimitive> Converter::ConvertPrimitive(int mesh_index, int primitive_index) {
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
    return core::MakeError(what + ": invalid mode " + Str(primitive.mode));
  }

  if (primitive.material >= 0 && static_cast<std::size_t>(primitive.material) >= model_.materials.size()) {
    return core::MakeError(what + ": material " + Str(primitive.material) + " out of range (" +
                           Str(uint64_t{model_.materials.size()}) + " materials)");
  }
  out.material = primitive.material;
  if (!primitive.targets.empty()) ignored_morph_targets_ = true;

  const auto position_it = primitive.attributes.find("POSITION");
  if (position_it == primitive.attributes.end()) return core::MakeError(what + ": no POSITION attribute");

  // Counts are checked against the scene limits before anything is read or allocated.
  const auto count_of = [&](int accessor) -> uint64_t {
    return accessor >= 0 && static_cast<std::size_t>(accessor) < model_.accessors.size()
               ? uint64_t{model_.accessors[static_cast<std::size_t>(accessor)].count}
               : 0;
  };
  if (count_of(position_it->second) > kMaxSceneVertices) {
    return core::MakeError(what + ": " + Str(count_of(position_it->second)) +
                           " vertices exceed the scene limit of " + Str(kMaxSceneVertices));
  }
  std::size_t components = 0;
  core::Expected<std::vector<float>> positions =
      ReadFloats(model_, position_it->second, what + " POSITION",
                 AttributeRule{{TINYGLTF_TYPE_VEC3}, quantized_, quantized_, quantized_}, components);
  if (!positions) return positions.error();
  const std::size_t vertex_count = positions->size() / 3;
  out.positions.resize(vertex_count);
  for (std::size_t v = 0; v < vertex_count; ++v) {
    const float* p = &(*positions)[v * 3];
    if (!std::isfinite(p[0]) || !std::isfinite(p[1]) || !std::isfinite(p[2])) {
      return core::MakeError(what + ": POSITION " + Str(uint64_t{v}) + " is not finite");
    }
    out.positions[v] = glm::vec3(p[0], p[1], p[2]);
  }

  // Optional attributes; each must have one element per vertex.
  const auto read = [&](const std::string& name, const AttributeRule& rule,
                        std::size_t& n_components) -> core::Expected<std::vector<float>> {
    const auto it = primitive.attributes.find(name);
    if (it == primitive.attributes.end()) return std::vector<float>{};
    const bool known = it->second >= 0 && static_cast<std::size_t>(it->second) < model_.accessors.size();
    if (known && count_of(it->second) != vertex_count) {
      return core::MakeError(what + ": " + name + " has " + Str(count_of(it->second)) +
                             " elements, POSITION has " + Str(uint64_t{vertex_count}));
    }
    return ReadFloats(model_, it->second, what + " " + name, rule, n_components);
  };
  std::size_t n = 0;
  core::Expected<std::vector<float>> normals =
      read("NORMAL", AttributeRule{{TINYGLTF_TYPE_VEC3}, false, quantized_}, n);
  if (!normals) return normals.error();
  for (std::size_t v = 0; v < normals->size() / 3; ++v) {
    out.normals.emplace_back((*normals)[v * 3], (*normals)[v * 3 + 1], (*normals)[v * 3 + 2]);
  }
  core::Expected<std::vector<float>> tangents =
      read("TANGENT", AttributeRule{{TINYGLTF_TYPE_VEC4}, false, quantized_}, n);
  if (!tangents) return tangents.error();
  for (std::size_t v = 0; v < tangents->size() / 4; ++v) {
    const float* t = &(*tangents)[v * 4];
    out.tangents.emplace_back(t[0], t[1], t[2], t[3] < 0.0f ? -1.0f : 1.0f);
  }
  for (int set = 0; set < 2; ++set) {
    core::Expected<std::vector<float>> uv =
        read("TEXCOORD_" + Str(set), AttributeRule{{TINYGLTF_TYPE_VEC2}, true, quantized_, quantized_}, n);
    if (!uv) return uv.error();
    ReplaceNonFinite(uv.value(), what + " TEXCOORD_" + Str(set));
    std::vector<glm::vec2>& target = set == 0 ? out.texcoords0 : out.texcoords1;
    for (std::size_t v = 0; v < uv->size() / 2; ++v) target.emplace_back((*uv)[v * 2], (*uv)[v * 2 + 1]);
  }
  WarnMissingTexcoords(out, what);
  std::size_t color_components = 0;
  core::Expected<std::vector<float>> colors =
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
      return core::MakeError(what + ": " + Str(count_of(primitive.indices)) +
                             " indices exceed the scene limit");
    }
    core::Expected<std::vector<uint32_t>> indices = ReadIndices(model_, primitive.indices, what + " indices");
    if (!indices) return indices.error();
    given = std::move(indices).value();
    for (std::size_t k = 0; k < given.size(); ++k) {
      if (given[k] >= vertex_count) {
        return core::MakeError(what + ": index " + Str(uint64_t{given[k]}) + " (element " + Str(uint64_t{k}) +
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
    return core::MakeError(what + ": more than " + Str(kMaxSceneTriangles) + " triangles");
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
      return core::MakeError(what + ": " + Str(uint64_t{corners}) +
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

core::Expected<const LocalPrimitive*> Converter::Primitive(int mesh_index, int primitive_index) {
  const auto key = std::make_pair(mesh_index, primitive_index);
  auto it = primitives_.find(key);
  if (it == primitives_.end()) {
    core::Expected<LocalPrimitive> converted = ConvertPrimitive(mesh_index, primitive_index);
    if (!converted) return converted.error();
    it = primitives_.emplace(key, std::move(converted).value()).first;
  }
  return &it->second;
}

core::Status Converter::Instance(int node_index, int mesh_index, int primitive_index,
                                 const LocalPrimitive& local, const glm::dmat4& world) {
  const std::size_t vertex_count = local.positions.size();
  total_vertices_ += vertex_count;
  total_triangles_ += local.indices.size() / 3;
  if (total_vertices_ > kMaxSceneVertices || total_triangles_ > kMaxSceneTriangles) {
    return core::MakeError("the flattened scene exceeds " + Str(kMaxSceneVertices) + " vertices or " +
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
      return core::MakeError("node " + Str(node_index) + ": a world position of mesh " + Str(mesh_index) +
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
  return core::OkStatus();
}

}  // namespace xs::scenes::gltf
