// The built-in scenes' procedural textures (scenes/builtin_textures.h) build their value-noise lattices once
// per octave into tables and the panel height field once per pixel; this test keeps the spec-literal form
// (one splitmix64 hash per lattice corner per pixel, the height evaluated per tap, as the textures were first
// written) and compares every byte of the four images. Also MeanLinearColor
// (its 256-code decode table) against the per-pixel decode, and IsBuiltinScene against MakeBuiltinScene.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <string>
#include <utility>
#include <vector>

#include <glm/glm.hpp>

#include "scenes/builtin_assembly.h"
#include "scenes/builtin_scenes.h"
#include "scenes/builtin_textures.h"
#include "shaders_cpp/math/transcendentals.h"
#include "shaders_cpp/math/transcendentals_f64.h"

namespace xs::scenes::builtin_detail {
namespace {

// --- The reference: noise hashed per pixel -----------------------------------------------------------------

uint64_t SplitMix64(uint64_t x) {
  x += 0x9E3779B97F4A7C15ull;
  x = (x ^ (x >> 30)) * 0xBF58476D1CE4E5B9ull;
  x = (x ^ (x >> 27)) * 0x94D049BB133111EBull;
  return x ^ (x >> 31);
}

float Hash01(uint32_t seed, int x, int y) {
  const uint64_t key = (uint64_t{seed} << 40) ^ (uint64_t{static_cast<uint32_t>(x)} << 20) ^
                       uint64_t { static_cast<uint32_t>(y) };
  return static_cast<float>(SplitMix64(key) >> 40) / static_cast<float>(uint64_t{1} << 24);
}

float NoiseAt(uint32_t seed, int period, int size, int px, int py) {
  const float fx = static_cast<float>(px) * static_cast<float>(period) / static_cast<float>(size);
  const float fy = static_cast<float>(py) * static_cast<float>(period) / static_cast<float>(size);
  const int x0 = static_cast<int>(std::floor(fx)), y0 = static_cast<int>(std::floor(fy));
  const float tx = fx - static_cast<float>(x0), ty = fy - static_cast<float>(y0);
  const float sx = tx * tx * (3.0f - 2.0f * tx), sy = ty * ty * (3.0f - 2.0f * ty);
  const auto at = [&](int x, int y) {
    return Hash01(seed, ((x % period) + period) % period, ((y % period) + period) % period);
  };
  const float a = at(x0, y0) + (at(x0 + 1, y0) - at(x0, y0)) * sx;
  const float b = at(x0, y0 + 1) + (at(x0 + 1, y0 + 1) - at(x0, y0 + 1)) * sx;
  return a + (b - a) * sy;
}

float FbmAt(uint32_t seed, int base_period, int octaves, int size, int px, int py) {
  float sum = 0.0f, weight = 0.0f, amplitude = 1.0f;
  int period = base_period;
  for (int o = 0; o < octaves; ++o) {
    sum += amplitude * NoiseAt(seed + static_cast<uint32_t>(o) * 7919u, period, size, px, py);
    weight += amplitude;
    amplitude *= 0.5f;
    period *= 2;
  }
  return sum / weight;
}

uint8_t SrgbCode(float linear) {
  const float c = std::clamp(linear, 0.0f, 1.0f);
  const float encoded = c <= 0.0031308f ? 12.92f * c : 1.055f * shaders::Pow(c, 1.0f / 2.4f) - 0.055f;
  return static_cast<uint8_t>(std::lround(encoded * 255.0f));
}

uint8_t Unorm(float value) {
  return static_cast<uint8_t>(std::lround(std::clamp(value, 0.0f, 1.0f) * 255.0f));
}

constexpr int kPx = 256;

std::vector<uint8_t> Blank() { return std::vector<uint8_t>(size_t{kPx} * kPx * 4, 255); }

void Put(std::vector<uint8_t>& px, int x, int y, uint8_t r, uint8_t g, uint8_t b) {
  const size_t i = (static_cast<size_t>(y) * kPx + static_cast<size_t>(x)) * 4;
  px[i] = r;
  px[i + 1] = g;
  px[i + 2] = b;
  px[i + 3] = 255;
}

std::vector<uint8_t> ReferenceConcrete() {
  std::vector<uint8_t> px = Blank();
  for (int y = 0; y < kPx; ++y)
    for (int x = 0; x < kPx; ++x) {
      const float mottle = FbmAt(101u, 8, 5, kPx, x, y);
      const float stain = FbmAt(202u, 2, 2, kPx, x, y);
      const float grain = Hash01(305u, x, y) - 0.5f;
      float albedo = 0.34f * (1.0f + 0.45f * (mottle - 0.5f) + 0.12f * grain) * (0.85f + 0.25f * stain);
      if (Hash01(303u, x, y) < 0.025f) albedo *= 0.55f;
      if (Hash01(304u, x, y) < 0.01f) albedo *= 1.35f;
      Put(px, x, y, SrgbCode(albedo * 1.02f), SrgbCode(albedo), SrgbCode(albedo * 0.95f));
    }
  return px;
}

std::vector<uint8_t> ReferenceTile() {
  std::vector<uint8_t> px = Blank();
  constexpr int kTile = 128;
  for (int y = 0; y < kPx; ++y)
    for (int x = 0; x < kPx; ++x) {
      const int tx = x % kTile, ty = y % kTile;
      const int edge = std::min(std::min(tx, kTile - 1 - tx), std::min(ty, kTile - 1 - ty));
      glm::vec3 linear;
      if (edge < 3) {
        linear = glm::vec3(0.16f, 0.155f, 0.15f);
      } else {
        const float shade = 0.8f + 0.4f * Hash01(405u, x / kTile, y / kTile);
        const float warp = FbmAt(406u, 4, 4, kPx, x, y);
        const float vein =
            shaders::Pow(std::abs(shaders::Sin(0.045f * static_cast<float>(x + y) + 9.0f * warp)), 24.0f);
        const float grain = FbmAt(407u, 32, 2, kPx, x, y);
        linear =
            shade * (glm::vec3(0.045f, 0.05f, 0.055f) * (0.85f + 0.3f * grain) + vein * glm::vec3(0.12f));
      }
      Put(px, x, y, SrgbCode(linear.r), SrgbCode(linear.g), SrgbCode(linear.b));
    }
  return px;
}

int EdgeDistance(int x, int y) {
  const int tx = x % 128, ty = y % 128;
  return std::min(std::min(tx, 128 - tx), std::min(ty, 128 - ty));
}

float Height(int x, int y) {
  x = ((x % kPx) + kPx) % kPx;
  y = ((y % kPx) + kPx) % kPx;
  const int d = EdgeDistance(x, y);
  float h = d < 2 ? -1.0f : d < 6 ? -1.0f + static_cast<float>(d - 2) / 4.0f : 0.0f;
  const int tx = x % 128, ty = y % 128;
  for (int line : {12, 116})
    for (int along = 12; along <= 116; along += 32)
      for (const auto& [cx, cy] : {std::pair{line, along}, std::pair{along, line}}) {
        const float r2 = static_cast<float>((tx - cx) * (tx - cx) + (ty - cy) * (ty - cy));
        if (r2 < 16.0f) h = std::max(h, 0.6f * (1.0f - r2 / 16.0f));
      }
  return h;
}

std::vector<uint8_t> ReferenceMetalRoughness() {
  std::vector<uint8_t> px = Blank();
  for (int y = 0; y < kPx; ++y)
    for (int x = 0; x < kPx; ++x) {
      const float blotch = FbmAt(509u, 4, 4, kPx, x, y);
      const float streak = NoiseAt(510u, 64, kPx, x, y / 16) - 0.5f;
      const float wear = FbmAt(511u, 16, 3, kPx, x, y);
      float roughness = 0.22f + 0.14f * blotch + 0.05f * streak;
      float metallic = 0.0f;
      const int d = EdgeDistance(x, y);
      if ((d >= 2 && d < 6) || Height(x, y) > 0.05f || wear > 0.74f) {
        roughness = 0.15f;
        metallic = 1.0f;
      } else if (d < 2) {
        roughness = 0.6f;
      }
      Put(px, x, y, 255, Unorm(roughness), Unorm(metallic));
    }
  return px;
}

std::vector<uint8_t> ReferencePanelNormal() {
  std::vector<uint8_t> px = Blank();
  for (int y = 0; y < kPx; ++y)
    for (int x = 0; x < kPx; ++x) {
      const float dhdx = 0.5f * (Height(x + 1, y) - Height(x - 1, y));
      const float dhdy = 0.5f * (Height(x, y + 1) - Height(x, y - 1));
      const glm::vec3 n = glm::normalize(glm::vec3(-0.45f * dhdx, 0.45f * dhdy, 1.0f));
      Put(px, x, y, Unorm(n.x * 0.5f + 0.5f), Unorm(n.y * 0.5f + 0.5f), Unorm(n.z * 0.5f + 0.5f));
    }
  return px;
}

// --- The tests ---------------------------------------------------------------------------------------------

void ExpectSameImage(const SceneImage& image, const std::vector<uint8_t>& reference) {
  ASSERT_EQ(image.pixels.width, kPx) << image.name;
  ASSERT_EQ(image.pixels.height, kPx) << image.name;
  ASSERT_EQ(image.pixels.pixels.size(), reference.size()) << image.name;
  size_t differing = 0;
  for (size_t i = 0; i < reference.size(); ++i) differing += image.pixels.pixels[i] != reference[i] ? 1 : 0;
  EXPECT_EQ(differing, 0u) << image.name;
}

TEST(BuiltinTextures, TexturesEqualThePerPixelReferenceByteForByte) {
  ExpectSameImage(ConcreteAlbedo(), ReferenceConcrete());
  ExpectSameImage(TileAlbedo(), ReferenceTile());
  ExpectSameImage(PanelMetalRoughness(), ReferenceMetalRoughness());
  ExpectSameImage(PanelNormal(), ReferencePanelNormal());
}

TEST(BuiltinTextures, MeanLinearColorEqualsThePerPixelDecode) {
  for (const SceneImage& image : {ConcreteAlbedo(), TileAlbedo()}) {
    glm::dvec3 sum(0.0);
    const std::vector<uint8_t>& px = image.pixels.pixels;
    for (size_t i = 0; i < px.size(); i += 4)
      for (int c = 0; c < 3; ++c) {
        const double e = px[i + static_cast<size_t>(c)] / 255.0;
        sum[c] += e <= 0.04045 ? e / 12.92 : shaders::PowD((e + 0.055) / 1.055, 2.4);
      }
    const glm::vec3 expected(sum / static_cast<double>(px.size() / 4));
    const glm::vec3 mean = MeanLinearColor(image);
    for (int c = 0; c < 3; ++c) EXPECT_EQ(mean[c], expected[c]) << image.name << " channel " << c;
  }
}

TEST(BuiltinScenesNames, IsBuiltinSceneAgreesWithMakeBuiltinScene) {
  for (const char* name : {"hangar", "outdoor", "stops", "", "Hangar", "hangar.gltf", "nowhere", "stop"})
    EXPECT_EQ(IsBuiltinScene(name), MakeBuiltinScene(name).has_value()) << name;
}

}  // namespace
}  // namespace xs::scenes::builtin_detail
