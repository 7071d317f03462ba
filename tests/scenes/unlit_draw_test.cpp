// The unlit draw builder: camera matrices against closed forms, the glTF sampler mapping, draw order and
// pipeline state per alpha mode and sidedness, the shader's arithmetic, and refused float blending.
#include "scenes/unlit_draw.h"

#include <gtest/gtest.h>

#include <cmath>
#include <string>
#include <vector>

#include "xenos_formats/rt_pixel_codec.h"

namespace xs::scenes {
namespace {

glm::vec4 Project(const glm::mat4& m, glm::vec3 p) { return m * glm::vec4(p, 1.0f); }

SceneCamera Perspective(float yfov, float znear, float zfar) {
  SceneCamera camera;
  camera.name = "test";
  camera.yfov_rad = yfov;
  camera.znear_m = znear;
  camera.zfar_m = zfar;
  return camera;
}

TEST(UnlitCamera, PerspectiveMapsNearToZeroAndFarToW) {
  const float aspect = 1.5f;
  const core::Expected<glm::mat4> m = ClipFromView(Perspective(1.0f, 0.5f, 100.0f), aspect);
  ASSERT_TRUE(m.has_value());
  const glm::vec4 near_point = Project(*m, {0.0f, 0.0f, -0.5f});
  EXPECT_NEAR(near_point.z / near_point.w, 0.0f, 1e-6f);
  EXPECT_FLOAT_EQ(near_point.w, 0.5f);
  const glm::vec4 far_point = Project(*m, {0.0f, 0.0f, -100.0f});
  EXPECT_NEAR(far_point.z / far_point.w, 1.0f, 1e-6f);
  // The edges of the field of view land on x, y = +-w; the aspect widens x.
  const float d = 7.0f, half_h = d * std::tan(0.5f), half_w = half_h * aspect;
  const glm::vec4 corner = Project(*m, {half_w, -half_h, -d});
  EXPECT_NEAR(corner.x / corner.w, 1.0f, 1e-5f);
  EXPECT_NEAR(corner.y / corner.w, -1.0f, 1e-5f);
  // Points behind the camera have w < 0 (clipped by setup).
  EXPECT_LT(Project(*m, {0.0f, 0.0f, 1.0f}).w, 0.0f);
}

TEST(UnlitCamera, InfinitePerspectiveApproachesW) {
  const core::Expected<glm::mat4> m = ClipFromView(Perspective(0.8f, 0.1f, 0.0f), 1.0f);
  ASSERT_TRUE(m.has_value());
  const glm::vec4 near_point = Project(*m, {0.0f, 0.0f, -0.1f});
  EXPECT_NEAR(near_point.z / near_point.w, 0.0f, 1e-6f);
  const glm::vec4 far_point = Project(*m, {0.0f, 0.0f, -1e6f});
  EXPECT_GT(far_point.z / far_point.w, 0.9999f);
  EXPECT_LE(far_point.z, far_point.w);
}

TEST(UnlitCamera, OrthographicUsesYmagAndTheViewportAspect) {
  SceneCamera camera;
  camera.projection = CameraProjection::kOrthographic;
  camera.xmag = 100.0f;  // ignored
  camera.ymag = 2.0f;
  camera.znear_m = 1.0f;
  camera.zfar_m = 9.0f;
  const core::Expected<glm::mat4> m = ClipFromView(camera, 2.0f);
  ASSERT_TRUE(m.has_value());
  const glm::vec4 p = Project(*m, {4.0f, -2.0f, -1.0f});
  EXPECT_EQ(p.x, 1.0f);
  EXPECT_EQ(p.y, -1.0f);
  EXPECT_EQ(p.z, 0.0f);
  EXPECT_EQ(p.w, 1.0f);
  EXPECT_EQ(Project(*m, {0.0f, 0.0f, -9.0f}).z, 1.0f);
}

TEST(UnlitCamera, ViewFromWorldIsRigidAndLooksDownMinusZ) {
  SceneCamera camera;
  camera.position = {1.0f, 2.0f, 3.0f};
  camera.forward = {1.0f, 0.0f, 0.0f};  // looking along +X
  camera.up = {0.0f, 1.0f, 0.0f};
  const glm::mat4 view = ViewFromWorld(camera);
  const glm::vec4 ahead = Project(view, {3.0f, 2.0f, 3.0f});
  EXPECT_EQ(ahead, glm::vec4(0.0f, 0.0f, -2.0f, 1.0f));
  const glm::vec4 above = Project(view, {1.0f, 5.0f, 3.0f});
  EXPECT_EQ(above, glm::vec4(0.0f, 3.0f, 0.0f, 1.0f));
  const glm::vec4 right = Project(view, {1.0f, 2.0f, 4.0f});  // +Z is to the right when looking along +X
  EXPECT_EQ(right, glm::vec4(1.0f, 0.0f, 0.0f, 1.0f));
}

TEST(UnlitCamera, BadCamerasAreErrors) {
  EXPECT_FALSE(ClipFromView(Perspective(1.0f, 0.1f, 10.0f), 0.0f).has_value());
  EXPECT_FALSE(ClipFromView(Perspective(1.0f, 0.1f, 10.0f), NAN).has_value());
  EXPECT_FALSE(ClipFromView(Perspective(1.0f, 0.0f, 10.0f), 1.0f).has_value());
  EXPECT_FALSE(ClipFromView(Perspective(1.0f, 1.0f, 0.5f), 1.0f).has_value());
  EXPECT_FALSE(ClipFromView(Perspective(0.0f, 0.1f, 10.0f), 1.0f).has_value());
  EXPECT_FALSE(ClipFromView(Perspective(3.5f, 0.1f, 10.0f), 1.0f).has_value());
  SceneCamera ortho;
  ortho.projection = CameraProjection::kOrthographic;
  ortho.zfar_m = 0.0f;
  EXPECT_FALSE(ClipFromView(ortho, 1.0f).has_value());
  ortho.zfar_m = 10.0f;
  ortho.ymag = 0.0f;
  EXPECT_FALSE(ClipFromView(ortho, 1.0f).has_value());
}

TEST(UnlitSampler, MapsEveryGltfFilterAndWrap) {
  using F = GltfFilter;
  using TF = raster::TextureFilter;
  using MF = raster::MipFilter;
  const raster::SamplerState defaults = UnlitSampler(nullptr);
  EXPECT_EQ(defaults.mag_filter, TF::kLinear);
  EXPECT_EQ(defaults.min_filter, TF::kLinear);
  EXPECT_EQ(defaults.mip_filter, MF::kLinear);
  EXPECT_EQ(defaults.address_u, raster::AddressMode::kRepeat);
  EXPECT_EQ(defaults.address_v, raster::AddressMode::kRepeat);
  struct Row {
    F min;
    TF filter;
    MF mip;
  };
  for (const Row& row :
       {Row{F::kNearest, TF::kPoint, MF::kBaseMap}, Row{F::kLinear, TF::kLinear, MF::kBaseMap},
        Row{F::kNearestMipmapNearest, TF::kPoint, MF::kPoint},
        Row{F::kLinearMipmapNearest, TF::kLinear, MF::kPoint},
        Row{F::kNearestMipmapLinear, TF::kPoint, MF::kLinear},
        Row{F::kLinearMipmapLinear, TF::kLinear, MF::kLinear}, Row{F::kUnset, TF::kLinear, MF::kLinear}}) {
    SceneSampler s;
    s.min_filter = row.min;
    s.mag_filter = F::kNearest;
    s.wrap_s = GltfWrap::kClampToEdge;
    s.wrap_t = GltfWrap::kMirroredRepeat;
    const raster::SamplerState out = UnlitSampler(&s);
    EXPECT_EQ(out.min_filter, row.filter) << static_cast<int>(row.min);
    EXPECT_EQ(out.mip_filter, row.mip) << static_cast<int>(row.min);
    EXPECT_EQ(out.mag_filter, TF::kPoint);
    EXPECT_EQ(out.address_u, raster::AddressMode::kClampToEdge);
    EXPECT_EQ(out.address_v, raster::AddressMode::kMirroredRepeat);
  }
}

TEST(UnlitTexture, BaseColourIsPwlGammaRgbAndLinearAlphaWithMips) {
  SceneImage image;
  image.pixels.width = 4;
  image.pixels.height = 2;
  image.pixels.pixels.assign(4 * 2 * 4, 128);
  const raster::Texture texture = UnlitBaseColorTexture(image);
  EXPECT_EQ(texture.format, raster::TextureFormat::k_8_8_8_8);
  EXPECT_EQ(texture.LevelCount(), 3u);
  EXPECT_EQ(texture.signs[0], raster::TextureSign::kGamma);
  EXPECT_EQ(texture.signs[2], raster::TextureSign::kGamma);
  EXPECT_EQ(texture.signs[3], raster::TextureSign::kUnsigned);
}

// Three meshes: opaque single-sided, BLEND near, BLEND far, MASK double-sided, and an empty one.
Scene OrderScene() {
  Scene scene;
  const auto material = [&](AlphaMode mode, bool double_sided) {
    SceneMaterial m;
    m.alpha_mode = mode;
    m.double_sided = double_sided;
    m.alpha_cutoff = 0.25f;
    scene.materials.push_back(m);
    return static_cast<int>(scene.materials.size()) - 1;
  };
  const auto mesh = [&](const std::string& name, float z, int m, bool empty = false) {
    MeshInstance instance;
    instance.name = name;
    instance.material = m;
    if (!empty) {
      instance.positions = {{0.0f, 0.0f, z}, {1.0f, 0.0f, z}, {0.0f, 1.0f, z}};
      instance.colors.assign(3, glm::vec4(1.0f));
      instance.indices = {0, 1, 2};
    }
    scene.meshes.push_back(instance);
  };
  const int opaque = material(AlphaMode::kOpaque, false);
  const int blend = material(AlphaMode::kBlend, false);
  const int mask = material(AlphaMode::kMask, true);
  mesh("blend near", 1.0f, blend);
  mesh("opaque", 0.0f, opaque);
  mesh("blend far", -1.0f, blend);
  mesh("empty", 0.0f, opaque, true);
  mesh("mask", 0.0f, mask);
  scene.camera = Perspective(1.0f, 0.1f, 100.0f);
  scene.camera.position = {0.0f, 0.0f, 5.0f};
  return scene;
}

TEST(UnlitDraws, OpaqueAndMaskFirstThenBlendFarToNear) {
  const Scene scene = OrderScene();
  const core::Expected<UnlitDraws> draws = BuildUnlitDraws(scene, scene.camera, 1.0f);
  ASSERT_TRUE(draws.has_value()) << draws.error().message;
  EXPECT_EQ(draws->draw_meshes, (std::vector<int>{1, 4, 2, 0}));
  EXPECT_EQ(draws->triangles, 4u);
  EXPECT_EQ(draws->shaders.size(), 3u);  // one per material
  EXPECT_TRUE(draws->textures.empty());
  ASSERT_EQ(draws->draws.size(), 4u);
  const raster::PipelineState& opaque = draws->draws[0].state;
  EXPECT_EQ(opaque.cull, raster::CullMode::kCw);
  EXPECT_TRUE(opaque.front_counter_clockwise);
  EXPECT_TRUE(opaque.depth_stencil.depth_test && opaque.depth_stencil.depth_write);
  EXPECT_EQ(opaque.depth_stencil.depth_func, raster::CompareFunc::kLess);
  EXPECT_FALSE(opaque.alpha_test.enable);
  EXPECT_FALSE(opaque.blend[0].enable);
  const raster::PipelineState& mask = draws->draws[1].state;
  EXPECT_EQ(mask.cull, raster::CullMode::kNone);
  EXPECT_TRUE(mask.alpha_test.enable);
  EXPECT_EQ(mask.alpha_test.func, raster::CompareFunc::kGreaterEqual);
  EXPECT_EQ(mask.alpha_test.ref, 0.25f);
  EXPECT_TRUE(mask.depth_stencil.depth_write);
  const raster::PipelineState& blend = draws->draws[2].state;
  EXPECT_TRUE(blend.blend[0].enable);
  EXPECT_EQ(blend.blend[0].src_color, raster::BlendFactor::kSrcAlpha);
  EXPECT_EQ(blend.blend[0].dst_color, raster::BlendFactor::kInvSrcAlpha);
  EXPECT_TRUE(blend.depth_stencil.depth_test);
  EXPECT_FALSE(blend.depth_stencil.depth_write);
  EXPECT_EQ(draws->draws[2].varying_count, 2);
  EXPECT_EQ(draws->draws[2].indices32.size(), 3u);
  EXPECT_NE(draws->draws[0].pixel_shader, draws->draws[1].pixel_shader);
  EXPECT_EQ(draws->draws[2].pixel_shader, draws->draws[3].pixel_shader);  // same material
}

TEST(UnlitDraws, VertexStageProjectsAndPassesColourAndTransformedUv) {
  Scene scene = OrderScene();
  MeshInstance& mesh = scene.meshes[1];
  mesh.colors[1] = {0.25f, 0.5f, 0.75f, 1.0f};
  mesh.texcoords1 = {{0.0f, 0.0f}, {1.0f, 0.0f}, {0.0f, 1.0f}};
  SceneMaterial& material = scene.materials[0];
  material.base_color_texture.image = -1;  // no texture: uv still passed through untransformed
  const core::Expected<UnlitDraws> draws = BuildUnlitDraws(scene, scene.camera, 1.0f);
  ASSERT_TRUE(draws.has_value());
  raster::VertexOutput out;
  draws->draws[0].vertex_stage(1, out);
  const core::Expected<glm::mat4> m = ClipFromWorld(scene.camera, 1.0f);
  const glm::vec4 expected = *m * glm::vec4(1.0f, 0.0f, 0.0f, 1.0f);
  EXPECT_EQ(out.position, (raster::Vec4{expected.x, expected.y, expected.z, expected.w}));
  EXPECT_EQ(out.varyings[0], (raster::Vec4{0.25f, 0.5f, 0.75f, 1.0f}));
  EXPECT_EQ(out.varyings[1], (raster::Vec4{0.0f, 0.0f, 0.0f, 1.0f}));  // TEXCOORD_0 absent

  // With a texture on TEXCOORD_1 and an offset transform.
  SceneImage image;
  image.pixels.width = image.pixels.height = 1;
  image.pixels.pixels = {255, 255, 255, 255};
  scene.images.push_back(image);
  material.base_color_texture.image = 0;
  material.base_color_texture.texcoord = 1;
  material.base_color_texture.transform.offset = {0.5f, 0.25f};
  const core::Expected<UnlitDraws> textured = BuildUnlitDraws(scene, scene.camera, 1.0f);
  ASSERT_TRUE(textured.has_value());
  EXPECT_EQ(textured->textures.size(), 1u);
  textured->draws[0].vertex_stage(1, out);
  EXPECT_EQ(out.varyings[1], (raster::Vec4{1.5f, 0.25f, 0.0f, 1.0f}));
}

TEST(UnlitDraws, BadMaterialIndexIsAnError) {
  Scene scene = OrderScene();
  scene.meshes[2].material = 7;
  const core::Expected<UnlitDraws> draws = BuildUnlitDraws(scene, scene.camera, 1.0f);
  ASSERT_FALSE(draws.has_value());
  EXPECT_NE(draws.error().message.find("blend far"), std::string::npos) << draws.error().message;
}

TEST(UnlitShader, MultipliesFactorColourAndTexelAndForcesOpaqueAlpha) {
  raster::PixelInputs in{};
  in.varying_count = 2;
  for (int lane = 0; lane < raster::kBlockLanes; ++lane) {
    const float t = static_cast<float>(lane) / 16.0f;
    in.varyings[0][0][lane] = t;
    in.varyings[0][1][lane] = 0.5f;
    in.varyings[0][2][lane] = 1.0f;
    in.varyings[0][3][lane] = 0.5f;
    in.varyings[1][0][lane] = 0.5f;
    in.varyings[1][1][lane] = 0.5f;
  }
  raster::PixelOutputs out{};
  const shaders::UnlitShader blend({0.5f, 1.0f, 0.25f, 0.5f}, nullptr, {}, false);
  blend.Shade(in, out);
  for (int lane = 0; lane < raster::kBlockLanes; ++lane) {
    EXPECT_EQ(out.color[0][0][lane], 0.5f * in.varyings[0][0][lane]);
    EXPECT_EQ(out.color[0][1][lane], 0.5f);
    EXPECT_EQ(out.color[0][2][lane], 0.25f);
    EXPECT_EQ(out.color[0][3][lane], 0.25f);
  }
  // A 1 x 1 texture of codes (255, 0, 255, 128): PWL gamma 255 -> 1, 0 -> 0; alpha 128 / 255 linear.
  SceneImage image;
  image.pixels.width = image.pixels.height = 1;
  image.pixels.pixels = {255, 0, 255, 128};
  const raster::Texture texture = UnlitBaseColorTexture(image);
  const shaders::UnlitShader opaque({1.0f, 1.0f, 0.5f, 1.0f}, &texture, UnlitSampler(nullptr), true);
  opaque.Shade(in, out);
  for (int lane = 0; lane < raster::kBlockLanes; ++lane) {
    EXPECT_EQ(out.color[0][0][lane], in.varyings[0][0][lane]);
    EXPECT_EQ(out.color[0][1][lane], 0.0f);
    EXPECT_EQ(out.color[0][2][lane], 0.5f);
    EXPECT_EQ(out.color[0][3][lane], 1.0f);
  }
  const shaders::UnlitShader textured_blend({1.0f, 1.0f, 1.0f, 1.0f}, &texture, UnlitSampler(nullptr), false);
  textured_blend.Shade(in, out);
  EXPECT_EQ(out.color[0][3][0], 0.5f * (128.0f / 255.0f));
}

TEST(RenderUnlit, BlendingIntoFp16IsRefusedUnlessHostPolicy) {
  const Scene scene = OrderScene();
  const core::Expected<UnlitDraws> draws = BuildUnlitDraws(scene, scene.camera, 1.0f);
  ASSERT_TRUE(draws.has_value());
  const raster::TargetSetup targets =
      UnlitTargets(32, 32, formats::ColorFormat::k_16_16_16_16_FLOAT, formats::MsaaSamples::k1x);
  raster::Renderer refusing;
  const core::Expected<raster::PassOutput> refused =
      RenderUnlit(refusing, targets, scene, *draws, {0, 0, 0, 1});
  ASSERT_FALSE(refused.has_value());
  EXPECT_NE(refused.error().message.find("mesh 'blend far'"), std::string::npos) << refused.error().message;
  raster::RendererOptions host;
  host.float_blend = raster::FloatBlendPolicy::kHost;
  raster::Renderer blending(host);
  const core::Expected<raster::PassOutput> frame =
      RenderUnlit(blending, targets, scene, *draws, {0, 0, 0, 1});
  ASSERT_TRUE(frame.has_value()) << frame.error().message;
  EXPECT_EQ(frame->colors.size(), 1u);
  ASSERT_TRUE(frame->depth.has_value());
  EXPECT_EQ(frame->stats.draws, 4u);
  // The renderer is usable again after a refused frame.
  const core::Expected<raster::PassOutput> again =
      RenderUnlit(refusing, UnlitTargets(32, 32, formats::ColorFormat::k_8_8_8_8, formats::MsaaSamples::k1x),
                  scene, *draws, {0, 0, 0, 1});
  EXPECT_TRUE(again.has_value());
}

}  // namespace
}  // namespace xs::scenes
