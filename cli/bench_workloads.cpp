#include "cli/bench_workloads.h"

#include <algorithm>
#include <array>
#include <cmath>

#if defined(__SSE2__)
#include <emmintrin.h>
#endif

#include "bake/area_specular_tables.h"
#include "shaders_cpp/pixel/bench_heavy_shader.h"
#include "shaders_cpp/pixel/layered_material_shader.h"

namespace xs::cli {
namespace {

constexpr uint32_t kWidth = 1152, kHeight = 640;
constexpr int kCellW = 4, kCellH = 5, kGridX = 288, kGridY = 128;

// Flat colour from a per-frame uniform.
class FlatShader final : public raster::PixelShader {
 public:
  raster::Vec4 color{};
  const raster::Vec4* UniformColor(int) const override { return &color; }
  void Shade(const raster::PixelInputs&, raster::PixelOutputs& out) const override {
    for (int c = 0; c < 4; ++c)
      for (int lane = 0; lane < raster::kBlockLanes; ++lane) out.color[0][c][lane] = color[c];
  }
};

// colour = interpolated (x/1152, y/640, 0.5) times a uniform (the shared case tris10_varying).
class VaryingShader final : public raster::PixelShader {
 public:
  raster::Vec4 color{};
  void Shade(const raster::PixelInputs& in, raster::PixelOutputs& out) const override {
    const raster::Vec4 k = color;  // a local copy: the compiler cannot prove `out` does not alias the member
#if defined(__SSE2__)
    // Four lanes at a time (GCC 12 turns the plain loops into shuffles); the same products.
    for (int c = 0; c < 3; ++c) {
      const __m128 kc = _mm_set1_ps(k[c]);
      for (int g = 0; g < raster::kBlockLanes; g += 4)
        _mm_store_ps(out.color[0][c] + g, _mm_mul_ps(_mm_load_ps(in.varyings[0][c] + g), kc));
    }
    const __m128 alpha = _mm_set1_ps(k[3]);
    for (int g = 0; g < raster::kBlockLanes; g += 4) _mm_store_ps(out.color[0][3] + g, alpha);
#else
    for (int c = 0; c < 3; ++c)
      for (int lane = 0; lane < raster::kBlockLanes; ++lane)
        out.color[0][c][lane] = in.varyings[0][c][lane] * k[c];
    for (int lane = 0; lane < raster::kBlockLanes; ++lane) out.color[0][3][lane] = k[3];
#endif
  }
};

}  // namespace

std::vector<BenchCase> AllBenchCases() {
  const double pixels = double{kWidth} * kHeight;
  const double tris = double{kGridX} * kGridY * 2.0;
  std::vector<BenchCase> cases;
  struct Target {
    const char* suffix;
    formats::ColorFormat format;
  };
  for (const Target& t : {Target{"rgba8", formats::ColorFormat::k_8_8_8_8},
                          Target{"7e3", formats::ColorFormat::k_2_10_10_10_FLOAT},
                          Target{"rgba16f", formats::ColorFormat::k_16_16_16_16_FLOAT}}) {
    const std::string s = t.suffix;
    const bool can_blend = formats::Traits(t.format).Blendable();
    if (s == "rgba8") cases.push_back({"frame_overhead_" + s, "tiny", t.format, false, 1.0, "us/frame"});
    cases.push_back({"fill_" + s, "fill", t.format, false, pixels, "Mpix/s"});
    if (can_blend) cases.push_back({"fill_" + s + "_blend", "fill", t.format, true, pixels, "Mpix/s"});
    if (s == "rgba8")
      cases.push_back({"fill_" + s + "_layers", "layers", t.format, false, pixels * 8, "Mpix/s"});
    cases.push_back({"tris10_" + s, "tris", t.format, false, tris, "Mtris/s"});
    if (s == "rgba8")
      cases.push_back({"tris10_varying_" + s, "tris_varying", t.format, false, tris, "Mtris/s"});
    cases.push_back({"heavy_" + s, "heavy", t.format, false, pixels, "Mpix/s"});
    if (can_blend) cases.push_back({"heavy_" + s + "_blend", "heavy", t.format, true, pixels, "Mpix/s"});
  }
  // The layered Halo 3 material (shaders_cpp/math/material.h) on the heavy case's plane: not one of the
  // shared llvmpipe cases.
  cases.push_back(
      {"material_layered_rgba8", "material", formats::ColorFormat::k_8_8_8_8, false, pixels, "Mpix/s"});
  return cases;
}

struct BenchScene::Impl {
  BenchCase bench_case;
  std::vector<std::array<float, 2>> positions;  // window px, GL orientation (y up), as the harness
  std::vector<uint32_t> indices;
  FlatShader flat;
  std::array<FlatShader, 8> layer_shaders;  // draws execute at EndPass: one shader object per layer
  VaryingShader varying;
  xs::shaders::BenchHeavyShader heavy;  // the heavy shader of the shared cases, on lanes
  // Scene "material": the layered material with a coarse area table baked once here.
  xs::shaders::AreaSpecularTables material_tables;
  xs::shaders::LayeredMaterialShader material;
};

namespace {

// Small SH environment (RH01's Grace Cathedral, as the heavy shader, at half level), the talk's 8 x 16 area
// table at a coarse quadrature, one point light, no textures, no cube map.
void SetUpMaterial(xs::shaders::AreaSpecularTables& tables, xs::shaders::LayeredMaterialShader& m) {
  tables = bake::BakeAreaSpecularTables(bake::kAreaSpecularTalkResolution, {64, 64});
  static const float kSh[9][3] = {
      {0.79f, 0.44f, 0.54f},    {0.39f, 0.35f, 0.60f},    {-0.34f, -0.18f, -0.27f},
      {-0.29f, -0.06f, 0.01f},  {-0.11f, -0.05f, -0.12f}, {-0.26f, -0.22f, -0.47f},
      {-0.16f, -0.09f, -0.15f}, {0.56f, 0.21f, 0.14f},    {0.21f, -0.05f, -0.30f}};
  for (std::size_t i = 0; i < 9; ++i) m.lighting.sh[i] = glm::vec3(kSh[i][0], kSh[i][1], kSh[i][2]) * 0.5f;
  m.lighting.area_tables = &tables;
  xs::shaders::PunctualLight light;
  light.position = glm::vec3(0.8f, 0.5f, 1.5f);
  light.intensity = 6.0f;
  m.lighting.lights.push_back(light);
  m.params.albedo = glm::vec3(0.8f, 0.55f, 0.35f);
  m.params.specular_coefficient = 0.5f;
  m.params.albedo_blend = 0.2f;
  m.params.roughness = 0.45f;
  m.params.area_specular.dominant_light = glm::normalize(glm::vec3(0.4f, 0.6f, 0.7f));
  m.eye = glm::vec3(0.0f, 0.0f, 3.0f);
}

}  // namespace

BenchScene::BenchScene(const BenchCase& bench_case) : impl_(std::make_unique<Impl>()) {
  impl_->bench_case = bench_case;
  if (bench_case.scene == "material") SetUpMaterial(impl_->material_tables, impl_->material);
  auto& p = impl_->positions;
  auto& idx = impl_->indices;
  if (bench_case.scene == "tiny") {
    p = {{0, 0}, {2, 0}, {2, 2}, {0, 0}, {2, 2}, {0, 2}};
  } else if (bench_case.scene == "tris" || bench_case.scene == "tris_varying") {
    const int vx = kGridX + 1, vy = kGridY + 1;
    for (int j = 0; j < vy; ++j)
      for (int i = 0; i < vx; ++i)
        p.push_back({static_cast<float>(i * kCellW), static_cast<float>(j * kCellH)});
    for (int j = 0; j < kGridY; ++j)
      for (int i = 0; i < kGridX; ++i) {
        const uint32_t a = static_cast<uint32_t>(j * vx + i), b = a + 1,
                       c = a + static_cast<uint32_t>(vx) + 1, d = a + static_cast<uint32_t>(vx);
        idx.insert(idx.end(), {a, b, c, a, c, d});
      }
  } else {  // full-screen quad
    p = {{0, 0},
         {float{kWidth}, 0},
         {float{kWidth}, float{kHeight}},
         {0, 0},
         {float{kWidth}, float{kHeight}},
         {0, float{kHeight}}};
  }
}
BenchScene::~BenchScene() = default;

raster::TargetSetup BenchScene::Targets() const {
  raster::TargetSetup setup;
  setup.width_px = kWidth;
  setup.height_px = kHeight;
  setup.colors.push_back({impl_->bench_case.format, 0});
  return setup;
}

void BenchScene::DrawFrame(raster::Renderer& renderer, unsigned f) {
  Impl& impl = *impl_;
  const BenchCase& bc = impl.bench_case;
  const float g = static_cast<float>(f & 255u) / 255.0f;
  const float alpha = bc.blend ? 0.5f : 1.0f;
  raster::DrawCall draw;
  draw.state.blend[0] = bc.blend ? raster::AlphaBlend() : raster::BlendState{};
  const auto* positions = &impl.positions;
  // Window px in GL orientation (y up) -> clip space; the bench uses OpenGL pixel centres (RendererOptions).
  draw.vertex_stage = [positions](uint32_t i, raster::VertexOutput& out) {
    const auto& q = (*positions)[i];
    const float ndc_x = q[0] * (2.0f / kWidth) - 1.0f, ndc_y = q[1] * (2.0f / kHeight) - 1.0f;
    out.position = {ndc_x, ndc_y, 0.0f, 1.0f};
    out.varyings[0] = {ndc_x * 1.8f, ndc_y, 0.0f, 1.0f};                // heavy: plane position (1.8u, v, 0)
    out.varyings[1] = {0.5f * ndc_x * 1.8f, 0.5f * ndc_y, 1.0f, 0.0f};  // heavy: normal (0.5x, 0.5y, 1)
  };
  draw.vertex_count = static_cast<uint32_t>(impl.positions.size());
  if (!impl.indices.empty()) draw.indices32 = impl.indices;
  if (bc.scene == "heavy") {
    impl.heavy.params.light_y = 0.5f + 0.001f * static_cast<float>(f & 7u);
    impl.heavy.params.alpha = alpha;
    draw.pixel_shader = &impl.heavy;
    draw.varying_count = 2;
  } else if (bc.scene == "material") {
    impl.material.lighting.lights[0].position.y = 0.5f + 0.001f * static_cast<float>(f & 7u);
    impl.material.alpha = alpha;
    draw.pixel_shader = &impl.material;
    draw.varying_count = xs::shaders::kLayeredMaterialVaryingCount;
    draw.vertex_stage = [positions](uint32_t i, raster::VertexOutput& out) {
      const auto& q = (*positions)[i];
      const float ndc_x = q[0] * (2.0f / kWidth) - 1.0f, ndc_y = q[1] * (2.0f / kHeight) - 1.0f;
      out.position = {ndc_x, ndc_y, 0.0f, 1.0f};
      out.varyings[0] = {ndc_x * 1.8f, ndc_y, 0.0f, 1.0f};                // plane position (1.8u, v, 0)
      out.varyings[1] = {0.5f * ndc_x * 1.8f, 0.5f * ndc_y, 1.0f, 0.0f};  // normal (0.5x, 0.5y, 1)
      out.varyings[2] = {q[0] * (1.0f / kWidth), q[1] * (1.0f / kHeight), 0.0f, 0.0f};  // uv
      out.varyings[3] = {1.0f, 1.0f, 1.0f, 0.0f};  // unshadowed PRT, unoccluded, sun visible
      out.varyings[4] = {0.0f, 0.0f, 0.0f, 0.0f};  // no tangent (no normal map either)
    };
  } else if (bc.scene == "tris_varying") {
    impl.varying.color = {1.0f, g, 1.0f, alpha};
    draw.pixel_shader = &impl.varying;
    draw.varying_count = 1;
    draw.vertex_stage = [positions](uint32_t i, raster::VertexOutput& out) {
      const auto& q = (*positions)[i];
      out.position = {q[0] * (2.0f / kWidth) - 1.0f, q[1] * (2.0f / kHeight) - 1.0f, 0.0f, 1.0f};
      out.varyings[0] = {q[0] * (1.0f / kWidth), q[1] * (1.0f / kHeight), 0.5f, 1.0f};
    };
  } else {
    impl.flat.color = {0.25f, g, 0.75f, alpha};
    draw.pixel_shader = &impl.flat;
    draw.varying_count = 0;
  }
  const int layers = bc.scene == "layers" ? 8 : 1;
  for (int l = 0; l < layers; ++l) {
    if (bc.scene == "layers") {
      impl.layer_shaders[l].color = {0.25f, g, static_cast<float>(l) / 8.0f, alpha};
      draw.pixel_shader = &impl.layer_shaders[l];
    }
    (void)renderer.Draw(draw);
  }
}

}  // namespace xs::cli
