// Halo's compressed light-map pages (bake/lightmap/lightmap_compress.h): OpenImageIO's DDS reader (an
// independent decoder) reads every page file within one code of our Xenos decode, and the compressed form's
// exit radiance at each texel's normal is within its stated error of the floats', in dB and in stops.
#include "bake/lightmap/lightmap_compress.h"

#include <gtest/gtest.h>
#include <unistd.h>

#include <OpenImageIO/imagebuf.h>
#include <algorithm>
#include <array>
#include <cmath>
#include <filesystem>
#include <string>
#include <vector>

#include <glm/gtc/matrix_transform.hpp>

#include "bake/dxt/bc3_encoder.h"
#include "bake/lightmap/lightmap_files.h"
#include "scenes/mesh_builder.h"
#include "shaders_cpp/math/lightmap_decode.h"

namespace xs::bake {
namespace {

// A sun-lit floor with a box on it and 3 bounces under a Preetham sky: shadow edges, bounce gradients and
// a sky-lit shadow, the hard cases for 4×4 blocks.
struct Baked {
  std::unique_ptr<LightmapSession> session;
  LightmapResult result;
};

Baked BakeSunBox() {
  scenes::Scene scene;
  scene.source = "compress test";
  scene.environment.kind = scenes::EnvironmentKind::kPreetham;
  scene.environment.sun_direction = glm::normalize(glm::dvec3(0.3, 0.6, 0.7));
  scenes::SceneMaterial grey;
  grey.base_color_factor = glm::vec4(0.6f, 0.5f, 0.4f, 1.0f);
  grey.metallic_factor = 0.0f;
  scene.materials = {grey};
  scenes::MeshInstance floor, box;
  scenes::mesh::AppendGridQuad(floor,
                               scenes::mesh::MakeGridQuad(glm::vec3(-3, 0, -3), {0, 0, 6}, {6, 0, 0}, 0.5f),
                               scenes::mesh::PlanarUv{});
  scenes::mesh::AppendBox(box, glm::translate(glm::mat4(1.0f), glm::vec3(0.0f, 0.75f, 0.0f)),
                          glm::vec3(0.75f), 0.5f, 1.0f);
  int index = 0;
  for (scenes::MeshInstance* m : {&floor, &box}) {
    m->name = index == 0 ? "floor" : "box";
    m->material = 0;
    m->node = m->mesh = index++;
    m->primitive = 0;
    scene.meshes.push_back(std::move(*m));
  }
  LightmapOptions options;
  options.texels_per_meter = 8.0;
  options.samples = 16;
  core::Expected<std::unique_ptr<LightmapSession>> session = LightmapSession::Prepare(scene, options);
  EXPECT_TRUE(session) << (session ? "" : session.error().message);
  Baked b;
  b.session = std::move(session.value());
  b.result = FinishLightmap(b.session->Plan(), b.session->BakeShard(0, 1, {}));
  return b;
}

std::string TempDir() {
  const std::filesystem::path dir =
      std::filesystem::temp_directory_path() / ("xs_lightmap_compress_" + std::to_string(getpid()));
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  return dir.string();
}

TEST(LightmapCompress, OpenImageIoReadsEveryPageFileWithinOneCodeOfOurDecode) {
  const Baked b = BakeSunBox();
  ASSERT_EQ(b.result.pages.size(), 1u);
  const std::string dir = TempDir();
  ASSERT_TRUE(WriteCompressedLightmapPages(dir, b.result));
  const LightmapCompressedPage page = CompressLightmapPage(b.result.pages[0]);
  const int w = static_cast<int>(b.result.pages[0].width), h = static_cast<int>(b.result.pages[0].height);
  int max_difference = 0;
  std::array<int, 4> over_one{};
  for (int k = 0; k < kLightmapCompressedVectors; ++k) {
    for (const bool second : {false, true}) {
      const std::string path = dir + "/" + LightmapDdsFileName(0, k, second);
      OIIO::ImageBuf buf(path);
      ASSERT_TRUE(buf.read(0, 0, true, OIIO::TypeDesc::UINT8)) << buf.geterror();
      ASSERT_EQ(buf.spec().width, w);
      ASSERT_EQ(buf.spec().height, h);
      ASSERT_EQ(buf.nchannels(), 4);
      std::vector<uint8_t> pixels(static_cast<size_t>(w) * static_cast<size_t>(h) * 4);
      ASSERT_TRUE(buf.get_pixels(buf.roi(), OIIO::TypeDesc::UINT8, pixels.data()));
      const DdsBc3Image& image = second ? page.b[static_cast<size_t>(k)] : page.a[static_cast<size_t>(k)];
      const std::vector<formats::Rgba8> ours = DecodeBc3Image(image.blocks, w, h);
      for (size_t i = 0; i < ours.size(); ++i) {
        const int c[4] = {ours[i].r, ours[i].g, ours[i].b, ours[i].a};
        for (size_t ch = 0; ch < 4; ++ch) {
          const int d = std::abs(c[ch] - pixels[4 * i + ch]);
          max_difference = std::max(max_difference, d);
          if (d > 1) ++over_one[ch];
        }
      }
    }
  }
  std::printf("OpenImageIO vs the Xenos decode: max difference %d codes; > 1 in r %d, g %d, b %d, a %d\n",
              max_difference, over_one[0], over_one[1], over_one[2], over_one[3]);
  // OpenImageIO rounds the 1/3, 2/3 palette entries, the Xenos rule truncates (tests/bake/dxt/dds_file_test):
  // measured on these pages, at most 2 codes and only in green (6-bit endpoints, whose 8-bit expansion
  // spreads a rounding difference over 4 codes), 1 in red, blue and alpha.
  EXPECT_LE(max_difference, 2);
  EXPECT_EQ(over_one[0] + over_one[2] + over_one[3], 0);
  std::filesystem::remove_all(dir);
}

// The error of the compressed form, measured on the exit radiance E/π (LightmapExitRadiance, Halo's kHalo
// add-back) at each valid texel's normal, green channel, texel centres (the texels the block decoder gives,
// decoded by DecodeLuvw with the page's range constants), against the float shipped texel. Stated bounds:
// PSNR (peak = the page's largest E/π) at least 40 dB; in stops (|log2(E_dxt/E_float)| over texels with
// E_float at least 1/64 of the peak) a median under 0.05 and a 99th percentile under 0.3 stops. Measured
// values are printed (docs/bake.md).
TEST(LightmapCompress, CompressedFormIsWithinItsStatedErrorOfTheFloats) {
  const Baked b = BakeSunBox();
  const LightmapPageImage& page = b.result.pages[0];
  const LightmapCompressedPage compressed = CompressLightmapPage(page);
  const int w = static_cast<int>(page.width), h = static_cast<int>(page.height);
  std::array<std::vector<formats::Rgba8>, kLightmapCompressedVectors> a, bb;
  for (size_t k = 0; k < kLightmapCompressedVectors; ++k) {
    a[k] = DecodeBc3Image(compressed.a[k].blocks, w, h);
    bb[k] = DecodeBc3Image(compressed.b[k].blocks, w, h);
  }
  const auto f4 = [](const formats::Rgba8& t) { return glm::dvec4(t.r, t.g, t.b, t.a) / 255.0; };
  std::vector<double> floats, dxt;
  for (const LightmapPlanTexel& t : b.session->Plan().texels) {
    if (t.state != LightmapTexelState::kValid) continue;
    const size_t i = static_cast<size_t>(t.y) * page.width + t.x;
    shaders::LightmapTexelLinearDominant exact, decoded;
    for (size_t k = 0; k < kLightmapCompressedVectors; ++k) {
      glm::dvec3 c;
      for (int ch = 0; ch < 3; ++ch)
        c[ch] = k < 4 ? page.linear[3 * k + static_cast<size_t>(ch)][i]
                      : page.dominant[static_cast<size_t>(ch)][i];
      const glm::dvec3 d = shaders::DecodeLuvw(f4(a[k][i]), f4(bb[k][i]), double{compressed.range[k]});
      if (k < 4) {
        exact.linear[k] = c;
        decoded.linear[k] = d;
      } else {
        exact.dominant_intensity = c;
        decoded.dominant_intensity = d;
      }
    }
    const glm::dvec3 n(t.normal);
    floats.push_back(std::max(shaders::LightmapExitRadiance(exact, n).g, 0.0));
    dxt.push_back(std::max(shaders::LightmapExitRadiance(decoded, n).g, 0.0));
  }
  ASSERT_GT(floats.size(), 500u);
  const double peak = *std::max_element(floats.begin(), floats.end());
  double squared = 0.0;
  std::vector<double> stops;
  for (size_t i = 0; i < floats.size(); ++i) {
    squared += (dxt[i] - floats[i]) * (dxt[i] - floats[i]);
    if (floats[i] >= peak / 64.0) stops.push_back(std::abs(std::log2(std::max(dxt[i], 1e-30) / floats[i])));
  }
  const double psnr = 10.0 * std::log10(peak * peak / (squared / static_cast<double>(floats.size())));
  std::sort(stops.begin(), stops.end());
  const double median = stops[stops.size() / 2], p99 = stops[stops.size() * 99 / 100];
  std::printf("DXT5 light map vs floats: PSNR %.2f dB, stops median %.4f, p99 %.4f, max %.4f (%zu texels)\n",
              psnr, median, p99, stops.back(), stops.size());
  EXPECT_GE(psnr, 40.0);
  EXPECT_LT(median, 0.05);
  EXPECT_LT(p99, 0.3);
}

}  // namespace
}  // namespace xs::bake
