#include "scenes/builtin_textures.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <string>
#include <utility>
#include <vector>

#include <glm/glm.hpp>

#include "scenes/value_noise.h"
#include "shaders_cpp/math/transcendentals.h"

namespace xs::scenes::builtin_detail {
namespace {

uint8_t LinearToSrgbCode(float linear) {
  const float c = std::clamp(linear, 0.0f, 1.0f);
  const float encoded = c <= 0.0031308f ? 12.92f * c : 1.055f * shaders::Pow(c, 1.0f / 2.4f) - 0.055f;
  return static_cast<uint8_t>(std::lround(encoded * 255.0f));
}

uint8_t UnormCode(float value) {
  return static_cast<uint8_t>(std::lround(std::clamp(value, 0.0f, 1.0f) * 255.0f));
}

constexpr int kTexturePx = 256;

SceneImage MakeImage(std::string name) {
  SceneImage image;
  image.name = std::move(name);
  image.pixels.width = kTexturePx;
  image.pixels.height = kTexturePx;
  image.pixels.pixels.assign(size_t{kTexturePx} * kTexturePx * 4, 255);
  return image;
}

void PutPixel(SceneImage& image, int x, int y, uint8_t r, uint8_t g, uint8_t b, uint8_t a = 255) {
  const size_t i =
      (static_cast<size_t>(y) * static_cast<size_t>(image.pixels.width) + static_cast<size_t>(x)) * 4;
  image.pixels.pixels[i + 0] = r;
  image.pixels.pixels[i + 1] = g;
  image.pixels.pixels[i + 2] = b;
  image.pixels.pixels[i + 3] = a;
}

}  // namespace

SceneImage ConcreteAlbedo() {
  SceneImage image = MakeImage("concrete albedo (procedural)");
  const PeriodicFbm mottle_noise(101u, 8, 5, kTexturePx), stain_noise(202u, 2, 2, kTexturePx);
  for (int y = 0; y < kTexturePx; ++y) {
    for (int x = 0; x < kTexturePx; ++x) {
      const float mottle = mottle_noise(x, y);
      const float stain = stain_noise(x, y);
      const float grain = Hash01(305u, x, y) - 0.5f;
      float albedo = 0.34f * (1.0f + 0.45f * (mottle - 0.5f) + 0.12f * grain) * (0.85f + 0.25f * stain);
      if (Hash01(303u, x, y) < 0.025f) albedo *= 0.55f;
      if (Hash01(304u, x, y) < 0.01f) albedo *= 1.35f;
      PutPixel(image, x, y, LinearToSrgbCode(albedo * 1.02f), LinearToSrgbCode(albedo),
               LinearToSrgbCode(albedo * 0.95f));
    }
  }
  return image;
}

SceneImage TileAlbedo() {
  SceneImage image = MakeImage("floor tile albedo (procedural)");
  constexpr int kTile = 128;
  const PeriodicFbm warp_noise(406u, 4, 4, kTexturePx), grain_noise(407u, 32, 2, kTexturePx);
  for (int y = 0; y < kTexturePx; ++y) {
    for (int x = 0; x < kTexturePx; ++x) {
      const int tx = x % kTile, ty = y % kTile;
      const int edge = std::min(std::min(tx, kTile - 1 - tx), std::min(ty, kTile - 1 - ty));
      glm::vec3 linear;
      if (edge < 3) {
        linear = glm::vec3(0.16f, 0.155f, 0.15f);
      } else {
        const float shade = 0.8f + 0.4f * Hash01(405u, x / kTile, y / kTile);
        const float warp = warp_noise(x, y);
        const float vein =
            shaders::Pow(std::abs(shaders::Sin(0.045f * static_cast<float>(x + y) + 9.0f * warp)), 24.0f);
        const float grain = grain_noise(x, y);
        linear =
            shade * (glm::vec3(0.045f, 0.05f, 0.055f) * (0.85f + 0.3f * grain) + vein * glm::vec3(0.12f));
      }
      PutPixel(image, x, y, LinearToSrgbCode(linear.r), LinearToSrgbCode(linear.g),
               LinearToSrgbCode(linear.b));
    }
  }
  return image;
}

namespace {

// Distance in pixels from (x, y) to the nearest joint of the 128 px panel grid.
int PanelEdgeDistance(int x, int y) {
  constexpr int kPanel = 128;
  const int tx = x % kPanel, ty = y % kPanel;
  return std::min(std::min(tx, kPanel - tx), std::min(ty, kPanel - ty));
}

}  // namespace

float PanelHeight(int x, int y) {
  x = ((x % kTexturePx) + kTexturePx) % kTexturePx;
  y = ((y % kTexturePx) + kTexturePx) % kTexturePx;
  const int d = PanelEdgeDistance(x, y);
  float h = d < 2 ? -1.0f : d < 6 ? -1.0f + static_cast<float>(d - 2) / 4.0f : 0.0f;
  constexpr int kPanel = 128, kInset = 12, kPitch = 32;
  const int tx = x % kPanel, ty = y % kPanel;
  for (int line : {kInset, kPanel - kInset}) {
    for (int along = kInset; along <= kPanel - kInset; along += kPitch) {
      for (const auto& [cx, cy] : {std::pair{line, along}, std::pair{along, line}}) {
        const float r2 = static_cast<float>((tx - cx) * (tx - cx) + (ty - cy) * (ty - cy));
        if (r2 < 16.0f) h = std::max(h, 0.6f * (1.0f - r2 / 16.0f));
      }
    }
  }
  return h;
}

SceneImage PanelNormal() {
  SceneImage image = MakeImage("metal panel normal (procedural)");
  constexpr float kSlope = 0.45f;
  // The height field once per pixel (PanelHeight wraps, so the neighbours are the wrapped entries).
  std::vector<float> heights(size_t{kTexturePx} * kTexturePx);
  for (int y = 0; y < kTexturePx; ++y)
    for (int x = 0; x < kTexturePx; ++x) heights[static_cast<size_t>(y) * kTexturePx + x] = PanelHeight(x, y);
  const auto height = [&](int x, int y) {
    x = (x + kTexturePx) % kTexturePx;
    y = (y + kTexturePx) % kTexturePx;
    return heights[static_cast<size_t>(y) * kTexturePx + static_cast<size_t>(x)];
  };
  for (int y = 0; y < kTexturePx; ++y) {
    for (int x = 0; x < kTexturePx; ++x) {
      const float dhdx = 0.5f * (height(x + 1, y) - height(x - 1, y));
      const float dhdy = 0.5f * (height(x, y + 1) - height(x, y - 1));
      const glm::vec3 n = glm::normalize(glm::vec3(-kSlope * dhdx, kSlope * dhdy, 1.0f));
      PutPixel(image, x, y, UnormCode(n.x * 0.5f + 0.5f), UnormCode(n.y * 0.5f + 0.5f),
               UnormCode(n.z * 0.5f + 0.5f));
    }
  }
  return image;
}

SceneImage PanelMetalRoughness() {
  SceneImage image = MakeImage("metal panel metallic-roughness (procedural)");
  const PeriodicFbm blotch_noise(509u, 4, 4, kTexturePx), wear_noise(511u, 16, 3, kTexturePx);
  const PeriodicValueNoise streak_noise(510u, 64, kTexturePx);
  for (int y = 0; y < kTexturePx; ++y) {
    for (int x = 0; x < kTexturePx; ++x) {
      const float blotch = blotch_noise(x, y);
      const float streak = streak_noise(x, y / 16) - 0.5f;
      const float wear = wear_noise(x, y);
      float roughness = 0.22f + 0.14f * blotch + 0.05f * streak;
      float metallic = 0.0f;
      const int d = PanelEdgeDistance(x, y);
      if ((d >= 2 && d < 6) || PanelHeight(x, y) > 0.05f || wear > 0.74f) {
        roughness = 0.15f;
        metallic = 1.0f;
      } else if (d < 2) {
        roughness = 0.6f;  // grime in the groove
      }
      PutPixel(image, x, y, 255, UnormCode(roughness), UnormCode(metallic));
    }
  }
  return image;
}

}  // namespace xs::scenes::builtin_detail
