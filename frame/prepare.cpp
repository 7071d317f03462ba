// PrepareScene: the per-scene bakes every frame of a scene shares (frame.h "prepare"): the sky's SH probe and
// dominant direction, the prefiltered and SH-divided environment cube, the area-specular tables, the lights,
// the mapped materials and bounds, per-vertex sun visibility and PRT (Embree). Deterministic per vertex and
// texel, so the thread count of the arena does not change a bit.
#include <algorithm>
#include <cmath>

#include <tbb/task_arena.h>

#include "bake/area_specular_frame_tables.h"
#include "bake/envmap_prefilter.h"
#include "bake/prt_bake.h"
#include "bake/sun_visibility.h"
#include "core/stopwatch.h"
#include "core/terminal_progress.h"
#include "frame/environment.h"
#include "frame/frame.h"
#include "frame/prepared_scene.h"
#include "raster/decoded_texels.h"
#include "scenes/light_mapping.h"
#include "scenes/material_mapping.h"
#include "shaders_cpp/math/prt.h"
#include "shaders_cpp/math/sh_dominant_light.h"
#include "shaders_cpp/math/sh_projection.h"
#include "shaders_cpp/math/sky_map.h"

namespace xs::frame {

namespace {

core::Expected<std::shared_ptr<const PreparedScene>> PrepareSceneOnArena(const scenes::Scene& scene,
                                                                         const PrepareOptions& options);

}  // namespace

double PrepareSeconds(const PreparedScene& prepared) { return prepared.seconds; }
const FrameLightmap* PreparedLightmap(const PreparedScene& prepared) { return prepared.lightmap.get(); }
const std::vector<std::string>& PrepareWarnings(const PreparedScene& prepared) { return prepared.warnings; }

core::Expected<std::shared_ptr<const PreparedScene>> PrepareScene(const scenes::Scene& scene,
                                                                  const PrepareOptions& options) {
  if (options.threads < 0) return PrepareSceneOnArena(scene, options);
  // Every bake runs its TBB loops inside this arena, so `threads` bounds them (the results do not depend on
  // it: every bake is deterministic per vertex and texel).
  tbb::task_arena arena(std::max(1, options.threads));
  core::Expected<std::shared_ptr<const PreparedScene>> result = core::MakeError("not run");
  arena.execute([&] { result = PrepareSceneOnArena(scene, options); });
  return result;
}

namespace {
core::Expected<std::shared_ptr<const PreparedScene>> PrepareSceneOnArena(const scenes::Scene& scene,
                                                                         const PrepareOptions& options) {
  const core::SteadyClock::time_point start = core::SteadyClock::now();
  core::TerminalProgress progress("xenoscope prepare");
  if (!options.progress) progress.Done();
  auto stage = [&](const std::string& text) {
    if (options.progress) progress.Stage(text);
  };
  auto prepared = std::make_shared<PreparedScene>();
  prepared->scene = scene;
  prepared->lightmap = options.lightmap;
  if (options.lightmap && options.lightmap->lightmapped.size() != scene.meshes.size())
    return core::MakeError("scene '" + scene.source + "': the light map was loaded for another scene");
  const scenes::SceneEnvironment& env = scene.environment;
  const double sun_length = glm::length(env.sun_direction);
  if (!(sun_length > 0.0) || !std::isfinite(sun_length))
    return core::MakeError("scene '" + scene.source + "': the sun direction is zero or not finite");
  prepared->sun_direction = env.sun_direction / sun_length;
  const bool sky_model =
      env.kind == scenes::EnvironmentKind::kPreetham || env.kind == scenes::EnvironmentKind::kCieClear;
  if (sky_model && !(env.turbidity >= scenes::kMinTurbidity && env.turbidity <= scenes::kMaxTurbidity))
    return core::MakeError("scene '" + scene.source + "': turbidity outside [1, 30]");
  if (env.kind == scenes::EnvironmentKind::kMap && !env.map)
    return core::MakeError("scene '" + scene.source + "': environment map missing");

  // The sky and its SH probe. kUniform is rendered as a constant cube (ground included).
  stage("sky probe");
  prepared->sky.sun_direction = prepared->sun_direction;
  prepared->sky.turbidity = env.turbidity;
  if (env.kind == scenes::EnvironmentKind::kCieClear) prepared->sky.model = shaders::SkyModel::kCieClear;
  prepared->sky.scene_radiance_per_kcd_m2 = shaders::kSceneRadiancePerKcdM2 * env.radiance_scale;
  prepared->sky.ground_rgb_kcd_m2 = glm::dvec3(env.ground_radiance) / shaders::kSceneRadiancePerKcdM2;
  if (env.sun_disk && env.kind != scenes::EnvironmentKind::kMap) prepared->sun_disk = shaders::SunDisk{};
  auto render_cube = [&](uint32_t face_px) {
    shaders::SkyCubeRgb32f cube;
    if (env.kind == scenes::EnvironmentKind::kUniform) {
      cube.face_size_px = face_px;
      cube.rgb.resize(static_cast<size_t>(6) * face_px * face_px * 3);
      for (size_t i = 0; i < cube.rgb.size(); ++i)
        cube.rgb[i] = env.uniform_radiance[static_cast<int>(i % 3)] * env.radiance_scale;
      return cube;
    }
    if (env.kind == scenes::EnvironmentKind::kMap) return RenderEnvironmentMapCube(env, face_px);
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
    // multiplies the cube by the SH area-specular level, so the cube must carry the shape only
    // (docs/evidence/halo3.md §4.4).
    const bake::EnvmapMipChain chain =
        bake::DivideEnvmapBySh(bake::PrefilterEnvmap(source, bake::EnvmapPrefilterMethod::kHaloBinomial), sh);
    prepared->environment = bake::EnvmapChainToTextureF32(chain);
    raster::PrepareDecodedTexels(prepared->environment);
  }
  stage("area-specular tables");
  // Integrated at build time (bake/area_specular_frame_tables.h), the same bits as a bake here.
  prepared->tables = bake::FrameAreaSpecularTables(
      options.talk_area_tables ? bake::kAreaSpecularTalkResolution : bake::kAreaSpecularDefaultResolution);

  // Lights.
  if (sky_model && env.sun_light && prepared->sun_direction.y > 0.0) {
    const shaders::SunDisk disk = prepared->sun_disk.value_or(shaders::SunDisk{});
    shaders::PunctualLight sun;
    sun.kind = shaders::PunctualLightKind::kDirectional;
    sun.direction = glm::vec3(-prepared->sun_direction);
    sun.color = glm::vec3(disk.rgb_tint);
    sun.intensity = static_cast<float>(disk.luminance_kcd_m2 * prepared->sky.scene_radiance_per_kcd_m2 *
                                       shaders::SunDiskSolidAngleSr(disk.angular_radius_rad));
    prepared->static_lights.push_back(sun);
  }
  for (const scenes::SceneLight& light : scene.lights)
    prepared->dynamic_lights.push_back(scenes::ToPunctualLight(light));

  // Per-mesh data: materials, PRT (shadowed by every non-blended mesh), sun visibility.
  stage("materials");
  prepared->meshes.resize(scene.meshes.size());
  std::vector<scenes::MappedMaterial> materials = scenes::MapSceneMaterials(scene);
  for (const scenes::MappedMaterial& material : materials)
    for (const std::string& warning : material.warnings) prepared->warnings.push_back(warning);
  for (size_t m = 0; m < scene.meshes.size(); ++m) {
    const scenes::MeshInstance& mesh = scene.meshes[m];
    if (mesh.material < 0 || static_cast<size_t>(mesh.material) >= materials.size())
      return core::MakeError("scene '" + scene.source + "': mesh '" + mesh.name + "' has no valid material");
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
    const bool blended = scene.materials[static_cast<size_t>(scene.meshes[m].material)].alpha_mode ==
                         scenes::AlphaMode::kBlend;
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
    core::Expected<std::vector<std::vector<float>>> sun =
        bake::BakeSceneSunVisibility(scene, prepared->sun_direction, sun_options, casts_shadow);
    if (!sun) return core::MakeError("scene '" + scene.source + "': " + sun.error().message);
    for (size_t m = 0; m < scene.meshes.size(); ++m)
      prepared->meshes[m].sun_visibility = std::move((*sun)[m]);
  }
  const std::array<float, 9> mono = shaders::PrtMonochromeLighting(prepared->sh);
  shaders::ShCoefficients9T<float> mono_lighting{};
  for (size_t i = 0; i < 9; ++i) mono_lighting[i] = mono[i];
  for (size_t m = 0; m < scene.meshes.size(); ++m) {
    stage("PRT " + std::to_string(m + 1) + "/" + std::to_string(scene.meshes.size()));
    const scenes::MeshInstance& mesh = scene.meshes[m];
    MeshPrepared& out = prepared->meshes[m];
    const size_t n = mesh.positions.size();
    out.prt_ratio.assign(n, 1.0f);
    out.specular_occlusion.assign(n, 1.0f);
    if (out.sun_visibility.size() != n) out.sun_visibility.assign(n, 1.0f);
    if (n == 0 || options.prt_strata == 0) continue;
    if (options.lightmap && options.lightmap->lightmapped[m]) continue;  // lit by the light map, not PRT
    std::vector<bake::PrtMeshView> occluders;
    for (size_t k = 0; k < views.size(); ++k)
      if (occluder_of[m] != k) occluders.push_back(views[k]);
    bake::PrtBakeOptions prt_options;
    prt_options.strata = options.prt_strata;
    const bake::PrtMeshView receiver = bake::MakePrtMeshView(mesh);
    core::Expected<bake::PrtBakeResult> prt = bake::BakePrtTransfer(receiver, occluders, prt_options);
    if (!prt) return core::MakeError("scene '" + scene.source + "': " + prt.error().message);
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
  prepared->seconds = core::SecondsSince(start);
  return std::shared_ptr<const PreparedScene>(std::move(prepared));
}
}  // namespace

}  // namespace xs::frame
