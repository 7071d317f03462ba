#include "scenes/studio_environment.h"

#include <algorithm>
#include <cmath>
#include <numbers>
#include "shaders_cpp/math/transcendentals_f64.h"

namespace xs::scenes {

double StudioRelativeLuminance(double x, double y, double z) {
  const double kx = -1.0, ky = 2.0, kz = 1.5, kn = std::sqrt(kx * kx + ky * ky + kz * kz);
  const double key = std::max(0.0, (x * kx + y * ky + z * kz) / kn);
  return 0.35 + 0.25 * (y + 1.0) + 6.0 * shaders::PowD(key, 16.0);
}

SceneEnvironment StudioEnvironment() {
  constexpr uint32_t kW = 256, kH = 128;
  auto map = std::make_shared<EnvironmentMapImage>();
  map->source = "studio (built-in)";
  map->layout = EnvironmentMapLayout::kEquirect;
  map->width_px = kW;
  map->height_px = kH;
  map->rgb.reserve(static_cast<size_t>(kW) * kH * 3);
  for (uint32_t py = 0; py < kH; ++py) {
    for (uint32_t px = 0; px < kW; ++px) {
      // sky_map.h's equirect: lambda = pi (1 - 2u), phi = pi (1/2 - v), d = (sin l cos p, sin p, cos l cos
      // p).
      const double u = (px + 0.5) / kW, v = (py + 0.5) / kH;
      const double lambda = std::numbers::pi * (1.0 - 2.0 * u), phi = std::numbers::pi * (0.5 - v);
      const double l = kStudioLuminance * StudioRelativeLuminance(shaders::SinD(lambda) * shaders::CosD(phi),
                                                                  shaders::SinD(phi),
                                                                  shaders::CosD(lambda) * shaders::CosD(phi));
      for (int c = 0; c < 3; ++c) map->rgb.push_back(static_cast<float>(l));
    }
  }
  SceneEnvironment env;
  env.kind = EnvironmentKind::kMap;
  env.map = std::move(map);
  env.sun_disk = false;
  env.sun_light = false;
  return env;
}

}  // namespace xs::scenes
