#include "scenes/unlit_draw.h"

#include <algorithm>
#include <cmath>
#include <span>
#include <utility>

#include "raster/decoded_texels.h"
#include "shaders_cpp/math/transcendentals_f64.h"
#include "xenos_formats/rt_pixel_codec.h"

namespace xs::scenes {
namespace {

bool IsIdentity(const TextureTransform& t) {
  return t.offset == glm::vec2(0.0f) && t.rotation_rad == 0.0f && t.scale == glm::vec2(1.0f);
}

raster::MipFilter MipOf(GltfFilter min_filter) {
  switch (min_filter) {
    case GltfFilter::kNearestMipmapNearest:
    case GltfFilter::kLinearMipmapNearest:
      return raster::MipFilter::kPoint;
    case GltfFilter::kNearestMipmapLinear:
    case GltfFilter::kLinearMipmapLinear:
    case GltfFilter::kUnset:
      return raster::MipFilter::kLinear;
    case GltfFilter::kNearest:
    case GltfFilter::kLinear:
      return raster::MipFilter::kBaseMap;
  }
  return raster::MipFilter::kLinear;
}

raster::TextureFilter MinOf(GltfFilter min_filter) {
  switch (min_filter) {
    case GltfFilter::kNearest:
    case GltfFilter::kNearestMipmapNearest:
    case GltfFilter::kNearestMipmapLinear:
      return raster::TextureFilter::kPoint;
    case GltfFilter::kLinear:
    case GltfFilter::kLinearMipmapNearest:
    case GltfFilter::kLinearMipmapLinear:
    case GltfFilter::kUnset:
      return raster::TextureFilter::kLinear;
  }
  return raster::TextureFilter::kLinear;
}

raster::AddressMode AddressOf(GltfWrap wrap) {
  switch (wrap) {
    case GltfWrap::kClampToEdge:
      return raster::AddressMode::kClampToEdge;
    case GltfWrap::kMirroredRepeat:
      return raster::AddressMode::kMirroredRepeat;
    case GltfWrap::kRepeat:
      return raster::AddressMode::kRepeat;
  }
  return raster::AddressMode::kRepeat;
}

bool Finite(float v) { return std::isfinite(v); }

}  // namespace

glm::mat4 ViewFromWorld(const SceneCamera& camera) {
  const glm::vec3 f = glm::normalize(camera.forward);
  const glm::vec3 s = glm::normalize(glm::cross(f, camera.up));
  const glm::vec3 u = glm::cross(s, f);
  glm::mat4 view(1.0f);  // rows s, u, -f (glm is column-major: view[column][row])
  view[0][0] = s.x, view[1][0] = s.y, view[2][0] = s.z;
  view[0][1] = u.x, view[1][1] = u.y, view[2][1] = u.z;
  view[0][2] = -f.x, view[1][2] = -f.y, view[2][2] = -f.z;
  view[3][0] = -glm::dot(s, camera.position);
  view[3][1] = -glm::dot(u, camera.position);
  view[3][2] = glm::dot(f, camera.position);
  return view;
}

core::Expected<glm::mat4> ClipFromView(const SceneCamera& camera, float viewport_aspect) {
  if (!Finite(viewport_aspect) || viewport_aspect <= 0.0f)
    return core::MakeError("viewport aspect ratio must be positive and finite");
  const float n = camera.znear_m, far = camera.zfar_m;
  if (!Finite(n) || n <= 0.0f) return core::MakeError("camera '" + camera.name + "': znear must be positive");
  if (!Finite(far) || far < 0.0f || (far > 0.0f && far <= n))
    return core::MakeError("camera '" + camera.name + "': zfar must exceed znear");
  glm::mat4 clip(0.0f);
  if (camera.projection == CameraProjection::kPerspective) {
    if (!Finite(camera.yfov_rad) || camera.yfov_rad <= 0.0f || camera.yfov_rad >= 3.14159265f)
      return core::MakeError("camera '" + camera.name + "': yfov must be in (0, pi)");
    const float scale_y = static_cast<float>(1.0 / shaders::TanD(0.5 * static_cast<double>(camera.yfov_rad)));
    clip[0][0] = scale_y / viewport_aspect;
    clip[1][1] = scale_y;
    clip[2][3] = -1.0f;  // w = -z_view
    if (far == 0.0f) {   // z = -z_view - n: 0 at the near plane, -> w at infinity
      clip[2][2] = -1.0f;
      clip[3][2] = -n;
    } else {  // z = (-z_view * f - f n) / (f - n)
      clip[2][2] = far / (n - far);
      clip[3][2] = -(far * n) / (far - n);
    }
    return clip;
  }
  if (far == 0.0f) return core::MakeError("camera '" + camera.name + "': an orthographic camera needs zfar");
  if (!Finite(camera.ymag) || camera.ymag <= 0.0f)
    return core::MakeError("camera '" + camera.name + "': ymag must be positive");
  clip[0][0] = 1.0f / (camera.ymag * viewport_aspect);
  clip[1][1] = 1.0f / camera.ymag;
  clip[2][2] = -1.0f / (far - n);  // z = (-z_view - n) / (f - n)
  clip[3][2] = -n / (far - n);
  clip[3][3] = 1.0f;
  return clip;
}

core::Expected<glm::mat4> ClipFromWorld(const SceneCamera& camera, float viewport_aspect) {
  core::Expected<glm::mat4> projection = ClipFromView(camera, viewport_aspect);
  if (!projection) return projection.error();
  return *projection * ViewFromWorld(camera);
}

raster::SamplerState UnlitSampler(const SceneSampler* sampler) {
  const SceneSampler defaults;
  const SceneSampler& s = sampler != nullptr ? *sampler : defaults;
  raster::SamplerState out;
  out.mag_filter =
      s.mag_filter == GltfFilter::kNearest ? raster::TextureFilter::kPoint : raster::TextureFilter::kLinear;
  out.min_filter = MinOf(s.min_filter);
  out.mip_filter = MipOf(s.min_filter);
  out.address_u = AddressOf(s.wrap_s);
  out.address_v = AddressOf(s.wrap_t);
  return out;
}

raster::Texture UnlitBaseColorTexture(const SceneImage& image) {
  raster::Texture texture =
      raster::MakeTexture2DFromRgba8(image.pixels.pixels, static_cast<uint32_t>(image.pixels.width),
                                     static_cast<uint32_t>(image.pixels.height), true);
  texture.signs = {raster::TextureSign::kGamma, raster::TextureSign::kGamma, raster::TextureSign::kGamma,
                   raster::TextureSign::kUnsigned};
  raster::PrepareDecodedTexels(texture);
  return texture;
}

core::Expected<UnlitDraws> BuildUnlitDraws(const Scene& scene, const SceneCamera& camera,
                                           float viewport_aspect) {
  core::Expected<glm::mat4> clip_from_world = ClipFromWorld(camera, viewport_aspect);
  if (!clip_from_world) return clip_from_world.error();
  const glm::mat4 matrix = *clip_from_world;

  UnlitDraws out;
  std::vector<int> texture_of_image(scene.images.size(), -1);
  std::vector<int> shader_of_material(scene.materials.size(), -1);

  const auto texture_for = [&](int image) -> const raster::Texture* {
    if (image < 0 || static_cast<std::size_t>(image) >= scene.images.size()) return nullptr;
    const SceneImage& source = scene.images[static_cast<std::size_t>(image)];
    if (source.pixels.width <= 0 || source.pixels.height <= 0) return nullptr;
    int& slot = texture_of_image[static_cast<std::size_t>(image)];
    if (slot < 0) {
      out.textures.push_back(std::make_unique<raster::Texture>(UnlitBaseColorTexture(source)));
      slot = static_cast<int>(out.textures.size()) - 1;
    }
    return out.textures[static_cast<std::size_t>(slot)].get();
  };
  const auto shader_for = [&](int material_index) -> const shaders::UnlitShader* {
    int& slot = shader_of_material[static_cast<std::size_t>(material_index)];
    if (slot < 0) {
      const SceneMaterial& material = scene.materials[static_cast<std::size_t>(material_index)];
      const SceneTextureRef& ref = material.base_color_texture;
      const raster::Texture* texture = ref.present() ? texture_for(ref.image) : nullptr;
      const SceneSampler* sampler =
          ref.sampler >= 0 && static_cast<std::size_t>(ref.sampler) < scene.samplers.size()
              ? &scene.samplers[static_cast<std::size_t>(ref.sampler)]
              : nullptr;
      out.shaders.push_back(
          std::make_unique<shaders::UnlitShader>(material.base_color_factor, texture, UnlitSampler(sampler),
                                                 material.alpha_mode == AlphaMode::kOpaque));
      slot = static_cast<int>(out.shaders.size()) - 1;
    }
    return out.shaders[static_cast<std::size_t>(slot)].get();
  };

  // Opaque and mask meshes in scene order, then blended ones back to front.
  std::vector<int> opaque, blended;
  for (std::size_t m = 0; m < scene.meshes.size(); ++m) {
    const MeshInstance& mesh = scene.meshes[m];
    if (mesh.material < 0 || static_cast<std::size_t>(mesh.material) >= scene.materials.size())
      return core::MakeError("mesh '" + mesh.name + "' has material " + std::to_string(mesh.material) +
                             " of " + std::to_string(scene.materials.size()));
    if (mesh.indices.size() < 3 || mesh.positions.empty()) continue;
    const bool blend =
        scene.materials[static_cast<std::size_t>(mesh.material)].alpha_mode == AlphaMode::kBlend;
    (blend ? blended : opaque).push_back(static_cast<int>(m));
  }
  const glm::vec3 forward = glm::normalize(camera.forward);
  std::vector<float> depth(scene.meshes.size(), 0.0f);
  for (int m : blended) {
    const MeshInstance& mesh = scene.meshes[static_cast<std::size_t>(m)];
    glm::vec3 lo = mesh.positions.front(), hi = lo;
    for (const glm::vec3& p : mesh.positions) lo = glm::min(lo, p), hi = glm::max(hi, p);
    depth[static_cast<std::size_t>(m)] = glm::dot((lo + hi) * 0.5f - camera.position, forward);
  }
  std::stable_sort(blended.begin(), blended.end(), [&](int a, int b) {
    return depth[static_cast<std::size_t>(a)] > depth[static_cast<std::size_t>(b)];
  });
  std::vector<int> order = opaque;
  order.insert(order.end(), blended.begin(), blended.end());

  for (int m : order) {
    const MeshInstance& mesh = scene.meshes[static_cast<std::size_t>(m)];
    const SceneMaterial& material = scene.materials[static_cast<std::size_t>(mesh.material)];
    const SceneTextureRef& ref = material.base_color_texture;
    const std::vector<glm::vec2>& uvs = ref.texcoord == 1 ? mesh.texcoords1 : mesh.texcoords0;
    const bool transform = ref.present() && !IsIdentity(ref.transform);
    const glm::mat3 uv_matrix = transform ? UvTransformMatrix(ref.transform) : glm::mat3(1.0f);

    raster::DrawCall draw;
    draw.topology = raster::Topology::kTriangleList;
    draw.vertex_count = static_cast<uint32_t>(mesh.positions.size());
    draw.indices32 = std::span<const uint32_t>(mesh.indices.data(), mesh.indices.size() / 3 * 3);
    draw.varying_count = 2;
    const MeshInstance* mesh_ptr = &mesh;
    const std::vector<glm::vec2>* uv_ptr = &uvs;
    draw.vertex_stage = [mesh_ptr, uv_ptr, matrix, transform, uv_matrix](uint32_t i,
                                                                         raster::VertexOutput& vertex) {
      const glm::vec4 p = matrix * glm::vec4(mesh_ptr->positions[i], 1.0f);
      vertex.position = {p.x, p.y, p.z, p.w};
      const glm::vec4 c = i < mesh_ptr->colors.size() ? mesh_ptr->colors[i] : glm::vec4(1.0f);
      vertex.varyings[0] = {c.r, c.g, c.b, c.a};
      glm::vec2 uv = i < uv_ptr->size() ? (*uv_ptr)[i] : glm::vec2(0.0f);
      if (transform) uv = glm::vec2(uv_matrix * glm::vec3(uv, 1.0f));
      vertex.varyings[1] = {uv.x, uv.y, 0.0f, 1.0f};
    };
    draw.pixel_shader = shader_for(mesh.material);

    raster::PipelineState& state = draw.state;
    state.cull = material.double_sided ? raster::CullMode::kNone : raster::CullMode::kCw;
    state.front_counter_clockwise = true;
    state.depth_stencil.depth_test = true;
    state.depth_stencil.depth_func = raster::CompareFunc::kLess;
    state.depth_stencil.depth_write = material.alpha_mode != AlphaMode::kBlend;
    if (material.alpha_mode == AlphaMode::kMask) {
      state.alpha_test = {true, raster::CompareFunc::kGreaterEqual, material.alpha_cutoff};
    }
    if (material.alpha_mode == AlphaMode::kBlend) state.blend[0] = raster::AlphaBlend();

    out.triangles += mesh.indices.size() / 3;
    out.draws.push_back(std::move(draw));
    out.draw_meshes.push_back(m);
  }
  return out;
}

raster::TargetSetup UnlitTargets(uint32_t width_px, uint32_t height_px, formats::ColorFormat format,
                                 formats::MsaaSamples msaa) {
  raster::TargetSetup targets;
  targets.width_px = width_px;
  targets.height_px = height_px;
  targets.msaa = msaa;
  targets.colors.push_back({format, 0});
  targets.depth = formats::DepthFormat::kD24S8;
  return targets;
}

core::Expected<raster::PassOutput> RenderUnlit(raster::Renderer& renderer, const raster::TargetSetup& targets,
                                               const Scene& scene, const UnlitDraws& draws,
                                               const formats::Float4& clear_rgba) {
  const core::Status begin = renderer.BeginPass(targets);
  if (!begin) return begin.error();
  for (int t = 0; t < static_cast<int>(targets.colors.size()); ++t) {
    const core::Status cleared =
        renderer.ClearColor(t, formats::EncodePixel(targets.colors[static_cast<std::size_t>(t)].format,
                                                    clear_rgba, renderer.Options().unknowns));
    if (!cleared) return cleared.error();
  }
  if (targets.depth) {
    const core::Status cleared = renderer.ClearDepthStencil(kUnlitDepthClearBits);
    if (!cleared) return cleared.error();
  }
  for (std::size_t d = 0; d < draws.draws.size(); ++d) {
    const core::Status drawn = renderer.Draw(draws.draws[d]);
    if (!drawn) {
      (void)renderer.EndPass(false);
      const int m = draws.draw_meshes[d];
      const std::string name = m >= 0 && static_cast<std::size_t>(m) < scene.meshes.size()
                                   ? scene.meshes[static_cast<std::size_t>(m)].name
                                   : std::to_string(d);
      return core::MakeError("mesh '" + name + "': " + drawn.error().message);
    }
  }
  return renderer.EndPass();
}

}  // namespace xs::scenes
