// Resolve ("copy"): one rectangle of a render target copied out of EDRAM into a texture, with sample
// selection, MSAA averaging, exponent bias, R/B swap, format conversion and endian swap, then an optional
// raw-bit clear of the source rectangle. Owns: the RB_COPY_CONTROL / RB_COPY_DEST_INFO settings, the
// conversion pipeline and its order of operations, the resolved image and its hand-over to the texture unit.
// Does not own: the EDRAM copy-out (renderer.h SurfaceImage is the input), the RT codecs (rt_pixel_codec.h),
// the tiled destination addressing (XGAddress2DTiledOffset: not modelled, the result is a linear rectangle).
//
// Pipeline per destination texel (docs/evidence/xenos.md §4.4; Xenia shaders/resolve.xesli
// XeResolveLoad*Colors, pixel_formats.xesli XePack*, draw_util.cc GetResolveInfo /
// ResolveInfo::GetCopyShader):
//  1. fetch the samples the sanitized selection names and decode each from the RT format to f32;
//  2. sum them in f32 in sample order, ((s0 + s1) + s2) + s3;
//  3. multiply once by factor = 2^exp_bias * 0.5 (two samples) or * 0.5 * 0.5 (four): the 1/2 or 1/4 is
//     folded into the bias factor as Xenia does (`exp_bias *= 0.5f`), so there is one rounding-free power-of-
//     two scale after the sum (exact unless the result over- or underflows);
//  4. optional R/B swap of the four f32 channels; pack to the destination; Endian128 swap of each dword.
// Bitwise path (step 5 of §4.4): single sample, bias 0 and an equivalent destination copy the sample's bits
// (R/B swap on the bits); depth is always copied this way (bias forced 0, selection sanitized to one sample).
#pragma once

#include <array>
#include <cstdint>
#include <optional>
#include <vector>

#include "core/expected.h"
#include "core/image_io.h"
#include "raster/renderer.h"
#include "raster/texture.h"
#include "xenos_formats/color_format.h"
#include "xenos_formats/edram.h"
#include "xenos_formats/hardware_unknowns.h"
#include "xenos_formats/rt_pixel_codec.h"

namespace xs::raster {

// RB_COPY_CONTROL.copy_sample_select (bits 4-6), Xenia xenos.h CopySampleSelect. 7 is not a valid code.
enum class CopySampleSelect : uint8_t { k0 = 0, k1 = 1, k2 = 2, k3 = 3, k01 = 4, k23 = 5, k0123 = 6 };

// Xenia draw_util.cc SanitizeCopySampleSelect: 4x: codes above k0123 -> k0123; 2x: k2 -> k0, k3 -> k1,
// anything above k01 -> k01; 1x: always k0. Depth is never averaged: k01 / k0123 -> k0, k23 -> k2.
constexpr CopySampleSelect SanitizeCopySampleSelect(CopySampleSelect select, formats::MsaaSamples msaa,
                                                    bool is_depth) {
  using S = CopySampleSelect;
  if (msaa == formats::MsaaSamples::k1x) return S::k0;
  if (msaa == formats::MsaaSamples::k2x) {
    if (select == S::k2) return S::k0;
    if (select == S::k3) return S::k1;
    if (select > S::k01) select = S::k01;
    return is_depth && select == S::k01 ? S::k0 : select;
  }
  if (select > S::k0123) select = S::k0123;
  if (is_depth && (select == S::k01 || select == S::k0123)) return S::k0;
  if (is_depth && select == S::k23) return S::k2;
  return select;
}
constexpr uint32_t FirstSelectedSample(CopySampleSelect select) {
  const auto code = static_cast<uint32_t>(select);
  return code <= 3u ? code : (select == CopySampleSelect::k23 ? 2u : 0u);
}
constexpr uint32_t SelectedSampleCount(CopySampleSelect select) {
  return select == CopySampleSelect::k0123 ? 4u : (select >= CopySampleSelect::k01 ? 2u : 1u);
}

// 2^exp_bias with the averaging weight folded in, as Xenia's resolve.xesli builds it: the bias as f32 bits
// ((bias << 23) + bits(1.0)), then `*= 0.5f` once per averaging level. Exact for bias in [-32, 31].
constexpr float ExpBiasFactor(int32_t exp_bias, uint32_t averaged_samples) {
  float factor = formats::F32FromBits(static_cast<uint32_t>(exp_bias + 127) << 23);
  if (averaged_samples >= 2u) factor *= 0.5f;
  if (averaged_samples >= 4u) factor *= 0.5f;
  return factor;
}

// RB_COPY_CONTROL.copy_command (bits 20-21), Xenia xenos.h CopyCommand.
enum class CopyCommand : uint8_t { kRaw = 0, kConvert = 1, kConstantOne = 2, kNull = 3 };

// RB_COPY_DEST_INFO.copy_dest_format: the texture-format numbering (Xenia xenos.h ColorFormat, the subset
// of TextureFormat a resolve writes). k_16_16 / k_16_16_16_16 are written as UNORM16 ("Resolve writes
// unsigned data for fixed-point formats", xenos.h; XePackR16G16UNorm). k_24_8 / k_24_8_FLOAT are what a
// depth resolve writes whatever the register says (GetResolveInfo: D3D9 programs k_8_8_8_8 for depth).
enum class CopyDestFormat : uint8_t {
  k_8_8_8_8 = 6,
  k_2_10_10_10 = 7,
  k_24_8 = 22,
  k_24_8_FLOAT = 23,
  k_16_16 = 25,
  k_16_16_16_16 = 26,
  k_16_16_FLOAT = 31,
  k_16_16_16_16_FLOAT = 32,
  k_32_FLOAT = 36,
  k_32_32_FLOAT = 37,
  k_32_32_32_32_FLOAT = 38,
};
const char* CopyDestFormatName(CopyDestFormat format);
uint32_t DestWordsPerTexel(CopyDestFormat format);  // 1, 2 or 4 dwords

// RB_COPY_DEST_INFO.copy_dest_endian (Xenia xenos.h Endian128), the per-dword subset: k8in64 and k8in128 are
// not modelled. Same numbering as TextureEndian, whose swap a fetch of the resolved texture undoes.
enum class Endian128 : uint8_t { kNone = 0, k8in16 = 1, k8in32 = 2, k16in32 = 3 };
constexpr uint32_t EndianSwap32(uint32_t word, Endian128 endian) {
  switch (endian) {
    case Endian128::kNone:
      return word;
    case Endian128::k8in16:
      return ((word & 0x00FF00FFu) << 8) | ((word >> 8) & 0x00FF00FFu);
    case Endian128::k8in32:
      return (word << 24) | ((word & 0xFF00u) << 8) | ((word >> 8) & 0xFF00u) | (word >> 24);
    case Endian128::k16in32:
      return (word << 16) | (word >> 16);
  }
  return word;
}

// Xenia xenos.h IsColorResolveFormatBitwiseEquivalent (8888 and 8888_GAMMA -> 8888; 2_10_10_10 and
// AS_10_10_10_10 -> 2_10_10_10; 16_16_FLOAT, 16_16_16_16_FLOAT, 32_FLOAT, 32_32_FLOAT -> themselves; never
// 7e3), plus 7e3 -> k_2_10_10_10 when `float7e3_as_2_10_10_10_bits` (Float7e3To2_10_10_10::kRawBits).
bool IsColorResolveFormatBitwiseEquivalent(formats::ColorFormat rt, CopyDestFormat dest,
                                           bool float7e3_as_2_10_10_10_bits);

constexpr uint32_t kResolveAlignmentPx = 8;  // Xenia xenos.h kResolveAlignmentPixels
constexpr uint32_t kDepthCopySource = 4;     // RB_COPY_CONTROL.copy_src_select: 0-3 colour, 4 = depth

struct PixelRect {
  uint32_t x_px = 0, y_px = 0, width_px = 0, height_px = 0;
  friend bool operator==(const PixelRect&, const PixelRect&) = default;
};

// Raw bit patterns, no conversion (resolve_clear_*.xesli). 64bpp colour: `color_bits.lo` = RB_COLOR_CLEAR
// into the low dword and `color_bits.hi` = RB_COLOR_CLEAR_LO into the high dword, Xenia's assignment
// (ResolveInfo::GetColorClearShaderConstants, itself marked "TODO: Check which 32-bit portion is in which
// register"). Depth/stencil: RB_DEPTH_CLEAR = (depth24 << 8) | stencil.
struct ResolveClear {
  bool color = false;  // RB_COPY_CONTROL.color_clear_enable; only when the copy source is a colour target
  formats::PackedPixel color_bits;
  bool depth = false;  // depth_clear_enable; clears the depth surface whatever the copy source
  uint32_t depth_bits = 0;
};

struct ResolveParams {
  uint32_t source = 0;  // copy_src_select: colour target 0-3, or kDepthCopySource
  PixelRect rect;       // in pixels of the source surface; see RectAlignment
  CopySampleSelect sample_select = CopySampleSelect::k0;
  int32_t exp_bias = 0;  // RB_COPY_DEST_INFO.copy_dest_exp_bias, signed 6 bits: -32..31; ignored for depth
  bool swap_red_blue = false;                              // copy_dest_swap; ignored for depth
  CopyDestFormat dest_format = CopyDestFormat::k_8_8_8_8;  // ignored for depth (k_24_8 / k_24_8_FLOAT)
  Endian128 dest_endian = Endian128::kNone;
  CopyCommand copy_command = CopyCommand::kConvert;
  ResolveClear clear;
};

// The rectangle rule. kExpandTo8 (default): Xenia GetResolveInfo, which force-aligns outward to 8 px
// ("D3D9 expands to the right/bottom"; 4D5307E6 resolves 24x16 for an 18x10 texture). kRequire8: reject a
// rectangle whose edges are not multiples of 8. Either way the rectangle is then clipped to the surface: a
// SurfaceImage holds only the surface's pixels, while the console would read the EDRAM tile padding there.
enum class RectAlignment : uint8_t { kExpandTo8, kRequire8 };

// Averaging of k_8_8_8_8_GAMMA samples: [unknown] on hardware. kGammaSpace (default): Xenia, which decodes
// the gamma bytes as unorm and averages them as they are ("TODO(Triang3l): Gamma-correct resolve").
// kLinear: RGB decoded through the PWL table, averaged and biased in linear, then PWL-encoded back to an
// 8-bit gamma code G (truncating encode) and carried on as G / 255, so every destination gets gamma-space
// values as under kGammaSpace. Alpha is linear in both. Single-sample results are the same in both.
enum class GammaResolveAveraging : uint8_t { kGammaSpace, kLinear };

// What copy_command = kRaw means: [unknown]; Xenia treats raw like convert (kXeniaRawIsConvert, default).
// kRawCopiesBits: kRaw bypasses the converter: the first sample of the selection is copied bit for bit (no
// averaging, no bias, no conversion; R/B swap still on the bits), and source and destination must have the
// same bits per pixel.
enum class CopyCommandPolicy : uint8_t { kXeniaRawIsConvert, kRawCopiesBits };

// A 7e3 target resolved to k_2_10_10_10 (the Halo 3 front buffer, docs/evidence/xenos.md §8): Xenia converts
// to UNORM10 (kConvertToUnorm, default); kRawBits treats the pair as bitwise equivalent, so the 7e3 bits
// reach the texture unconverted as the game's display LUT seems to expect. Open question; verify with a
// trace.
enum class Float7e3To2_10_10_10 : uint8_t { kConvertToUnorm, kRawBits };

// Channels the RT format lacks (16_16, 16_16_FLOAT, 32_FLOAT, 32_32_FLOAT): [unknown]. kZero (default):
// Xenia's XeResolveUnpack* (float4(rg, 0, 0), alpha 0 too). kAlphaOne: the D3D rule DecodePixel uses.
enum class MissingChannelFill : uint8_t { kZero, kAlphaOne };

// Decode arithmetic. kCodec (default): the project's RT codecs (unorm n / (2^n - 1) and fixed16 n * 32 /
// 32767, each one correctly rounded division). kXeniaShader: Xenia's resolve shader, n * fl(1 / (2^n - 1))
// and n * fl(32 / 32767), which can differ in the last f32 bit. 7e3, fp16 and f32 decode identically.
enum class ResolveDecodeArithmetic : uint8_t { kCodec, kXeniaShader };

struct ResolveOptions {
  formats::XenosUnknowns unknowns;  // fp16 destinations: XenosHalf::Encode with fp16_range and fp16_rounding
  RectAlignment rect_alignment = RectAlignment::kExpandTo8;
  GammaResolveAveraging gamma_averaging = GammaResolveAveraging::kGammaSpace;
  CopyCommandPolicy copy_command = CopyCommandPolicy::kXeniaRawIsConvert;
  Float7e3To2_10_10_10 float7e3_to_2_10_10_10 = Float7e3To2_10_10_10::kConvertToUnorm;
  MissingChannelFill missing_channels = MissingChannelFill::kZero;
  ResolveDecodeArithmetic decode_arithmetic = ResolveDecodeArithmetic::kCodec;
  // Xenia's XeUnpackR16G16Edram / XeUnpackR16G16B16A16Edram / XeUnpackR16EdramX4 clamp 16_16 and
  // 16_16_16_16 samples to >= -1 (docs/evidence/xenos.md §2.2): a leftover SNORM clamp, inconsistent with
  // Xenia's own ROV decode and with the [-32, 32] range of the format. Default off: it only changes negative
  // values below -1 reaching a float destination (unorm destinations saturate them to 0 anyway), and nothing
  // says the hardware does it.
  bool xenia_16_16_minus_one_clamp = false;
  // Xenia's GetCopyShader: use the bitwise path whenever it applies (default). False converts every texel;
  // the results differ only where a decode/encode round trip is not the identity (fp16 exponent-31 codes
  // under the IEEE range, f32 NaN payloads) and for R/B swap of 16_16_FLOAT / 32_FLOAT / 32_32_FLOAT, which
  // the bitwise path ignores as Xenia's does.
  bool bitwise_copy_when_equivalent = true;
};

// One texel's dwords, `DestWordsPerTexel` of them used, low dword first, before the endian swap.
using DestTexelWords = std::array<uint32_t, 4>;

// Step 1: one sample's f32 channels per the options (gamma space or linear, missing channels, -1 clamp).
formats::Float4 DecodeResolveSample(formats::ColorFormat format, formats::PackedPixel bits,
                                    const ResolveOptions& options);
// Step 4's pack of the converted channels (unorm: EncodeUnormF32MulAddTrunc; fp16: XenosHalf::Encode with
// the unknowns; f32: the bits). Not for depth destinations (aborts).
DestTexelWords PackResolveTexel(CopyDestFormat format, const formats::Float4& rgba,
                                const formats::XenosUnknowns& unknowns);
// R/B swap on the bits for the bitwise path (resolve.xesli XeResolveSwapRedBlue_*): 8888 formats swap bytes
// 0 and 2, 2_10_10_10 and 7e3 formats swap the 10-bit fields 0 and 2, 16_16_16_16(_FLOAT) swap the low 16
// bits of the two dwords; other formats are returned unchanged.
formats::PackedPixel SwapRedBlueBits(formats::ColorFormat format, formats::PackedPixel bits);

// The rectangle after alignment and clipping to a width x height surface. Errors: unaligned under
// kRequire8, empty after clipping.
core::Expected<PixelRect> ResolveRectangle(const PixelRect& rect, uint32_t width_px, uint32_t height_px,
                                           RectAlignment alignment);

struct ResolvedImage {
  CopyDestFormat format = CopyDestFormat::k_8_8_8_8;
  Endian128 endian = Endian128::kNone;
  bool source_is_gamma = false;  // from an 8_8_8_8_GAMMA target: holds gamma-space values
  PixelRect source_rect;         // where in the surface it came from (aligned and clipped)
  uint32_t width_px = 0, height_px = 0, words_per_texel = 1;
  // Row-major, top row first, `words_per_texel` dwords per texel, low dword first, each AFTER the endian
  // swap: the dwords as the resolve stores them to memory.
  std::vector<uint32_t> words;
  uint32_t WordIndex(uint32_t x, uint32_t y) const { return (y * width_px + x) * words_per_texel; }
  // The dwords serialised little-endian: guest memory bytes, as Xenia's resolve leaves them in its buffer.
  std::vector<uint8_t> Bytes() const;
};

// Copies `params.rect` of `source` (a colour surface unless params.source == kDepthCopySource, which must
// match source.is_depth). Does not clear: see ResolvePass and ClearSurfaceRect. Errors: exp_bias outside
// -32..31, copy_command kConstantOne / kNull (Xenia rejects them too), a depth destination format for a
// colour source, kRawCopiesBits with different bits per pixel, a bad rectangle.
core::Expected<ResolvedImage> Resolve(const SurfaceImage& source, const ResolveParams& params,
                                      const ResolveOptions& options = {});

// Writes `bits` to every sample of `rect` (clipped to the surface): dword 0 = bits.lo, dword 1 = bits.hi for
// 64bpp surfaces. Raw patterns, no format conversion.
void ClearSurfaceRect(SurfaceImage& surface, const PixelRect& rect, formats::PackedPixel bits);

// The resolve as the command processor runs it on a pass's output: pick the source (colour target
// params.source or the depth surface), copy, then clear the same aligned rectangle (colour: the source
// target, only for a colour copy, as Xenia's IsClearingColor; depth: the depth surface). Errors: Resolve's, a
// missing source or depth surface.
core::Expected<ResolvedImage> ResolvePass(PassOutput& pass, const ResolveParams& params,
                                          const ResolveOptions& options = {});

// Level 0 of a linear 2D texture for the texture unit: the endian swap undone (texture_blocks.h
// ApplyTextureEndianSwap, as the fetch constant would), little-endian texels. With `signs` left empty, a
// k_8_8_8_8 image of a gamma target gets RGB TextureSign::kGamma, anything else kUnsigned. Errors: formats
// the texture unit does not read (k_24_8, k_24_8_FLOAT, k_16_16, k_16_16_16_16, k_32_32_FLOAT).
core::Expected<Texture> ResolvedImageToTexture(
    const ResolvedImage& image, std::optional<std::array<TextureSign, 4>> signs = std::nullopt);

// Float RGBA of every texel for tools: unorm n / (2^n - 1), fp16 and f32 values, RGB through the PWL table
// when `gamma_to_linear` (8888 only); missing channels 0 and alpha 1; depth formats give R = depth (D24 unorm
// or 20e4), G = stencil / 255, B = 0, A = 1.
core::ImageRgba32f DecodeResolvedImage(const ResolvedImage& image, bool gamma_to_linear = false);

}  // namespace xs::raster
