// Helpers shared by the texture-unit tests (texture_test.cpp, texture_filter_test.cpp): raw levels and
// little-endian byte packing, clamped point/linear samplers, a bit-exact texel check and a one-level fp32
// texture of red values. Test-only.
#pragma once

#include <gtest/gtest.h>

#include <array>
#include <cstdint>
#include <cstring>
#include <utility>
#include <vector>

#include "raster/texture.h"

namespace xs::raster::texture_test {

inline TextureLevel RawLevel(uint32_t w, uint32_t h, std::vector<uint8_t> bytes) {
  return {w, h, std::move(bytes)};
}

inline void PutLe32(std::vector<uint8_t>& out, uint32_t v) {
  for (int i = 0; i < 4; ++i) out.push_back(static_cast<uint8_t>(v >> (8 * i)));
}
inline void PutLe16(std::vector<uint8_t>& out, uint32_t v) {
  out.push_back(static_cast<uint8_t>(v));
  out.push_back(static_cast<uint8_t>(v >> 8));
}
inline uint32_t Bits(float f) {
  uint32_t u;
  std::memcpy(&u, &f, 4);
  return u;
}

inline SamplerState PointClamp() {
  SamplerState s;
  s.address_u = s.address_v = AddressMode::kClampToEdge;
  return s;
}
inline SamplerState LinearClamp() {
  SamplerState s = PointClamp();
  s.mag_filter = s.min_filter = TextureFilter::kLinear;
  return s;
}

inline void ExpectTexel(const formats::Float4& got, const std::array<float, 4>& want, const char* what) {
  for (int c = 0; c < 4; ++c)
    EXPECT_EQ(Bits(got[c]), Bits(want[c])) << what << " c" << c << " " << got[c] << " vs " << want[c];
}

// A one-level fp32 RGBA texture of R values (G = B = 0, A = 1).
inline Texture RedF32(uint32_t w, uint32_t h, const std::vector<float>& red) {
  std::vector<float> rgba;
  for (float r : red) rgba.insert(rgba.end(), {r, 0.0f, 0.0f, 1.0f});
  return MakeTexture2DFromF32(TextureFormat::k_32_32_32_32_FLOAT, rgba, w, h, false);
}

}  // namespace xs::raster::texture_test
