#include "shaders_cpp/pixel/lightmap_sampling.h"

#include <algorithm>
#include <cmath>

namespace xs::shaders {

LightmapBilinearTaps LightmapBilinear(uint32_t width, uint32_t height, float u, float v) {
  LightmapBilinearTaps t;
  const auto axis = [](uint32_t size, float coord, uint32_t& i0, uint32_t& i1, float& f) {
    const float s = coord * static_cast<float>(size) - 0.5f;
    const float fl = std::isfinite(s) ? std::floor(s) : 0.0f;
    f = std::isfinite(s) ? s - fl : 0.0f;
    const int64_t last = static_cast<int64_t>(size) - 1;
    const int64_t base = static_cast<int64_t>(std::clamp(fl, -1.0f, static_cast<float>(size)));
    i0 = static_cast<uint32_t>(std::clamp<int64_t>(base, 0, last));
    i1 = static_cast<uint32_t>(std::clamp<int64_t>(base + 1, 0, last));
  };
  axis(width, u, t.x0, t.x1, t.fx);
  axis(height, v, t.y0, t.y1, t.fy);
  return t;
}

namespace {

float Bilinear(const std::vector<float>& c, uint32_t width, const LightmapBilinearTaps& t) {
  const float t00 = c[static_cast<size_t>(t.y0) * width + t.x0];
  const float t10 = c[static_cast<size_t>(t.y0) * width + t.x1];
  const float t01 = c[static_cast<size_t>(t.y1) * width + t.x0];
  const float t11 = c[static_cast<size_t>(t.y1) * width + t.x1];
  const float gx = 1.0f - t.fx, gy = 1.0f - t.fy;
  return (t00 * gx + t10 * t.fx) * gy + (t01 * gx + t11 * t.fx) * t.fy;
}

}  // namespace

MaterialLightmapTexel FloatLightmapPage::Sample(float u, float v) const {
  MaterialLightmapTexel out;
  out.full = full;
  if (width == 0 || height == 0) return out;
  const LightmapBilinearTaps t = LightmapBilinear(width, height, u, v);
  if (full) {
    for (size_t i = 0; i < 9; ++i)
      for (int c = 0; c < 3; ++c) out.sh9[i][c] = Bilinear(sh9[3 * i + static_cast<size_t>(c)], width, t);
    return out;
  }
  for (size_t i = 0; i < 4; ++i)
    for (int c = 0; c < 3; ++c)
      out.shipped.linear[i][c] = Bilinear(shipped[3 * i + static_cast<size_t>(c)], width, t);
  for (int c = 0; c < 3; ++c)
    out.shipped.dominant_intensity[c] = Bilinear(shipped[12 + static_cast<size_t>(c)], width, t);
  return out;
}

void LightmapPageSource::SampleBlock(const float* u, const float* v, uint32_t live,
                                     MaterialSurfaceBlock& block) const {
  for (int lane = 0; lane < kMaterialLanes; ++lane) {
    const bool on = (live >> lane) & 1u;
    block.SetLightmap(lane, on ? Sample(u[lane], v[lane]).shipped : LightmapTexelLinearDominantf{});
  }
}

void FloatLightmapPage::SampleBlock(const float* u, const float* v, uint32_t live,
                                    MaterialSurfaceBlock& block) const {
  for (int lane = 0; lane < kMaterialLanes; ++lane) {
    if (((live >> lane) & 1u) == 0 || width == 0 || height == 0) {
      block.SetLightmap(lane, LightmapTexelLinearDominantf{});
      continue;
    }
    const LightmapBilinearTaps t = LightmapBilinear(width, height, u[lane], v[lane]);
    for (size_t c = 0; c < 3; ++c) {
      for (size_t i = 0; i < 4; ++i)
        block.lightmap_linear[i][c][lane] = Bilinear(shipped[3 * i + c], width, t);
      block.lightmap_intensity[c][lane] = Bilinear(shipped[12 + c], width, t);
    }
  }
}

raster::SamplerState Dxt5LightmapPage::LightmapDxt5Sampler() {
  raster::SamplerState s;
  s.mag_filter = s.min_filter = raster::TextureFilter::kLinear;
  s.mip_filter = raster::MipFilter::kBaseMap;
  s.address_u = s.address_v = raster::AddressMode::kClampToEdge;
  return s;
}

MaterialLightmapTexel Dxt5LightmapPage::Sample(float u, float v) const {
  MaterialLightmapTexel out;
  out.shipped = SampleLightmapLinearDominant(map, sampler, u, v, 0.0f);
  return out;
}

}  // namespace xs::shaders
