#include "frame/frame.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <numeric>
#include <span>

#include <tbb/task_arena.h>

#include "bake/area_specular_tables.h"
#include "bake/envmap_prefilter.h"
#include "bake/prt_bake.h"
#include "bake/sun_visibility.h"
#include "core/terminal_progress.h"
#include "raster/surface_readout.h"
#include "scenes/material_mapping.h"
#include "scenes/unlit_draw.h"
#include "shaders_cpp/bloom_chain.h"
#include "shaders_cpp/gbuffer.h"
#include "shaders_cpp/hdr_output_shader.h"
#include "shaders_cpp/layered_material_shader.h"
#include "shaders_cpp/prt.h"
#include "shaders_cpp/sh_dominant_light.h"
#include "shaders_cpp/sh_projection.h"
#include "shaders_cpp/sky_background_shader.h"
#include "shaders_cpp/sky_map.h"
#include "xenos_formats/depth_stencil.h"
#include "xenos_formats/edram.h"
#include "xenos_formats/format_traits.h"

namespace xs::frame {

const char* BlendOutcomeName(BlendOutcome outcome) {
  switch (outcome) {
    case BlendOutcome::kNone:
      return "none";
    case BlendOutcome::kExact:
      return "exact";
    case BlendOutcome::kHost:
      return "host";
    case BlendOutcome::kEmulated:
      return "emulated";
    case BlendOutcome::kRefused:
      return "refused";
  }
  return "?";
}

namespace {

using Clock = std::chrono::steady_clock;

double SecondsSince(Clock::time_point start) {
  return std::chrono::duration<double>(Clock::now() - start).count();
}

// Area-specular quadrature for the frame's tables: 128 x 128 midpoints (the bake default is 512; 128 keeps
// PrepareScene near 0.2 s and moves table texels by ~1e-3 relative, far below the table's own
// interpolation error, bake/area_specular_tables.h).
constexpr bake::AreaSpecularQuadrature kFrameAreaQuadrature{128, 128};

// D24S8 cleared to depth 1.0 (far), stencil 0.
constexpr uint32_t kDepthClearBits = PackDepthStencil(0xFFFFFFu, 0u);

struct MeshPrepared {
  std::vector<float> prt_ratio, specular_occlusion, sun_visibility;
  MappedMaterial material;
  glm::vec3 bounds_center{0.0f};
  float bounds_radius = 0.0f;  // of the box's bounding sphere
};

// The screen rectangle a sphere can touch: the 8 corners of its bounding cube projected; the whole target
// when a corner lies at or behind the camera plane (w <= 0). Conservative, so a scissor by it drops no pixel
// the light lights.
raster::Scissor SphereScissor(const glm::mat4& clip, const glm::vec3& centre, float radius, uint32_t width_px,
                              uint32_t height_px) {
  raster::Scissor scissor;
  double x0 = 1e30, y0 = 1e30, x1 = -1e30, y1 = -1e30;
  for (int corner = 0; corner < 8; ++corner) {
    const glm::vec3 p = centre + radius * glm::vec3(corner & 1 ? 1.0f : -1.0f, corner & 2 ? 1.0f : -1.0f,
                                                    corner & 4 ? 1.0f : -1.0f);
    const glm::vec4 c = clip * glm::vec4(p, 1.0f);
    if (!(c.w > 1e-6f)) return scissor;  // disabled: the whole target
    const double x = (static_cast<double>(c.x) / c.w * 0.5 + 0.5) * width_px;
    const double y = (0.5 - static_cast<double>(c.y) / c.w * 0.5) * height_px;
    x0 = std::min(x0, x), x1 = std::max(x1, x), y0 = std::min(y0, y), y1 = std::max(y1, y);
  }
  scissor.enable = true;
  scissor.x0 = static_cast<int32_t>(std::clamp(std::floor(x0) - 1.0, 0.0, static_cast<double>(width_px)));
  scissor.y0 = static_cast<int32_t>(std::clamp(std::floor(y0) - 1.0, 0.0, static_cast<double>(height_px)));
  scissor.x1 = static_cast<int32_t>(std::clamp(std::ceil(x1) + 1.0, 0.0, static_cast<double>(width_px)));
  scissor.y1 = static_cast<int32_t>(std::clamp(std::ceil(y1) + 1.0, 0.0, static_cast<double>(height_px)));
  return scissor;
}

shaders::PunctualLight ToPunctual(const SceneLight& light) {
  shaders::PunctualLight p;
  p.kind = light.type == LightType::kDirectional ? shaders::PunctualLightKind::kDirectional
           : light.type == LightType::kSpot      ? shaders::PunctualLightKind::kSpot
                                                 : shaders::PunctualLightKind::kPoint;
  p.color = light.color;
  p.intensity = light.intensity;
  p.position = light.position;
  p.direction = light.direction;
  p.range_m = light.range_m;
  p.inner_cone_rad = light.inner_cone_rad;
  p.outer_cone_rad = light.outer_cone_rad;
  return p;
}

}  // namespace

struct PreparedScene {
  Scene scene;
  shaders::SkyMapParams sky;  // without the sun's disk (the sun is a light when sun_light is set)
  std::optional<shaders::SunDisk> sun_disk;
  glm::dvec3 sun_direction{0.0, 1.0, 0.0};
  shaders::ShRgb9f sh{};
  glm::vec3 dominant_light{0.0f, 0.0f, 1.0f};
  shaders::AreaSpecularTables tables;
  raster::Texture environment;
  std::vector<shaders::PunctualLight> static_lights;   // the sun
  std::vector<shaders::PunctualLight> dynamic_lights;  // the scene's punctual lights
  std::vector<MeshPrepared> meshes;
  std::vector<std::string> warnings;  // material mapping
  double seconds = 0.0;
};

double PrepareSeconds(const PreparedScene& prepared) { return prepared.seconds; }
const std::vector<std::string>& PrepareWarnings(const PreparedScene& prepared) { return prepared.warnings; }

namespace {
Expected<std::shared_ptr<const PreparedScene>> PrepareSceneOnArena(const Scene& scene,
                                                                   const PrepareOptions& options);
}  // namespace

Expected<std::shared_ptr<const PreparedScene>> PrepareScene(const Scene& scene,
                                                            const PrepareOptions& options) {
  if (options.threads < 0) return PrepareSceneOnArena(scene, options);
  // Every bake runs its TBB loops inside this arena, so `threads` bounds them (the results do not depend on
  // it: every bake is deterministic per vertex and texel).
  tbb::task_arena arena(std::max(1, options.threads));
  Expected<std::shared_ptr<const PreparedScene>> result = MakeError("not run");
  arena.execute([&] { result = PrepareSceneOnArena(scene, options); });
  return result;
}

namespace {
Expected<std::shared_ptr<const PreparedScene>> PrepareSceneOnArena(const Scene& scene,
                                                                   const PrepareOptions& options) {
  const Clock::time_point start = Clock::now();
  TerminalProgress progress("xenoscope prepare");
  if (!options.progress) progress.Done();
  auto stage = [&](const std::string& text) {
    if (options.progress) progress.Stage(text);
  };
  auto prepared = std::make_shared<PreparedScene>();
  prepared->scene = scene;
  const SceneEnvironment& env = scene.environment;
  const double sun_length = glm::length(env.sun_direction);
  if (!(sun_length > 0.0) || !std::isfinite(sun_length))
    return MakeError("scene '" + scene.source + "': the sun direction is zero or not finite");
  prepared->sun_direction = env.sun_direction / sun_length;
  if (env.kind == EnvironmentKind::kPreetham && (env.turbidity < 1.0 || env.turbidity > 30.0))
    return MakeError("scene '" + scene.source + "': turbidity outside [1, 30]");

  // The sky and its SH probe. kUniform is rendered as a constant cube (ground included).
  stage("sky probe");
  prepared->sky.sun_direction = prepared->sun_direction;
  prepared->sky.turbidity = env.turbidity;
  prepared->sky.scene_radiance_per_kcd_m2 = shaders::kSceneRadiancePerKcdM2 * env.radiance_scale;
  prepared->sky.ground_rgb_kcd_m2 = glm::dvec3(env.ground_radiance) / shaders::kSceneRadiancePerKcdM2;
  if (env.sun_disk) prepared->sun_disk = shaders::SunDisk{};
  auto render_cube = [&](uint32_t face_px) {
    shaders::SkyCubeRgb32f cube;
    if (env.kind == EnvironmentKind::kUniform) {
      cube.face_size_px = face_px;
      cube.rgb.resize(static_cast<size_t>(6) * face_px * face_px * 3);
      for (size_t i = 0; i < cube.rgb.size(); ++i)
        cube.rgb[i] = env.uniform_radiance[static_cast<int>(i % 3)] * env.radiance_scale;
      return cube;
    }
    cube = shaders::RenderSkyCube(prepared->sky, face_px);
    if (prepared->sun_disk && !env.sun_light)
      shaders::AddSunDiskCube(cube, prepared->sun_direction, *prepared->sun_disk,
                              prepared->sky.scene_radiance_per_kcd_m2);
    return cube;
  };
  shaders::ShRgb9 sh{};
  {
    const shaders::SkyCubeRgb32f probe = render_cube(std::max(1u, options.sky_sh_face_px));
    sh = shaders::ProjectCubeToSh(static_cast<int>(probe.face_size_px), probe.rgb);
    for (size_t i = 0; i < 9; ++i) prepared->sh[i] = glm::vec3(sh[i]);
    prepared->dominant_light = glm::vec3(shaders::DominantLightDirection(sh));
  }
  stage("environment map");
  {
    const shaders::SkyCubeRgb32f source = render_cube(std::max(4u, options.envmap_face_px));
    // Prefiltered, then divided by its own low-frequency (SH) version (cubemap_divide): the material
    // multiplies the cube by the SH area-specular level, so the cube must carry the shape only (§4.4).
    const bake::EnvmapMipChain chain =
        bake::DivideEnvmapBySh(bake::PrefilterEnvmap(source, bake::EnvmapPrefilterMethod::kHaloBinomial), sh);
    prepared->environment = bake::EnvmapChainToTextureF32(chain);
  }
  stage("area-specular tables");
  prepared->tables = bake::BakeAreaSpecularTables(
      options.talk_area_tables ? bake::kAreaSpecularTalkResolution : bake::kAreaSpecularDefaultResolution,
      kFrameAreaQuadrature);

  // Lights.
  if (env.kind == EnvironmentKind::kPreetham && env.sun_light && prepared->sun_direction.y > 0.0) {
    const shaders::SunDisk disk = prepared->sun_disk.value_or(shaders::SunDisk{});
    shaders::PunctualLight sun;
    sun.kind = shaders::PunctualLightKind::kDirectional;
    sun.direction = glm::vec3(-prepared->sun_direction);
    sun.color = glm::vec3(disk.rgb_tint);
    sun.intensity = static_cast<float>(disk.luminance_kcd_m2 * prepared->sky.scene_radiance_per_kcd_m2 *
                                       shaders::SunDiskSolidAngleSr(disk.angular_radius_rad));
    prepared->static_lights.push_back(sun);
  }
  for (const SceneLight& light : scene.lights) prepared->dynamic_lights.push_back(ToPunctual(light));

  // Per-mesh data: materials, PRT (shadowed by every non-blended mesh), sun visibility.
  stage("materials");
  prepared->meshes.resize(scene.meshes.size());
  std::vector<MappedMaterial> materials = MapSceneMaterials(scene);
  for (const MappedMaterial& material : materials)
    for (const std::string& warning : material.warnings) prepared->warnings.push_back(warning);
  for (size_t m = 0; m < scene.meshes.size(); ++m) {
    const MeshInstance& mesh = scene.meshes[m];
    if (mesh.material < 0 || static_cast<size_t>(mesh.material) >= materials.size())
      return MakeError("scene '" + scene.source + "': mesh '" + mesh.name + "' has no valid material");
    prepared->meshes[m].material = materials[static_cast<size_t>(mesh.material)];
    glm::vec3 lo(INFINITY), hi(-INFINITY);
    for (const glm::vec3& p : mesh.positions) {
      lo = glm::min(lo, p);
      hi = glm::max(hi, p);
    }
    prepared->meshes[m].bounds_center = mesh.positions.empty() ? glm::vec3(0.0f) : (lo + hi) * 0.5f;
    prepared->meshes[m].bounds_radius = mesh.positions.empty() ? 0.0f : glm::length(hi - lo) * 0.5f;
  }
  std::vector<bake::PrtMeshView> views;
  std::vector<size_t> occluder_of;  // scene mesh -> index in views, or SIZE_MAX
  for (size_t m = 0; m < scene.meshes.size(); ++m) {
    const bool blended =
        scene.materials[static_cast<size_t>(scene.meshes[m].material)].alpha_mode == AlphaMode::kBlend;
    occluder_of.push_back(blended ? SIZE_MAX : views.size());
    if (!blended) views.push_back(bake::MakePrtMeshView(scene.meshes[m]));
  }
  if (!prepared->static_lights.empty() && options.sun_strata > 0) {
    // One Embree scene for every mesh; blended meshes (glass) receive but cast no shadow.
    stage("sun visibility");
    std::vector<uint8_t> casts_shadow;
    for (size_t m = 0; m < scene.meshes.size(); ++m)
      casts_shadow.push_back(occluder_of[m] != SIZE_MAX ? 1 : 0);
    bake::SunVisibilityOptions sun_options;
    sun_options.strata = options.sun_strata;
    Expected<std::vector<std::vector<float>>> sun =
        bake::BakeSceneSunVisibility(scene, prepared->sun_direction, sun_options, casts_shadow);
    if (!sun) return MakeError("scene '" + scene.source + "': " + sun.error().message);
    for (size_t m = 0; m < scene.meshes.size(); ++m)
      prepared->meshes[m].sun_visibility = std::move((*sun)[m]);
  }
  const std::array<float, 9> mono = shaders::PrtMonochromeLighting(prepared->sh);
  shaders::ShCoefficients9T<float> mono_lighting{};
  for (size_t i = 0; i < 9; ++i) mono_lighting[i] = mono[i];
  for (size_t m = 0; m < scene.meshes.size(); ++m) {
    stage("PRT " + std::to_string(m + 1) + "/" + std::to_string(scene.meshes.size()));
    const MeshInstance& mesh = scene.meshes[m];
    MeshPrepared& out = prepared->meshes[m];
    const size_t n = mesh.positions.size();
    out.prt_ratio.assign(n, 1.0f);
    out.specular_occlusion.assign(n, 1.0f);
    if (out.sun_visibility.size() != n) out.sun_visibility.assign(n, 1.0f);
    if (n == 0 || options.prt_strata == 0) continue;
    std::vector<bake::PrtMeshView> occluders;
    for (size_t k = 0; k < views.size(); ++k)
      if (occluder_of[m] != k) occluders.push_back(views[k]);
    bake::PrtBakeOptions prt_options;
    prt_options.strata = options.prt_strata;
    const bake::PrtMeshView receiver = bake::MakePrtMeshView(mesh);
    Expected<bake::PrtBakeResult> prt = bake::BakePrtTransfer(receiver, occluders, prt_options);
    if (!prt) return MakeError("scene '" + scene.source + "': " + prt.error().message);
    for (size_t v = 0; v < n; ++v) {
      shaders::PrtQuadraticf t{};
      for (size_t i = 0; i < 9; ++i) t.t[i] = static_cast<float>(prt->transfer[v].t[i]);
      const glm::vec3 normal = mesh.normals.empty() ? glm::vec3(0.0f, 1.0f, 0.0f) : mesh.normals[v];
      if (!(glm::dot(normal, normal) > 0.0f)) continue;
      const shaders::PrtVertexOutputf o =
          shaders::PrtVertex(t, mono_lighting, glm::normalize(normal), prepared->dominant_light);
      out.prt_ratio[v] = std::isfinite(o.ratio) ? std::clamp(o.ratio, 0.0f, 1.0f) : 1.0f;
      out.specular_occlusion[v] =
          std::isfinite(o.specular_occlusion) ? std::clamp(o.specular_occlusion, 0.0f, 1.0f) : 1.0f;
    }
  }
  progress.Done();
  prepared->seconds = SecondsSince(start);
  return std::shared_ptr<const PreparedScene>(std::move(prepared));
}
}  // namespace

namespace {

// The lit part of one frame at one size: targets and the reconstructed exposed image.
struct LitFrame {
  std::vector<raster::SurfaceImage> targets;
  std::vector<std::string> target_names;
  ImageRgba32f exposed;
  std::vector<PassStats> passes;
  BlendOutcome blending = BlendOutcome::kNone;
  uint64_t blended_draws = 0;
  uint32_t bytes_per_pixel = 0, edram_tiles = 0, predicated_passes = 1;
};

struct LitSettings {
  HdrScheme scheme;
  uint32_t width_px = 0, height_px = 0;
  MsaaSamples msaa = MsaaSamples::k1x;
  int threads = 0;
  float exposure = 1.0f;
  FloatBlend float_blend = FloatBlend::kEmulate;
  XenosUnknowns unknowns;
  bool light_culling = true;
};

std::vector<ColorFormat> SchemeTargetFormats(const HdrScheme& scheme) {
  if (scheme.kind == HdrSchemeKind::kFp32) return {ColorFormat::k_32_32_FLOAT, ColorFormat::k_32_32_FLOAT};
  std::vector<ColorFormat> formats;
  for (int t = 0; t < scheme.TargetCount(); ++t) formats.push_back(*scheme.Target(t).format);
  return formats;
}

raster::PipelineState MaterialState(const SceneMaterial& material) {
  raster::PipelineState state;
  state.front_counter_clockwise = true;  // glTF
  state.cull = material.double_sided ? raster::CullMode::kNone : raster::CullMode::kCw;
  return state;
}

// Everything a pass's draws refer to; it must outlive EndPass.
struct DrawStore {
  std::vector<std::unique_ptr<raster::PixelShader>> shaders;
  template <typename T>
  T* Add(std::unique_ptr<T> shader) {
    T* raw = shader.get();
    shaders.push_back(std::move(shader));
    return raw;
  }
};

enum class VisibilityVarying { kSun, kOne };

raster::VertexStage MeshVertexStage(const MeshInstance& mesh, const MeshPrepared& prepared,
                                    const glm::mat4& clip, VisibilityVarying visibility) {
  return [&mesh, &prepared, clip, visibility](uint32_t i, raster::VertexOutput& out) {
    const glm::vec3 p = mesh.positions[i];
    const glm::vec4 c = clip * glm::vec4(p, 1.0f);
    out.position = {c.x, c.y, c.z, c.w};
    const glm::vec3 n = mesh.normals.empty() ? glm::vec3(0.0f, 1.0f, 0.0f) : mesh.normals[i];
    const glm::vec2 uv0 = mesh.texcoords0.empty() ? glm::vec2(0.0f) : mesh.texcoords0[i];
    const glm::vec2 uv1 = mesh.texcoords1.empty() ? glm::vec2(0.0f) : mesh.texcoords1[i];
    const glm::vec4 t = mesh.tangents.empty() ? glm::vec4(0.0f) : mesh.tangents[i];
    out.varyings[shaders::kLayeredMaterialPositionVarying] = {p.x, p.y, p.z, 1.0f};
    out.varyings[shaders::kLayeredMaterialNormalVarying] = {n.x, n.y, n.z, 0.0f};
    out.varyings[shaders::kLayeredMaterialUvVarying] = {uv0.x, uv0.y, uv1.x, uv1.y};
    out.varyings[shaders::kLayeredMaterialPrtVarying] = {
        prepared.prt_ratio[i], prepared.specular_occlusion[i],
        visibility == VisibilityVarying::kSun ? prepared.sun_visibility[i] : 1.0f, 0.0f};
    out.varyings[shaders::kLayeredMaterialTangentVarying] = {t.x, t.y, t.z, t.w};
  };
}

raster::DrawCall MeshDraw(const MeshInstance& mesh, raster::VertexStage stage,
                          const raster::PixelShader* shader, const raster::PipelineState& state) {
  raster::DrawCall draw;
  draw.topology = raster::Topology::kTriangleList;
  draw.vertex_count = static_cast<uint32_t>(mesh.positions.size());
  draw.indices32 = mesh.indices;
  draw.vertex_stage = std::move(stage);
  draw.varying_count = shaders::kLayeredMaterialVaryingCount;
  draw.pixel_shader = shader;
  draw.state = state;
  return draw;
}

bool IsBlended(const Scene& scene, const MeshInstance& mesh) {
  return scene.materials[static_cast<size_t>(mesh.material)].alpha_mode == AlphaMode::kBlend;
}

// One line of --stats. `targets`, when given, supplies the target set's EDRAM tiles and predicated-tiling
// bands, and (with `count_triangles`) its triangle count.
PassStats MakePass(const std::string& name, double seconds, uint64_t draws,
                   const raster::PassOutput* targets = nullptr, bool count_triangles = true) {
  PassStats p;
  p.name = name;
  p.seconds = seconds;
  p.draws = draws;
  if (targets != nullptr) {
    if (count_triangles) p.triangles = targets->stats.triangles_in;
    p.edram_tiles = targets->stats.edram_tiles;
    p.predicated_passes = targets->stats.passes;
  }
  return p;
}

double Between(Clock::time_point a, Clock::time_point b) {
  return std::chrono::duration<double>(b - a).count();
}

Expected<LitFrame> RenderLit(const PreparedScene& prepared, const LitSettings& settings) {
  const Scene& scene = prepared.scene;
  LitFrame lit;
  const float aspect = static_cast<float>(settings.width_px) / static_cast<float>(settings.height_px);
  Expected<glm::mat4> clip_or = ClipFromWorld(scene.camera, aspect);
  if (!clip_or) return MakeError("scene '" + scene.source + "': " + clip_or.error().message);
  const glm::mat4 clip = *clip_or;
  const glm::vec3 eye = scene.camera.position;

  raster::RendererOptions renderer_options;
  renderer_options.threads = settings.threads;
  renderer_options.unknowns = settings.unknowns;

  // --- albedo+normal -------------------------------------------------------------------------------------
  Clock::time_point start = Clock::now();
  raster::PassOutput gbuffer;
  {
    raster::Renderer renderer(renderer_options);
    raster::TargetSetup setup;
    setup.width_px = settings.width_px;
    setup.height_px = settings.height_px;
    setup.msaa = settings.msaa;
    setup.colors = {{ColorFormat::k_8_8_8_8, 0}, {ColorFormat::k_2_10_10_10, 0}};
    setup.depth = DepthFormat::kD24S8;
    if (Expected<bool> ok = renderer.BeginPass(setup); !ok) return MakeError(ok.error().message);
    if (Expected<bool> ok = renderer.ClearColor(0, {0u, 0u}); !ok) return MakeError(ok.error().message);
    if (Expected<bool> ok = renderer.ClearColor(1, {0u, 0u}); !ok) return MakeError(ok.error().message);
    if (Expected<bool> ok = renderer.ClearDepthStencil(kDepthClearBits); !ok)
      return MakeError(ok.error().message);
    DrawStore store;
    uint64_t draws = 0;
    for (size_t m = 0; m < scene.meshes.size(); ++m) {
      const MeshInstance& mesh = scene.meshes[m];
      if (IsBlended(scene, mesh) || mesh.indices.empty()) continue;
      const SceneMaterial& material = scene.materials[static_cast<size_t>(mesh.material)];
      auto shader = std::make_unique<shaders::AlbedoNormalShader>();
      shader->params = prepared.meshes[m].material.params;
      shader->alpha = prepared.meshes[m].material.alpha;
      shader->two_sided = prepared.meshes[m].material.double_sided;
      raster::PipelineState state = MaterialState(material);
      state.depth_stencil.depth_test = true;
      state.depth_stencil.depth_write = true;
      state.depth_stencil.depth_func = raster::CompareFunc::kLess;
      if (material.alpha_mode == AlphaMode::kMask) {
        state.alpha_test = {true, raster::CompareFunc::kGreaterEqual, material.alpha_cutoff};
      }
      const raster::PixelShader* s = store.Add(std::move(shader));
      if (Expected<bool> ok = renderer.Draw(MeshDraw(
              mesh, MeshVertexStage(mesh, prepared.meshes[m], clip, VisibilityVarying::kSun), s, state));
          !ok)
        return MakeError("mesh '" + mesh.name + "': " + ok.error().message);
      ++draws;
    }
    gbuffer = renderer.EndPass();
    lit.passes.push_back(MakePass("albedo+normal", SecondsSince(start), draws, &gbuffer));
  }
  const ImageRgba32f gbuffer_albedo = raster::DecodeSamplesAveraged(gbuffer.colors[0]);
  const ImageRgba32f gbuffer_normal = raster::DecodeSamplesAveraged(gbuffer.colors[1]);

  // --- static lighting, dynamic lights, transparents: one target set ------------------------------------
  const HdrScheme& scheme = settings.scheme;
  const std::vector<ColorFormat> formats = SchemeTargetFormats(scheme);
  const bool fp32 = scheme.kind == HdrSchemeKind::kFp32;
  bool can_blend = true;
  for (ColorFormat f : formats) can_blend = can_blend && Traits(f).Blendable();
  renderer_options.float_blend = raster::FloatBlendPolicy::kRefuse;
  if (fp32 || (!can_blend && settings.float_blend == FloatBlend::kEmulate))
    renderer_options.float_blend = raster::FloatBlendPolicy::kHost;
  const bool drop_blended = !fp32 && !can_blend && settings.float_blend == FloatBlend::kRefuse;

  raster::Renderer renderer(renderer_options);
  raster::TargetSetup setup;
  setup.width_px = settings.width_px;
  setup.height_px = settings.height_px;
  setup.msaa = settings.msaa;
  for (ColorFormat f : formats) setup.colors.push_back({f, 0});
  setup.depth = DepthFormat::kD24S8;
  if (Expected<bool> ok = renderer.BeginPass(setup); !ok) return MakeError(ok.error().message);
  if (Expected<bool> ok = renderer.RestoreDepthStencil(*gbuffer.depth); !ok)
    return MakeError(ok.error().message);
  for (size_t t = 0; t < formats.size(); ++t)
    if (Expected<bool> ok = renderer.ClearColor(static_cast<int>(t), {0u, 0u}); !ok)
      return MakeError(ok.error().message);
  DrawStore store;
  start = Clock::now();
  uint64_t static_draws = 0, light_draws = 0, transparent_draws = 0;
  const int targets = static_cast<int>(formats.size());

  shaders::MaterialLighting static_lighting;
  static_lighting.sh = prepared.sh;
  static_lighting.area_tables = &prepared.tables;
  static_lighting.environment = &prepared.environment;
  static_lighting.lights = prepared.static_lights;
  auto lighting_shader = [&](size_t m, const shaders::MaterialLighting& lighting, bool use_gbuffer,
                             bool self_illum) {
    auto shader = std::make_unique<shaders::LayeredMaterialShader>();
    shader->params = prepared.meshes[m].material.params;
    shader->params.exposure = settings.exposure;
    shader->params.area_specular.dominant_light = prepared.dominant_light;
    if (!self_illum) shader->params.self_illum_intensity = 0.0f;
    shader->lighting = lighting;
    shader->eye = eye;
    shader->alpha = prepared.meshes[m].material.alpha;
    shader->two_sided = prepared.meshes[m].material.double_sided;
    if (use_gbuffer) shader->gbuffer = {&gbuffer_albedo, &gbuffer_normal};
    const raster::PixelShader* inner = store.Add(std::move(shader));
    return store.Add(std::make_unique<shaders::HdrSplitShader>(inner, scheme));
  };
  for (size_t m = 0; m < scene.meshes.size(); ++m) {
    const MeshInstance& mesh = scene.meshes[m];
    if (IsBlended(scene, mesh) || mesh.indices.empty()) continue;
    raster::PipelineState state = MaterialState(scene.materials[static_cast<size_t>(mesh.material)]);
    state.depth_stencil.depth_test = true;
    state.depth_stencil.depth_write = false;
    state.depth_stencil.depth_func = raster::CompareFunc::kEqual;
    const raster::PixelShader* s = lighting_shader(m, static_lighting, true, true);
    if (Expected<bool> ok = renderer.Draw(MeshDraw(
            mesh, MeshVertexStage(mesh, prepared.meshes[m], clip, VisibilityVarying::kSun), s, state));
        !ok)
      return MakeError("mesh '" + mesh.name + "': " + ok.error().message);
    ++static_draws;
  }
  // The background: one triangle covering the screen at the far plane (clip z = w), where depth is still
  // clear: the sky model, or the uniform environment's constant radiance.
  const SceneEnvironment& env = scene.environment;
  if (env.background_visible) {
    const raster::PixelShader* background = nullptr;
    if (env.kind == EnvironmentKind::kPreetham) {
      const glm::dmat4 world_from_clip = glm::inverse(glm::dmat4(clip));
      auto sky = std::make_unique<shaders::SkyBackgroundShader>(prepared.sky, world_from_clip,
                                                                settings.width_px, settings.height_px);
      sky->sun_disk = prepared.sun_disk;
      sky->sun_direction = prepared.sun_direction;
      sky->exposure = settings.exposure;
      sky->orthographic = scene.camera.projection == CameraProjection::kOrthographic;
      sky->pixel_center_offset_px = 0.5;  // the frame's renderers use the default D3D9 pixel centres
      sky->forward = glm::dvec3(scene.camera.forward);
      background = store.Add(std::move(sky));
    } else {
      const glm::vec3 c = env.uniform_radiance * env.radiance_scale * settings.exposure;
      background =
          store.Add(std::make_unique<raster::ConstantColorShader>(raster::Vec4{c.r, c.g, c.b, 1.0f}));
    }
    raster::DrawCall draw;
    draw.vertex_count = 3;
    draw.vertex_stage = [](uint32_t i, raster::VertexOutput& out) {
      const float x = i == 1 ? 3.0f : -1.0f, y = i == 2 ? 3.0f : -1.0f;
      out.position = {x, y, 1.0f, 1.0f};
    };
    draw.pixel_shader = store.Add(std::make_unique<shaders::HdrSplitShader>(background, scheme));
    draw.state.depth_stencil.depth_test = true;
    draw.state.depth_stencil.depth_write = false;
    draw.state.depth_stencil.depth_func = raster::CompareFunc::kLessEqual;
    if (Expected<bool> ok = renderer.Draw(draw); !ok) return MakeError("background: " + ok.error().message);
    ++static_draws;
  }
  const Clock::time_point static_end = Clock::now();

  // Dynamic lights: additive, depth EQUAL. A light with a range (KHR_lights_punctual) lights only the meshes
  // whose bounding sphere meets its range sphere, inside the screen rectangle of that sphere (scissor); the
  // range window makes its contribution reach 0 there, so nothing is cut off. Lights without a range light
  // every mesh on the whole screen.
  raster::PipelineState additive;
  // Colour only: the lights add no coverage (alpha keeps the opaque pass's value; for fp32, target 1's second
  // channel is alpha).
  for (int t = 0; t < targets; ++t) {
    additive.blend[static_cast<size_t>(t)] = raster::AdditiveBlend();
    additive.blend[static_cast<size_t>(t)].write_mask = fp32 && t == 1 ? 0x1 : 0x7;
  }
  for (const shaders::PunctualLight& light : prepared.dynamic_lights) {
    const bool bounded = settings.light_culling && light.range_m > 0.0f &&
                         light.kind != shaders::PunctualLightKind::kDirectional;
    const raster::Scissor scissor =
        bounded ? SphereScissor(clip, light.position, light.range_m, settings.width_px, settings.height_px)
                : raster::Scissor{};
    if (scissor.enable && (scissor.x0 >= scissor.x1 || scissor.y0 >= scissor.y1)) continue;
    shaders::MaterialLighting lighting;
    lighting.lights = {light};
    lighting.attenuation = shaders::DistanceAttenuation::kInverseSquareRangeWindow;
    for (size_t m = 0; m < scene.meshes.size(); ++m) {
      const MeshInstance& mesh = scene.meshes[m];
      if (IsBlended(scene, mesh) || mesh.indices.empty()) continue;
      if (bounded && glm::length(prepared.meshes[m].bounds_center - light.position) >=
                         light.range_m + prepared.meshes[m].bounds_radius)
        continue;
      ++light_draws;
      if (drop_blended) continue;
      raster::PipelineState state = MaterialState(scene.materials[static_cast<size_t>(mesh.material)]);
      state.blend = additive.blend;
      state.scissor = scissor;
      state.depth_stencil.depth_test = true;
      state.depth_stencil.depth_write = false;
      state.depth_stencil.depth_func = raster::CompareFunc::kEqual;
      const raster::PixelShader* s = lighting_shader(m, lighting, true, false);
      if (Expected<bool> ok = renderer.Draw(MeshDraw(
              mesh, MeshVertexStage(mesh, prepared.meshes[m], clip, VisibilityVarying::kOne), s, state));
          !ok)
        return MakeError("mesh '" + mesh.name + "': " + ok.error().message);
    }
  }
  const Clock::time_point lights_end = Clock::now();

  // Transparents: back to front by the view depth of each mesh's bounding-box centre (stable for ties).
  std::vector<size_t> order;
  for (size_t m = 0; m < scene.meshes.size(); ++m)
    if (IsBlended(scene, scene.meshes[m]) && !scene.meshes[m].indices.empty()) order.push_back(m);
  const glm::vec3 forward = scene.camera.forward;
  std::stable_sort(order.begin(), order.end(), [&](size_t a, size_t b) {
    return glm::dot(prepared.meshes[a].bounds_center - eye, forward) >
           glm::dot(prepared.meshes[b].bounds_center - eye, forward);
  });
  shaders::MaterialLighting full_lighting = static_lighting;
  full_lighting.attenuation = shaders::DistanceAttenuation::kInverseSquareRangeWindow;
  full_lighting.lights.insert(full_lighting.lights.end(), prepared.dynamic_lights.begin(),
                              prepared.dynamic_lights.end());
  for (size_t m : order) {
    if (drop_blended) {
      ++transparent_draws;
      continue;
    }
    const MeshInstance& mesh = scene.meshes[m];
    raster::PipelineState state = MaterialState(scene.materials[static_cast<size_t>(mesh.material)]);
    for (int t = 0; t < targets; ++t) state.blend[static_cast<size_t>(t)] = raster::AlphaBlend();
    state.depth_stencil.depth_test = true;
    state.depth_stencil.depth_write = false;
    state.depth_stencil.depth_func = raster::CompareFunc::kLess;
    const raster::PixelShader* s = lighting_shader(m, full_lighting, false, true);
    if (Expected<bool> ok = renderer.Draw(MeshDraw(
            mesh, MeshVertexStage(mesh, prepared.meshes[m], clip, VisibilityVarying::kSun), s, state));
        !ok)
      return MakeError("mesh '" + mesh.name + "': " + ok.error().message);
    ++transparent_draws;
  }
  const Clock::time_point record_end = Clock::now();
  raster::PassOutput output = renderer.EndPass();
  const double execute_s = SecondsSince(record_end);
  // Recording (vertex stage, setup, binning) is timed per pass; the tiles execute once for the whole target
  // set, which is its own line.
  const uint64_t drawn_lights = drop_blended ? 0 : light_draws;
  const uint64_t drawn_transparents = drop_blended ? 0 : transparent_draws;
  lit.passes.push_back(
      MakePass("static lighting (record)", Between(start, static_end), static_draws, &output, false));
  lit.passes.push_back(
      MakePass("dynamic lights (record)", Between(static_end, lights_end), drawn_lights, &output, false));
  lit.passes.push_back(
      MakePass("transparents (record)", Between(lights_end, record_end), drawn_transparents, &output, false));
  lit.passes.push_back(MakePass("lighting execute (tiles)", execute_s,
                                static_draws + drawn_lights + drawn_transparents, &output));
  lit.blended_draws = light_draws + transparent_draws;
  if (lit.blended_draws == 0) {
    lit.blending = BlendOutcome::kNone;
  } else if (fp32) {
    lit.blending = BlendOutcome::kHost;
  } else if (can_blend) {
    lit.blending = BlendOutcome::kExact;
  } else {
    lit.blending = drop_blended ? BlendOutcome::kRefused : BlendOutcome::kEmulated;
  }
  lit.edram_tiles = output.stats.edram_tiles;
  lit.predicated_passes = output.stats.passes;
  for (ColorFormat f : formats) lit.bytes_per_pixel += Traits(f).bits_per_pixel / 8;

  // --- resolve --------------------------------------------------------------------------------------------
  start = Clock::now();
  std::vector<ImageRgba32f> decoded;
  for (size_t t = 0; t < output.colors.size(); ++t) {
    decoded.push_back(raster::DecodeSamplesAveraged(output.colors[t]));
    lit.target_names.push_back("rt" + std::to_string(t) + " " + std::string(ColorFormatName(formats[t])));
  }
  const int w = static_cast<int>(settings.width_px), h = static_cast<int>(settings.height_px);
  lit.exposed.width = w;
  lit.exposed.height = h;
  lit.exposed.pixels.assign(static_cast<size_t>(w) * static_cast<size_t>(h) * 4, 1.0f);
  for (size_t i = 0; i < static_cast<size_t>(w) * static_cast<size_t>(h); ++i) {
    Float3 rgb;
    if (fp32) {
      rgb = {decoded[0].pixels[i * 4], decoded[0].pixels[i * 4 + 1], decoded[1].pixels[i * 4]};
    } else {
      TargetValues values{};
      for (size_t t = 0; t < decoded.size(); ++t)
        for (size_t c = 0; c < 4; ++c) values[t][c] = decoded[t].pixels[i * 4 + c];
      rgb = ReconstructRadiance(scheme, values);
    }
    for (size_t c = 0; c < 3; ++c) lit.exposed.pixels[i * 4 + c] = rgb[c];
  }
  lit.targets = std::move(output.colors);
  lit.passes.push_back(MakePass("resolve", SecondsSince(start), 0));
  return lit;
}

shaders::RgbImage ToRgb(const ImageRgba32f& image) {
  shaders::RgbImage out;
  out.width = image.width;
  out.height = image.height;
  out.rgb.resize(static_cast<size_t>(image.width) * static_cast<size_t>(image.height));
  for (size_t i = 0; i < out.rgb.size(); ++i)
    out.rgb[i] = glm::vec3(image.pixels[i * 4], image.pixels[i * 4 + 1], image.pixels[i * 4 + 2]);
  return out;
}

}  // namespace

Expected<FrameResult> RenderFrame(const PreparedScene& prepared, const FrameOptions& options) {
  const Clock::time_point frame_start = Clock::now();
  if (options.width_px == 0 || options.height_px == 0 || options.width_px > raster::kMaxTargetSizePx ||
      options.height_px > raster::kMaxTargetSizePx)
    return MakeError("frame size " + std::to_string(options.width_px) + "x" +
                     std::to_string(options.height_px) + " is outside 1..8192");
  const uint64_t pixel_samples =
      static_cast<uint64_t>(options.width_px) * options.height_px * SampleCount(options.msaa);
  if (pixel_samples > kMaxFramePixelSamples)
    return MakeError("frame " + std::to_string(options.width_px) + "x" + std::to_string(options.height_px) +
                     " at " + std::string(MsaaName(options.msaa)) + " MSAA is " +
                     std::to_string(pixel_samples) + " pixel samples, more than the frame's limit of " +
                     std::to_string(kMaxFramePixelSamples));
  TerminalProgress progress("xenoscope frame " + options.scheme.Name());
  auto stage = [&](const std::string& text) {
    if (options.progress) progress.Stage(text);
  };
  FrameResult result;
  LitSettings settings;
  settings.scheme = options.scheme;
  settings.width_px = options.width_px;
  settings.height_px = options.height_px;
  settings.msaa = options.msaa;
  settings.threads = options.threads;
  settings.float_blend = options.float_blend;
  settings.unknowns = options.unknowns;
  settings.light_culling = options.light_culling;

  float exposure_stops = 0.0f;
  if (options.exposure_stops) {
    exposure_stops = *options.exposure_stops;
  } else {
    stage("meter");
    const Clock::time_point start = Clock::now();
    LitSettings meter = settings;
    meter.scheme = HdrScheme{HdrSchemeKind::kFp32, {}};
    meter.width_px = std::max(1u, options.width_px / 8);
    meter.height_px = std::max(1u, options.height_px / 8);
    meter.msaa = MsaaSamples::k1x;
    meter.exposure = 1.0f;
    Expected<LitFrame> metered = RenderLit(prepared, meter);
    if (!metered) return MakeError(metered.error().message);
    const shaders::RgbImage rgb = ToRgb(metered->exposed);
    const shaders::MeterResult reading =
        shaders::MeterImageStops(rgb.rgb, rgb.width, rgb.height, options.meter);
    result.stats.meter_stops = reading.stops;
    exposure_stops = shaders::TargetExposureStops(reading.stops, options.auto_exposure);
    result.stats.passes.push_back(MakePass("meter", SecondsSince(start), 0));
  }
  if (!std::isfinite(exposure_stops)) return MakeError("exposure is not finite");
  settings.exposure = shaders::ExposureScale(exposure_stops);
  result.stats.exposure_stops = exposure_stops;

  stage("passes");
  Expected<LitFrame> lit = RenderLit(prepared, settings);
  if (!lit) return MakeError(lit.error().message);
  for (const PassStats& p : lit->passes) result.stats.passes.push_back(p);

  // --- postprocess
  // ------------------------------------------------------------------------------------------
  stage("postprocess");
  const Clock::time_point post_start = Clock::now();
  const shaders::RgbImage hdr = ToRgb(lit->exposed);
  shaders::RgbImage bloom;
  if (options.bloom) {
    shaders::BloomChainParams bloom_params;
    bloom_params.curve = options.bloom_curve;
    bloom_params.strength = options.bloom_strength;
    bloom = shaders::BloomChain(hdr, bloom_params);
  }
  const int w = hdr.width, h = hdr.height;
  result.display.width = w;
  result.display.height = h;
  result.display.pixels.assign(static_cast<size_t>(w) * static_cast<size_t>(h) * 4, 255);
  result.radiance = lit->exposed;
  const float inverse_exposure = 1.0f / settings.exposure;  // a power of two when the stops are integers
  for (size_t i = 0; i < hdr.rgb.size(); ++i) {
    glm::vec3 c = hdr.rgb[i];
    if (options.bloom) c = shaders::CombineBloom(c, glm::vec4(bloom.rgb[i], 1.0f));
    const glm::vec3 display = shaders::ApplyCompositeColor(c, options.composite);
    for (int k = 0; k < 3; ++k) {
      result.display.pixels[i * 4 + static_cast<size_t>(k)] =
          static_cast<uint8_t>(shaders::EncodeDisplayCode(display[k], options.display));
      result.radiance.pixels[i * 4 + static_cast<size_t>(k)] *= inverse_exposure;
    }
  }
  result.stats.passes.push_back(MakePass("postprocess", SecondsSince(post_start), 0));
  result.exposed = std::move(lit->exposed);
  result.targets = std::move(lit->targets);
  result.target_names = std::move(lit->target_names);
  result.stats.blending = lit->blending;
  result.stats.blended_draws = lit->blended_draws;
  result.stats.bytes_per_pixel = lit->bytes_per_pixel;
  result.stats.edram_tiles = lit->edram_tiles;
  result.stats.predicated_passes = lit->predicated_passes;
  result.stats.total_seconds = SecondsSince(frame_start);
  return result;
}

}  // namespace xs::frame
