// Sampling (texture.h "Sampling"): the reference path, which decodes the codes of every tap, and the same
// filter over a texture's decoded texels (decoded_texels.h) when they match it. Both give the same bits: the
// decoded texel is FetchTexel's value, addressing gives the same texel (AddressFast below), and the lerps
// are the same binary32 operations in the same order (texture.h), four components at a time.
#include <cstdio>
#include <cstdlib>

#include "raster/decoded_texels.h"
#include "raster/texture.h"
#include "raster/texture_check.h"

#if defined(__SSE2__)
#include <emmintrin.h>
#endif

namespace xs::raster {

namespace {

using texture_detail::Check;

}  // namespace

std::array<float, 4> FetchTexel(const Texture& texture, uint32_t face, uint32_t level, uint32_t x, uint32_t y,
                                bool defer_gamma) {
  const TextureLevel& l = texture.faces[face][level];
  Check(x < l.width_px && y < l.height_px, "texel inside the level", x, l.width_px);
  const TexelCodes codes = FetchTexelCodes(texture.format, l.bytes, l.width_px, x, y, texture.bc1_rounding);
  return DecodeTexelCodes(texture.format, codes, texture.signs, defer_gamma);
}

namespace {

using Value = std::array<float, 4>;

// --- Reference path: decode every tap
// ---------------------------------------------------------------------------

// One tap after addressing: the texel, or the border colour.
Value Tap(const Texture& texture, const SamplerState& sampler, uint32_t face, uint32_t level, int32_t i,
          int32_t j) {
  const TextureLevel& l = texture.faces[face][level];
  const auto x = AddressTexel(sampler.address_u, i, l.width_px);
  const auto y = AddressTexel(sampler.address_v, j, l.height_px);
  if (!x || !y) return sampler.border_color;
  return FetchTexel(texture, face, level, *x, *y, sampler.model.gamma_after_filter);
}

Value Lerp(const Value& a, const Value& b, float w) {
  Value out;
  for (int c = 0; c < 4; ++c) out[c] = a[c] + (b[c] - a[c]) * w;
  return out;
}

Value FilterLevel(const Texture& texture, const SamplerState& sampler, uint32_t face, uint32_t level,
                  TextureFilter filter, float u, float v) {
  const TextureLevel& l = texture.faces[face][level];
  if (filter == TextureFilter::kPoint) {
    return Tap(texture, sampler, face, level, PointTexelIndex(u, l.width_px),
               PointTexelIndex(v, l.height_px));
  }
  const LinearTaps tx = LinearTexelTaps(u, l.width_px, sampler.model.subtexel_bits);
  const LinearTaps ty = LinearTexelTaps(v, l.height_px, sampler.model.subtexel_bits);
  const Value t00 = Tap(texture, sampler, face, level, tx.i0, ty.i0);
  const Value t10 = Tap(texture, sampler, face, level, tx.i0 + 1, ty.i0);
  const Value t01 = Tap(texture, sampler, face, level, tx.i0, ty.i0 + 1);
  const Value t11 = Tap(texture, sampler, face, level, tx.i0 + 1, ty.i0 + 1);
  return Lerp(Lerp(t00, t10, tx.weight), Lerp(t01, t11, tx.weight), ty.weight);
}

// --- Decoded path
// ------------------------------------------------------------------------------------------

#if defined(__SSE2__)
using Vec = __m128;
Vec LoadTexel(const DecodedTexel& t) { return _mm_load_ps(t.c.data()); }
Vec MakeVec(float a, float b, float c, float d) { return _mm_setr_ps(a, b, c, d); }
Vec LoadValue(const Value& v) { return _mm_loadu_ps(v.data()); }
Vec Splat(float x) { return _mm_set1_ps(x); }
Vec LerpVec(Vec a, Vec b, Vec w) { return _mm_add_ps(a, _mm_mul_ps(_mm_sub_ps(b, a), w)); }
Vec MulVec(Vec a, Vec b) { return _mm_mul_ps(a, b); }
Value StoreValue(Vec v) {
  Value out;
  _mm_storeu_ps(out.data(), v);
  return out;
}
#else
using Vec = Value;
Vec LoadTexel(const DecodedTexel& t) { return t.c; }
Vec MakeVec(float a, float b, float c, float d) { return {a, b, c, d}; }
Vec LoadValue(const Value& v) { return v; }
Vec Splat(float x) { return {x, x, x, x}; }
Vec LerpVec(const Vec& a, const Vec& b, const Vec& w) { return Lerp(a, b, w[0]); }
Vec MulVec(const Vec& a, const Vec& b) {
  Vec out;
  for (int c = 0; c < 4; ++c) out[c] = a[c] * b[c];
  return out;
}
Value StoreValue(const Vec& v) { return v; }
#endif

// AddressTexel's texel, or -1 for the border: an index inside the level is itself under every mode; repeat
// on a power-of-two size is the low bits (i mod n of a two's-complement i); the rest go to AddressTexel.
int32_t AddressFast(AddressMode mode, int32_t i, uint32_t n) {
  if (static_cast<uint32_t>(i) < n) return i;
  if (mode == AddressMode::kRepeat && (n & (n - 1u)) == 0u)
    return static_cast<int32_t>(static_cast<uint32_t>(i) & (n - 1u));
  const std::optional<uint32_t> a = AddressTexel(mode, i, n);
  return a ? static_cast<int32_t>(*a) : -1;
}

// The two decoded forms, read by texel index.
struct ValueReader {
  const DecodedTexel* texels;
  Vec operator()(std::size_t i) const { return LoadTexel(texels[i]); }
};
struct CodeReader {
  const uint32_t* codes;
  const std::array<std::array<float, 256>, 4>* values;
  Vec operator()(std::size_t i) const {
    const uint32_t k = codes[i];
    const auto& t = *values;
    return MakeVec(t[0][k & 0xFFu], t[1][(k >> 8) & 0xFFu], t[2][(k >> 16) & 0xFFu], t[3][k >> 24]);
  }
};

// FilterLevel over decoded texels.
template <typename Reader>
Vec FilterDecodedWith(const Reader& read, uint32_t w, uint32_t h, const SamplerState& sampler,
                      TextureFilter filter, float u, float v) {
  const auto at = [&](int32_t x, int32_t y) {
    return x < 0 || y < 0 ? LoadValue(sampler.border_color)
                          : read(static_cast<std::size_t>(y) * w + static_cast<uint32_t>(x));
  };
  if (filter == TextureFilter::kPoint) {
    return at(AddressFast(sampler.address_u, PointTexelIndex(u, w), w),
              AddressFast(sampler.address_v, PointTexelIndex(v, h), h));
  }
  const LinearTaps tx = LinearTexelTaps(u, w, sampler.model.subtexel_bits);
  const LinearTaps ty = LinearTexelTaps(v, h, sampler.model.subtexel_bits);
  const int32_t x0 = AddressFast(sampler.address_u, tx.i0, w),
                x1 = AddressFast(sampler.address_u, tx.i0 + 1, w);
  const int32_t y0 = AddressFast(sampler.address_v, ty.i0, h),
                y1 = AddressFast(sampler.address_v, ty.i0 + 1, h);
  const Vec wx = Splat(tx.weight);
  const Vec top = LerpVec(at(x0, y0), at(x1, y0), wx);
  const Vec bottom = LerpVec(at(x0, y1), at(x1, y1), wx);
  return LerpVec(top, bottom, Splat(ty.weight));
}

Vec FilterDecoded(const DecodedTexels& decoded, const DecodedLevel& d, const SamplerState& sampler,
                  TextureFilter filter, float u, float v) {
  if (decoded.byte_codes) {
    return FilterDecodedWith(CodeReader{d.codes.data(), &decoded.code_values}, d.width_px, d.height_px,
                             sampler, filter, u, v);
  }
  return FilterDecodedWith(ValueReader{d.texels.data()}, d.width_px, d.height_px, sampler, filter, u, v);
}

// One level filtered, from the decoded texels when they match, else by the reference path.
Value FilterAnyLevel(const Texture& texture, const DecodedTexels* decoded, const SamplerState& sampler,
                     uint32_t face, uint32_t level, TextureFilter filter, float u, float v) {
  const DecodedLevel* d = decoded != nullptr ? DecodedLevelFor(*decoded, texture, face, level) : nullptr;
  if (d != nullptr) return StoreValue(FilterDecoded(*decoded, *d, sampler, filter, u, v));
  return FilterLevel(texture, sampler, face, level, filter, u, v);
}

// True if gamma_after_filter linearises output component c of this texture.
bool GammaAfterFilter(const Texture& texture, const SamplerState& sampler, int c) {
  return sampler.model.gamma_after_filter &&
         EffectiveSign(texture.format, texture.signs, c) == TextureSign::kGamma &&
         EffectiveKind(texture.format, c) == ComponentKind::kFixed;
}

formats::Float4 SampleFace(const Texture& texture, const DecodedTexels* decoded, const SamplerState& sampler,
                           uint32_t face, float u, float v, float lod) {
  const MipSelection mip = SelectMipLevels(sampler, lod, texture.LevelCount());
  const TextureFilter filter = mip.magnify ? sampler.mag_filter : sampler.min_filter;
  const float scale =
      formats::F32FromBits(static_cast<uint32_t>(127 + texture.exp_adjust) << 23);  // 2^exp_adjust, exact
  // Decoded path: the levels' tables, the lerp of the levels and the scale four components at a time.
  const DecodedLevel* d0 =
      decoded != nullptr ? DecodedLevelFor(*decoded, texture, face, mip.level0) : nullptr;
  const DecodedLevel* d1 =
      d0 != nullptr && mip.weight != 0.0f ? DecodedLevelFor(*decoded, texture, face, mip.level1) : d0;
  if (d0 != nullptr && d1 != nullptr && !sampler.model.gamma_after_filter) {
    Vec value = FilterDecoded(*decoded, *d0, sampler, filter, u, v);
    if (mip.weight != 0.0f)
      value = LerpVec(value, FilterDecoded(*decoded, *d1, sampler, filter, u, v), Splat(mip.weight));
    return StoreValue(MulVec(value, Splat(scale)));
  }
  Value value = FilterAnyLevel(texture, decoded, sampler, face, mip.level0, filter, u, v);
  if (mip.weight != 0.0f)
    value =
        Lerp(value, FilterAnyLevel(texture, decoded, sampler, face, mip.level1, filter, u, v), mip.weight);
  formats::Float4 out;
  for (int c = 0; c < 4; ++c) {
    float x = value[c];
    if (GammaAfterFilter(texture, sampler, c)) x = PwlGammaToLinearXeniaF32(x);
    out[c] = x * scale;
  }
  return out;
}

}  // namespace

formats::Float4 SampleLevel(const Texture& texture, const SamplerState& sampler, float u, float v,
                            float lod) {
  Check(texture.dimension == TextureDimension::k2D, "SampleLevel needs a 2D texture");
  return SampleFace(texture, MatchingDecodedTexels(texture, sampler.model.gamma_after_filter), sampler, 0, u,
                    v, lod);
}

formats::Float4 SampleCubeLevel(const Texture& texture, const SamplerState& sampler, float x, float y,
                                float z, float lod) {
  Check(texture.dimension == TextureDimension::kCube, "SampleCubeLevel needs a cube texture");
  const CubeFaceCoord c = SelectCubeFace(x, y, z);
  return SampleFace(texture, MatchingDecodedTexels(texture, sampler.model.gamma_after_filter), sampler,
                    static_cast<uint32_t>(c.face), c.u, c.v, lod);
}

void SampleQuad(const Texture& texture, const SamplerState& sampler, const float u[4], const float v[4],
                float bias, formats::Float4 out[4]) {
  Check(texture.dimension == TextureDimension::k2D, "SampleLevel needs a 2D texture");
  const DecodedTexels* decoded = MatchingDecodedTexels(texture, sampler.model.gamma_after_filter);
  float rho2[4], lod[4];
  for (int lane = 0; lane < 4; ++lane) {
    const QuadDerivativeLanes d = DerivativeLanes(sampler.model.derivatives, lane);
    rho2[lane] = FootprintSquared(u[d.x1] - u[d.x0], v[d.x1] - v[d.x0], u[d.y1] - u[d.y0], v[d.y1] - v[d.y0],
                                  texture.WidthPx(), texture.HeightPx());
  }
  LodFromRhoSquared4(rho2, lod);
  for (int lane = 0; lane < 4; ++lane)
    out[lane] = SampleFace(texture, decoded, sampler, 0, u[lane], v[lane], lod[lane] + bias);
}

void SampleCubeQuad(const Texture& texture, const SamplerState& sampler, const float x[4], const float y[4],
                    const float z[4], float bias, formats::Float4 out[4]) {
  Check(texture.dimension == TextureDimension::kCube, "SampleCubeLevel needs a cube texture");
  const DecodedTexels* decoded = MatchingDecodedTexels(texture, sampler.model.gamma_after_filter);
  const float* dirs[3] = {x, y, z};
  float rho2[4], lod[4];
  CubeFaceCoord own[4];
  for (int lane = 0; lane < 4; ++lane) {
    const QuadDerivativeLanes d = DerivativeLanes(sampler.model.derivatives, lane);
    // The face of the lane whose position the derivatives are taken at (lane itself for fine, 0 for coarse).
    const int at = sampler.model.derivatives == QuadDerivatives::kCoarse ? 0 : lane;
    const CubeFaceCoord c = SelectCubeFace(x[at], y[at], z[at]);
    const float ma = dirs[c.major_axis][at];
    const float abs_ma = ma < 0.0f ? -ma : ma;
    const float ma_sign = ma < 0.0f ? -1.0f : 1.0f;
    const float sc = c.s_sign * dirs[c.s_axis][at], tc = c.t_sign * dirs[c.t_axis][at];
    const float denominator = ma * ma;
    // Derivative of one face coordinate along lane pair (a -> b).
    const auto face_derivative = [&](int axis, float sign, float coordinate, int a, int b) {
      const float d_coord = sign * (dirs[axis][b] - dirs[axis][a]);
      const float d_abs_ma = ma_sign * (dirs[c.major_axis][b] - dirs[c.major_axis][a]);
      return 0.5f * ((d_coord * abs_ma - coordinate * d_abs_ma) / denominator);
    };
    const float du_dx = face_derivative(c.s_axis, c.s_sign, sc, d.x0, d.x1);
    const float dv_dx = face_derivative(c.t_axis, c.t_sign, tc, d.x0, d.x1);
    const float du_dy = face_derivative(c.s_axis, c.s_sign, sc, d.y0, d.y1);
    const float dv_dy = face_derivative(c.t_axis, c.t_sign, tc, d.y0, d.y1);
    rho2[lane] = FootprintSquared(du_dx, dv_dx, du_dy, dv_dy, texture.WidthPx(), texture.HeightPx());
    // The lane's own face (the same as c when the derivatives were taken at the lane).
    own[lane] = at == lane ? c : SelectCubeFace(x[lane], y[lane], z[lane]);
  }
  LodFromRhoSquared4(rho2, lod);
  for (int lane = 0; lane < 4; ++lane) {
    out[lane] = SampleFace(texture, decoded, sampler, static_cast<uint32_t>(own[lane].face), own[lane].u,
                           own[lane].v, lod[lane] + bias);
  }
}

}  // namespace xs::raster
