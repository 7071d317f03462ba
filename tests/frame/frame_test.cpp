// The frame (frame/frame.h) on small hand-built scenes: what each HDR scheme's targets hold compared with
// the fp32 reference (exactly the scheme's round trip when no draw blends), blending outcomes, the EDRAM
// report, exposure, determinism and the display path.
#include "frame/frame.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstring>

#include "core/image_io.h"
#include "raster/surface_readout.h"
#include "shaders_cpp/post/tone_curve.h"
#include "tests/frame/frame_test_mesh.h"
#include "xenos_formats/hdr_scheme.h"
#include "xenos_formats/rt_pixel_codec.h"
#include "xenos_formats/xenos_half.h"

namespace xs::frame {
namespace {

using frame_test::AddQuad;  // tests/frame/frame_test_mesh.h

// An axis-aligned box, faces outwards.
scenes::MeshInstance Box(glm::vec3 lo, glm::vec3 hi, int material) {
  scenes::MeshInstance mesh;
  mesh.name = "box";
  mesh.material = material;
  const glm::vec3 p[8] = {{lo.x, lo.y, lo.z}, {hi.x, lo.y, lo.z}, {hi.x, hi.y, lo.z}, {lo.x, hi.y, lo.z},
                          {lo.x, lo.y, hi.z}, {hi.x, lo.y, hi.z}, {hi.x, hi.y, hi.z}, {lo.x, hi.y, hi.z}};
  AddQuad(mesh, p[4], p[5], p[6], p[7]);  // +z
  AddQuad(mesh, p[1], p[0], p[3], p[2]);  // -z
  AddQuad(mesh, p[5], p[1], p[2], p[6]);  // +x
  AddQuad(mesh, p[0], p[4], p[7], p[3]);  // -x
  AddQuad(mesh, p[7], p[6], p[2], p[3]);  // +y
  AddQuad(mesh, p[0], p[1], p[5], p[4]);  // -y
  return mesh;
}

// A floor, a box on it, a Preetham sky; optionally a point light and a blended pane.
scenes::Scene TestScene(bool with_light, bool with_pane) {
  scenes::Scene scene;
  scene.source = "frame_test";
  scenes::SceneMaterial floor;
  floor.name = "floor";
  floor.base_color_factor = glm::vec4(0.6f, 0.6f, 0.6f, 1.0f);
  floor.metallic_factor = 0.0f;
  floor.roughness_factor = 0.8f;
  scenes::SceneMaterial box = floor;
  box.name = "box";
  box.base_color_factor = glm::vec4(0.8f, 0.3f, 0.2f, 1.0f);
  box.roughness_factor = 0.3f;
  scenes::SceneMaterial glass = floor;
  glass.name = "glass";
  glass.base_color_factor = glm::vec4(0.5f, 0.7f, 0.9f, 0.4f);
  glass.alpha_mode = scenes::AlphaMode::kBlend;
  glass.double_sided = true;
  scene.materials = {floor, box, glass};
  scenes::MeshInstance ground;
  ground.name = "ground";
  ground.material = 0;
  AddQuad(ground, {-6, 0, 6}, {6, 0, 6}, {6, 0, -6}, {-6, 0, -6});
  scene.meshes.push_back(ground);
  scene.meshes.push_back(Box({-1, 0, -1}, {1, 1.5f, 1}, 1));
  if (with_pane) {
    scenes::MeshInstance pane;
    pane.name = "pane";
    pane.material = 2;
    AddQuad(pane, {-2, 0.2f, 2.5f}, {2, 0.2f, 2.5f}, {2, 2.2f, 2.5f}, {-2, 2.2f, 2.5f});
    scene.meshes.push_back(pane);
  }
  if (with_light) {
    scenes::SceneLight light;
    light.name = "lamp";
    light.type = scenes::LightType::kPoint;
    light.intensity = 2000.0f;
    light.position = glm::vec3(2.0f, 2.0f, 2.0f);
    scene.lights.push_back(light);
  }
  scene.bounds = scenes::ComputeBounds(scene.meshes);
  scenes::SceneCamera camera;
  camera.position = glm::vec3(0.0f, 2.0f, 7.0f);
  camera.forward = glm::normalize(glm::vec3(0.0f, -0.25f, -1.0f));
  camera.up = glm::vec3(0.0f, 1.0f, 0.0f);
  camera.yfov_rad = 0.9f;
  camera.znear_m = 0.1f;
  camera.zfar_m = 100.0f;
  scene.camera = camera;
  scene.environment.kind = scenes::EnvironmentKind::kPreetham;
  scene.environment.sun_direction = glm::normalize(glm::dvec3(0.4, 0.6, 0.5));
  scene.environment.ground_radiance = glm::vec3(1500.0f, 1400.0f, 1300.0f);
  return scene;
}

std::shared_ptr<const PreparedScene> Prepare(const scenes::Scene& scene) {
  PrepareOptions options;
  options.prt_strata = 4;
  options.envmap_face_px = 16;
  options.sky_sh_face_px = 8;
  options.talk_area_tables = true;
  core::Expected<std::shared_ptr<const PreparedScene>> prepared = PrepareScene(scene, options);
  EXPECT_TRUE(prepared) << (prepared ? "" : prepared.error().message);
  return prepared ? *prepared : nullptr;
}

FrameOptions Small(const formats::HdrScheme& scheme) {
  FrameOptions options;
  options.scheme = scheme;
  options.width_px = 96;
  options.height_px = 64;
  options.exposure_stops = -11.0f;
  return options;
}

FrameResult Render(const PreparedScene& prepared, const FrameOptions& options) {
  core::Expected<FrameResult> result = RenderFrame(prepared, options);
  EXPECT_TRUE(result) << (result ? "" : result.error().message);
  return result ? std::move(*result) : FrameResult{};
}

uint32_t Bits(float f) {
  uint32_t b;
  std::memcpy(&b, &f, 4);
  return b;
}

// The frame's resolve of the 16bit target (docs/frame.md, "Resolve destinations"), spelled out from the
// resolve rule (docs/evidence/xenos.md §4.4): x 2^-5 (exponent bias -5), saturate, x 65535 + 0.5, truncate
// (binary32), then the texture read: code / 65535 (one correctly rounded division) x 2^5.
float ResolvedFixed16(float v) {
  const float x = std::clamp(v * 0.03125f, 0.0f, 1.0f);
  const auto code = static_cast<uint32_t>(x * 65535.0f + 0.5f);
  return static_cast<float>(code) / 65535.0f * 32.0f;
}

// Without blended draws every scheme's reconstructed radiance is, bit for bit, the scheme's round trip of
// the fp32 reference's value: the same shader outputs, split, encoded, decoded and recombined; at 1x the
// resolve copies every target's bits except the 16bit one, whose UNORM16 conversion is applied on top.
TEST(Frame, OpaqueSchemesHoldExactlyTheRoundTripOfTheReference) {
  const std::shared_ptr<const PreparedScene> prepared = Prepare(TestScene(false, false));
  ASSERT_TRUE(prepared);
  const FrameResult reference = Render(*prepared, Small(*formats::ParseHdrScheme("fp32")));
  ASSERT_EQ(reference.exposed.width, 96);
  EXPECT_EQ(reference.stats.blending, BlendOutcome::kNone);
  int lit = 0;
  for (size_t i = 0; i < 96 * 64; ++i) lit += reference.exposed.pixels[i * 4] > 0.0f;
  EXPECT_GT(lit, 96 * 64 / 2);  // the floor, the box and the sky cover the image
  for (const formats::HdrScheme& scheme : formats::AllHdrSchemes()) {
    if (scheme.kind == formats::HdrSchemeKind::kFp32) continue;
    const FrameResult frame = Render(*prepared, Small(scheme));
    int mismatches = 0;
    for (size_t i = 0; i < 96 * 64; ++i) {
      const formats::Float3 rgb = {reference.exposed.pixels[i * 4], reference.exposed.pixels[i * 4 + 1],
                                   reference.exposed.pixels[i * 4 + 2]};
      formats::Float3 expected = formats::RoundTripRadiance(scheme, rgb);
      if (scheme.kind == formats::HdrSchemeKind::k16bit)
        for (float& v : expected) v = ResolvedFixed16(v);
      for (size_t c = 0; c < 3; ++c) {
        if (Bits(expected[c]) != Bits(frame.exposed.pixels[i * 4 + c]) && mismatches < 3)
          ADD_FAILURE() << scheme.Name() << " pixel " << i << " channel " << c << ": reference " << rgb[c]
                        << " round trip " << expected[c] << " frame " << frame.exposed.pixels[i * 4 + c];
        mismatches += Bits(expected[c]) != Bits(frame.exposed.pixels[i * 4 + c]);
      }
    }
    EXPECT_EQ(mismatches, 0) << scheme.Name();
  }
}

// With MSAA the resolve sums a pixel's samples in binary32 in sample order, scales once by 2^bias / 4 and
// packs the average into the destination: for 8bit that is k_8_8_8_8 again (docs/frame.md), so the exposed
// value is an 8-bit code / 255. Recomputed here from the target's samples by that rule
// (docs/evidence/xenos.md §4.4: saturate, x 255 + 0.5, truncate).
TEST(Frame, MsaaResolveQuantisesTheSampleAverageToTheDestination) {
  const std::shared_ptr<const PreparedScene> prepared = Prepare(TestScene(false, false));
  ASSERT_TRUE(prepared);
  FrameOptions options = Small(*formats::ParseHdrScheme("8bit"));
  options.msaa = formats::MsaaSamples::k4x;
  const FrameResult frame = Render(*prepared, options);
  ASSERT_EQ(frame.targets.size(), 1u);
  const raster::SurfaceImage& target = frame.targets[0];
  int edges = 0;  // pixels whose samples differ, where the average is not one sample's value
  for (uint32_t y = 0; y < 64; ++y) {
    for (uint32_t x = 0; x < 96; ++x) {
      float sum[3] = {0.0f, 0.0f, 0.0f};
      bool differ = false;
      for (uint32_t s = 0; s < 4; ++s) {
        const formats::PackedPixel bits = raster::SampleBits(target, x, y, s);
        differ = differ || bits.lo != raster::SampleBits(target, x, y, 0).lo;
        const formats::Float4 v = formats::DecodePixel(formats::ColorFormat::k_8_8_8_8, bits);
        for (size_t c = 0; c < 3; ++c) sum[c] += v[c];
      }
      edges += differ;
      for (size_t c = 0; c < 3; ++c) {
        const float average = std::clamp(sum[c] * 0.25f, 0.0f, 1.0f);
        const float expected = static_cast<float>(static_cast<uint32_t>(average * 255.0f + 0.5f)) / 255.0f;
        const float got = frame.exposed.pixels[(size_t{y} * 96 + x) * 4 + c];
        ASSERT_EQ(Bits(expected), Bits(got)) << "pixel " << x << "," << y << " channel " << c;
      }
    }
  }
  EXPECT_GT(edges, 10);
}

TEST(Frame, BlendingOutcomePerScheme) {
  const std::shared_ptr<const PreparedScene> prepared = Prepare(TestScene(true, true));
  ASSERT_TRUE(prepared);
  for (const formats::HdrScheme& scheme : formats::AllHdrSchemes()) {
    const FrameResult frame = Render(*prepared, Small(scheme));
    const BlendOutcome expected = scheme.kind == formats::HdrSchemeKind::kFp32  ? BlendOutcome::kHost
                                  : scheme.kind == formats::HdrSchemeKind::k16f ? BlendOutcome::kEmulated
                                                                                : BlendOutcome::kExact;
    EXPECT_EQ(frame.stats.blending, expected) << scheme.Name();
    EXPECT_EQ(frame.stats.blended_draws, 3u) << scheme.Name();  // the light on 2 meshes + the pane
  }
  FrameOptions skip = Small(*formats::ParseHdrScheme("16f"));
  skip.float_blend = FloatBlend::kSkipBlendedDraws;
  const FrameResult skipped = Render(*prepared, skip);
  EXPECT_EQ(skipped.stats.blending, BlendOutcome::kSkipped);
  // Skipped: the frame equals the scene without the light and the pane (the pane still occludes nothing:
  // it is drawn only in the transparent pass).
  const std::shared_ptr<const PreparedScene> plain = Prepare(TestScene(false, true));
  ASSERT_TRUE(plain);
  const FrameResult without = Render(*plain, skip);
  EXPECT_EQ(skipped.exposed.pixels, without.exposed.pixels);
  // Emulated blending adds light: some pixels brighter than the skipped frame.
  const FrameResult emulated = Render(*prepared, Small(*formats::ParseHdrScheme("16f")));
  int brighter = 0;
  for (size_t i = 0; i < emulated.exposed.pixels.size(); i += 4)
    brighter += emulated.exposed.pixels[i] > skipped.exposed.pixels[i];
  EXPECT_GT(brighter, 100);
}

TEST(Frame, EdramReportPerScheme) {
  const std::shared_ptr<const PreparedScene> prepared = Prepare(TestScene(false, false));
  ASSERT_TRUE(prepared);
  struct Case {
    const char* scheme;
    uint32_t bytes_per_pixel, tiles, passes;
  };
  // 1152x640: 600 tiles per 32-bpp surface (docs/evidence/halo3.md §1.5), 1200 at 64 bpp; D24S8 600.
  for (const Case& c : {Case{"7e3", 4, 1200, 1}, Case{"16f", 8, 1800, 1}, Case{"dual8+8", 8, 1800, 1},
                        Case{"16bit", 8, 1800, 1}, Case{"fp32", 16, 3000, 2}}) {
    FrameOptions options = Small(*formats::ParseHdrScheme(c.scheme));
    options.width_px = 1152;
    options.height_px = 640;
    options.bloom = false;
    const FrameResult frame = Render(*prepared, options);
    EXPECT_EQ(frame.stats.bytes_per_pixel, c.bytes_per_pixel) << c.scheme;
    EXPECT_EQ(frame.stats.edram_tiles, c.tiles) << c.scheme;
    EXPECT_EQ(frame.stats.predicated_passes, c.passes) << c.scheme;
  }
}

TEST(Frame, SceneRadianceDoesNotDependOnAPowerOfTwoExposure) {
  const std::shared_ptr<const PreparedScene> prepared = Prepare(TestScene(true, true));
  ASSERT_TRUE(prepared);
  FrameOptions a = Small(*formats::ParseHdrScheme("fp32"));
  FrameOptions b = a;
  b.exposure_stops = -9.0f;
  const FrameResult fa = Render(*prepared, a), fb = Render(*prepared, b);
  EXPECT_EQ(fa.radiance.pixels, fb.radiance.pixels);
  for (size_t i = 0; i < fa.exposed.pixels.size(); i += 4)
    ASSERT_EQ(fa.exposed.pixels[i] * 4.0f, fb.exposed.pixels[i]) << i;
}

TEST(Frame, AutoExposureBringsTheMeterToItsTarget) {
  const std::shared_ptr<const PreparedScene> prepared = Prepare(TestScene(true, false));
  ASSERT_TRUE(prepared);
  FrameOptions options = Small(*formats::ParseHdrScheme("fp32"));
  options.exposure_stops.reset();
  options.width_px = 192;
  options.height_px = 128;
  // The log-average alone (s = 0) is invariant under exposure but for the 1e-5 epsilon; the default mix with
  // the log of the mean follows the sun's specular highlights and is clamped at -16 stops on this scene.
  options.meter.log_mean_mix = 0.0f;
  options.meter_background_weight =
      1.0f;  // every pixel alike, so exposure.h's MeterImageStops is the reading
  const FrameResult frame = Render(*prepared, options);
  ASSERT_TRUE(frame.stats.meter_stops.has_value());
  EXPECT_FLOAT_EQ(frame.stats.exposure_stops,
                  shaders::TargetExposureStops(*frame.stats.meter_stops, options.auto_exposure));
  ASSERT_GT(frame.stats.exposure_stops, options.auto_exposure.min_stops);
  // The meter's reading is the log-average of the fp32 frame at 1/8 size and exposure 0 stops.
  {
    FrameOptions quarter = options;
    quarter.width_px = 24;
    quarter.height_px = 16;
    quarter.exposure_stops = 0.0f;
    const FrameResult q = Render(*prepared, quarter);
    std::vector<glm::vec3> rgb;
    for (size_t i = 0; i < q.exposed.pixels.size(); i += 4)
      rgb.emplace_back(q.exposed.pixels[i], q.exposed.pixels[i + 1], q.exposed.pixels[i + 2]);
    EXPECT_EQ(shaders::MeterImageStops(rgb, 24, 16, options.meter).stops, *frame.stats.meter_stops);
  }
  // Metering the full-size exposed frame lands near the target (the meter ran at 1/8 size).
  std::vector<glm::vec3> rgb;
  for (size_t i = 0; i < frame.exposed.pixels.size(); i += 4)
    rgb.emplace_back(frame.exposed.pixels[i], frame.exposed.pixels[i + 1], frame.exposed.pixels[i + 2]);
  const shaders::MeterResult after = shaders::MeterImageStops(rgb, 192, 128, options.meter);
  EXPECT_NEAR(after.stops, shaders::AutoExposureParams{}.brightness_target_stops, 0.25);
}

TEST(Frame, BytesDoNotDependOnThreadCount) {
  const std::shared_ptr<const PreparedScene> prepared = Prepare(TestScene(true, true));
  ASSERT_TRUE(prepared);
  for (const char* name : {"7e3", "dual8+8", "16f"}) {
    FrameOptions a = Small(*formats::ParseHdrScheme(name));
    FrameOptions b = a;
    b.threads = 3;
    const FrameResult fa = Render(*prepared, a), fb = Render(*prepared, b);
    ASSERT_EQ(fa.targets.size(), fb.targets.size());
    for (size_t t = 0; t < fa.targets.size(); ++t)
      EXPECT_EQ(fa.targets[t].words, fb.targets[t].words) << name;
    EXPECT_EQ(fa.display.pixels, fb.display.pixels) << name;
  }
}

TEST(Frame, DisplayIsTheToneCurveOfTheExposedImageWithoutBloom) {
  const std::shared_ptr<const PreparedScene> prepared = Prepare(TestScene(true, true));
  ASSERT_TRUE(prepared);
  FrameOptions options = Small(*formats::ParseHdrScheme("7e3"));
  options.bloom = false;
  const FrameResult frame = Render(*prepared, options);
  for (size_t i = 0; i < frame.exposed.pixels.size(); i += 4) {
    const glm::vec3 c(frame.exposed.pixels[i], frame.exposed.pixels[i + 1], frame.exposed.pixels[i + 2]);
    const glm::vec3 d = shaders::ApplyCompositeColor(c);
    for (int k = 0; k < 3; ++k)
      ASSERT_EQ(frame.display.pixels[i + static_cast<size_t>(k)], shaders::EncodeDisplayCode(d[k])) << i;
    ASSERT_EQ(frame.display.pixels[i + 3], 255);
  }
  // Bloom only adds light.
  options.bloom = true;
  const FrameResult bloomed = Render(*prepared, options);
  for (size_t i = 0; i < frame.display.pixels.size(); ++i)
    ASSERT_GE(bloomed.display.pixels[i], frame.display.pixels[i]) << i;
}

// A light with a range is drawn on fewer meshes inside a scissor rectangle; the bytes equal drawing it on
// every mesh over the whole target, and pixels out of its reach equal the frame without it.
TEST(Frame, LightCullingChangesNoByte) {
  scenes::Scene scene = TestScene(true, true);
  scene.lights[0].range_m = 2.5f;
  scene.lights[0].position = glm::vec3(2.5f, 0.5f, 2.0f);
  scenes::SceneLight far = scene.lights[0];
  far.position = glm::vec3(-30.0f, 1.0f, -30.0f);  // reaches no mesh
  scene.lights.push_back(far);
  const std::shared_ptr<const PreparedScene> prepared = Prepare(scene);
  ASSERT_TRUE(prepared);
  for (const char* name : {"7e3", "fp32", "16f"}) {
    FrameOptions culled = Small(*formats::ParseHdrScheme(name));
    FrameOptions all = culled;
    all.light_culling = false;
    const FrameResult a = Render(*prepared, culled), b = Render(*prepared, all);
    for (size_t t = 0; t < a.targets.size(); ++t) EXPECT_EQ(a.targets[t].words, b.targets[t].words) << name;
    EXPECT_LT(a.stats.blended_draws, b.stats.blended_draws) << name;
  }
  scenes::Scene unlit = scene;
  unlit.lights.clear();
  const std::shared_ptr<const PreparedScene> dark = Prepare(unlit);
  ASSERT_TRUE(dark);
  const FrameResult with = Render(*prepared, Small(*formats::ParseHdrScheme("fp32")));
  const FrameResult without = Render(*dark, Small(*formats::ParseHdrScheme("fp32")));
  int changed = 0;
  for (size_t i = 0; i < with.exposed.pixels.size(); ++i)
    changed += with.exposed.pixels[i] != without.exposed.pixels[i];
  EXPECT_GT(changed, 0);
  EXPECT_LT(changed, static_cast<int>(with.exposed.pixels.size()) / 2);
}

// The transparent pass, checked against arithmetic written here. A pane's shader output does not depend on
// its alpha, so the frame with the pane at alpha 1 gives its colour s (SrcAlpha/InvSrcAlpha: s·1 + d·0), the
// frame without it the destination d, and at alpha 1/2 every pane pixel must be s·0.5 + d·0.5: in binary32
// for the fp32 reference (host blending, exact products by 1/2, one rounding), and for 16f (emulated)
// the 16f encode of that binary32 blend of s with the decoded 16f destination.
TEST(Frame, AlphaBlendedPaneIsSrcAlphaOverInvSrcAlpha) {
  auto with_pane = [](float alpha) {
    scenes::Scene scene = TestScene(false, true);
    scene.materials[2].base_color_factor.a = alpha;
    return scene;
  };
  const std::shared_ptr<const PreparedScene> opaque_pane = Prepare(with_pane(1.0f));
  const std::shared_ptr<const PreparedScene> half_pane = Prepare(with_pane(0.5f));
  const std::shared_ptr<const PreparedScene> no_pane = Prepare(TestScene(false, false));
  ASSERT_TRUE(opaque_pane && half_pane && no_pane);
  const FrameOptions fp32 = Small(*formats::ParseHdrScheme("fp32"));
  const FrameResult s = Render(*opaque_pane, fp32), d = Render(*no_pane, fp32), c = Render(*half_pane, fp32);
  const FrameOptions half16 = Small(*formats::ParseHdrScheme("16f"));
  const FrameResult d16 = Render(*no_pane, half16), c16 = Render(*half_pane, half16);
  int pane_pixels = 0;
  for (size_t i = 0; i < c.exposed.pixels.size(); i += 4) {
    bool covered = false;
    for (size_t k = 0; k < 3; ++k) covered = covered || s.exposed.pixels[i + k] != d.exposed.pixels[i + k];
    if (!covered) continue;
    ++pane_pixels;
    for (size_t k = 0; k < 3; ++k) {
      const float expected = s.exposed.pixels[i + k] * 0.5f + d.exposed.pixels[i + k] * 0.5f;
      ASSERT_EQ(Bits(c.exposed.pixels[i + k]), Bits(expected)) << "fp32 pixel " << i / 4 << " channel " << k;
      const float blended16 = s.exposed.pixels[i + k] * 0.5f + d16.exposed.pixels[i + k] * 0.5f;
      const float expected16 = formats::XenosHalf::Encode(blended16, formats::Fp16Range::kIeee65504,
                                                          formats::Fp16Rounding::kNearestEven)
                                   .ToFloat();
      ASSERT_EQ(Bits(c16.exposed.pixels[i + k]), Bits(expected16))
          << "16f pixel " << i / 4 << " channel " << k;
    }
  }
  EXPECT_GT(pane_pixels, 500);  // the pane covers a good part of the 96x64 frame
}

TEST(Frame, ErrorsAreValues) {
  const std::shared_ptr<const PreparedScene> prepared = Prepare(TestScene(false, false));
  ASSERT_TRUE(prepared);
  FrameOptions options = Small(*formats::ParseHdrScheme("7e3"));
  options.width_px = 0;
  EXPECT_FALSE(RenderFrame(*prepared, options));
  options.width_px = 9000;
  EXPECT_FALSE(RenderFrame(*prepared, options));
  scenes::Scene bad = TestScene(false, false);
  bad.environment.sun_direction = glm::dvec3(0.0);
  EXPECT_FALSE(PrepareScene(bad));
}

}  // namespace
}  // namespace xs::frame
