// Resolve: sample selection, averaging, exponent bias, R/B swap, pack, endian swap, clears (resolve.h).
#include "raster/resolve.h"

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <optional>
#include <string>

#include "raster/resolve_channel_lut.h"

#include "xenos_formats/depth_stencil.h"
#include "xenos_formats/fixed16.h"
#include "xenos_formats/float7e3.h"
#include "xenos_formats/format_traits.h"
#include "xenos_formats/pwl_gamma.h"
#include "xenos_formats/texture_blocks.h"
#include "xenos_formats/unorm.h"
#include "xenos_formats/xenos_half.h"

namespace xs::raster {

namespace {

[[noreturn]] void Fail(const std::string& message) {
  std::fprintf(stderr, "xenoscope: resolve: %s\n", message.c_str());
  std::abort();
}

uint32_t ExpectedWordsPerSample(const SurfaceImage& surface) {
  if (surface.is_depth) return 1;
  return formats::Traits(surface.color_format).Is64bpp() ? 2u : 1u;
}

// A SurfaceImage that does not describe itself consistently is a programmer error.
void CheckSurface(const SurfaceImage& surface) {
  const uint64_t want_words =
      uint64_t{surface.width_px} * surface.height_px * surface.samples * surface.words_per_sample;
  if (!formats::MsaaFromSampleCount(surface.samples) ||
      surface.words_per_sample != ExpectedWordsPerSample(surface) || surface.words.size() != want_words) {
    Fail("inconsistent SurfaceImage: " + std::to_string(surface.width_px) + "x" +
         std::to_string(surface.height_px) + ", " + std::to_string(surface.samples) + " samples, " +
         std::to_string(surface.words_per_sample) + " words per sample (format wants " +
         std::to_string(ExpectedWordsPerSample(surface)) + "), " + std::to_string(surface.words.size()) +
         " words (want " + std::to_string(want_words) + ")");
  }
}

bool IsDepthDest(CopyDestFormat format) {
  return format == CopyDestFormat::k_24_8 || format == CopyDestFormat::k_24_8_FLOAT;
}

float UnormChannel(uint32_t code, int bits, ResolveDecodeArithmetic arithmetic) {
  if (arithmetic == ResolveDecodeArithmetic::kXeniaShader) {
    const uint32_t max_code = formats::UnormMaxCode(bits);
    return static_cast<float>(code & max_code) * (1.0f / static_cast<float>(max_code));
  }
  return formats::DecodeUnormF32Div(code, bits);
}

float Fixed16Channel(uint32_t code, const ResolveOptions& options) {
  const formats::Fixed16 fixed = formats::Fixed16::FromBits(code & 0xFFFFu);
  float value = options.decode_arithmetic == ResolveDecodeArithmetic::kXeniaShader
                    ? static_cast<float>(fixed.Code()) * (32.0f / 32767.0f)
                    : fixed.ToFloat();
  if (options.xenia_16_16_minus_one_clamp && value < -1.0f) value = -1.0f;  // max(-1, v); v is never NaN
  return value;
}

float HalfChannel(uint32_t code) { return formats::XenosHalf::FromBits(code & 0xFFFFu).ToFloat(); }

}  // namespace

const char* CopyDestFormatName(CopyDestFormat format) {
  switch (format) {
    case CopyDestFormat::k_8_8_8_8:
      return "k_8_8_8_8";
    case CopyDestFormat::k_2_10_10_10:
      return "k_2_10_10_10";
    case CopyDestFormat::k_24_8:
      return "k_24_8";
    case CopyDestFormat::k_24_8_FLOAT:
      return "k_24_8_FLOAT";
    case CopyDestFormat::k_16_16:
      return "k_16_16";
    case CopyDestFormat::k_16_16_16_16:
      return "k_16_16_16_16";
    case CopyDestFormat::k_16_16_FLOAT:
      return "k_16_16_FLOAT";
    case CopyDestFormat::k_16_16_16_16_FLOAT:
      return "k_16_16_16_16_FLOAT";
    case CopyDestFormat::k_32_FLOAT:
      return "k_32_FLOAT";
    case CopyDestFormat::k_32_32_FLOAT:
      return "k_32_32_FLOAT";
    case CopyDestFormat::k_32_32_32_32_FLOAT:
      return "k_32_32_32_32_FLOAT";
  }
  return "?";
}

uint32_t DestWordsPerTexel(CopyDestFormat format) {
  switch (format) {
    case CopyDestFormat::k_8_8_8_8:
    case CopyDestFormat::k_2_10_10_10:
    case CopyDestFormat::k_24_8:
    case CopyDestFormat::k_24_8_FLOAT:
    case CopyDestFormat::k_16_16:
    case CopyDestFormat::k_16_16_FLOAT:
    case CopyDestFormat::k_32_FLOAT:
      return 1;
    case CopyDestFormat::k_16_16_16_16:
    case CopyDestFormat::k_16_16_16_16_FLOAT:
    case CopyDestFormat::k_32_32_FLOAT:
      return 2;
    case CopyDestFormat::k_32_32_32_32_FLOAT:
      return 4;
  }
  return 1;
}

bool IsColorResolveFormatBitwiseEquivalent(formats::ColorFormat rt, CopyDestFormat dest,
                                           bool float7e3_as_2_10_10_10_bits) {
  switch (rt) {
    case formats::ColorFormat::k_8_8_8_8:
    case formats::ColorFormat::k_8_8_8_8_GAMMA:
      return dest == CopyDestFormat::k_8_8_8_8;
    case formats::ColorFormat::k_2_10_10_10:
    case formats::ColorFormat::k_2_10_10_10_AS_10_10_10_10:
      return dest == CopyDestFormat::k_2_10_10_10;
    case formats::ColorFormat::k_2_10_10_10_FLOAT:
    case formats::ColorFormat::k_2_10_10_10_FLOAT_AS_16_16_16_16:
      return float7e3_as_2_10_10_10_bits && dest == CopyDestFormat::k_2_10_10_10;
    case formats::ColorFormat::k_16_16_FLOAT:
      return dest == CopyDestFormat::k_16_16_FLOAT;
    case formats::ColorFormat::k_16_16_16_16_FLOAT:
      return dest == CopyDestFormat::k_16_16_16_16_FLOAT;
    case formats::ColorFormat::k_32_FLOAT:
      return dest == CopyDestFormat::k_32_FLOAT;
    case formats::ColorFormat::k_32_32_FLOAT:
      return dest == CopyDestFormat::k_32_32_FLOAT;
    case formats::ColorFormat::k_16_16:
    case formats::ColorFormat::k_16_16_16_16:
      return false;  // the resolve writes unsigned data for fixed-point formats
  }
  return false;
}

formats::Float4 DecodeResolveSample(formats::ColorFormat format, formats::PackedPixel bits,
                                    const ResolveOptions& options) {
  const ResolveDecodeArithmetic arithmetic = options.decode_arithmetic;
  const float missing_alpha = options.missing_channels == MissingChannelFill::kAlphaOne ? 1.0f : 0.0f;
  const uint32_t lo = bits.lo, hi = bits.hi;
  const auto u8 = [&](int shift) { return UnormChannel((lo >> shift) & 0xFFu, 8, arithmetic); };
  const auto u10 = [&](int shift) { return UnormChannel((lo >> shift) & 0x3FFu, 10, arithmetic); };
  const auto f7e3 = [&](int shift) { return formats::Float7e3::FromBits(lo >> shift).ToFloat(); };
  switch (format) {
    case formats::ColorFormat::k_8_8_8_8:
      return {u8(0), u8(8), u8(16), u8(24)};
    case formats::ColorFormat::k_8_8_8_8_GAMMA:
      if (options.gamma_averaging == GammaResolveAveraging::kLinear) {
        return {formats::DecodePwlGammaToLinearF32(lo & 0xFFu),
                formats::DecodePwlGammaToLinearF32((lo >> 8) & 0xFFu),
                formats::DecodePwlGammaToLinearF32((lo >> 16) & 0xFFu), u8(24)};
      }
      return {u8(0), u8(8), u8(16), u8(24)};  // Xenia: the gamma bytes as unorm
    case formats::ColorFormat::k_2_10_10_10:
    case formats::ColorFormat::k_2_10_10_10_AS_10_10_10_10:
      return {u10(0), u10(10), u10(20), UnormChannel(lo >> 30, 2, arithmetic)};
    case formats::ColorFormat::k_2_10_10_10_FLOAT:
    case formats::ColorFormat::k_2_10_10_10_FLOAT_AS_16_16_16_16:
      return {f7e3(0), f7e3(10), f7e3(20), UnormChannel(lo >> 30, 2, arithmetic)};
    case formats::ColorFormat::k_16_16:
      return {Fixed16Channel(lo, options), Fixed16Channel(lo >> 16, options), 0.0f, missing_alpha};
    case formats::ColorFormat::k_16_16_16_16:
      return {Fixed16Channel(lo, options), Fixed16Channel(lo >> 16, options), Fixed16Channel(hi, options),
              Fixed16Channel(hi >> 16, options)};
    case formats::ColorFormat::k_16_16_FLOAT:
      return {HalfChannel(lo), HalfChannel(lo >> 16), 0.0f, missing_alpha};
    case formats::ColorFormat::k_16_16_16_16_FLOAT:
      return {HalfChannel(lo), HalfChannel(lo >> 16), HalfChannel(hi), HalfChannel(hi >> 16)};
    case formats::ColorFormat::k_32_FLOAT:
      return {formats::F32FromBits(lo), 0.0f, 0.0f, missing_alpha};
    case formats::ColorFormat::k_32_32_FLOAT:
      return {formats::F32FromBits(lo), formats::F32FromBits(hi), 0.0f, missing_alpha};
  }
  return {0.0f, 0.0f, 0.0f, missing_alpha};
}

DestTexelWords PackResolveTexel(CopyDestFormat format, const formats::Float4& rgba,
                                const formats::XenosUnknowns& unknowns) {
  const auto u = [&](std::size_t c, int bits) { return formats::EncodeUnormF32MulAddTrunc(rgba[c], bits); };
  const auto h = [&](std::size_t c) {
    return formats::XenosHalf::Encode(rgba[c], unknowns.fp16_range, unknowns.fp16_rounding).Bits();
  };
  const auto f = [&](std::size_t c) { return formats::F32Bits(rgba[c]); };
  switch (format) {
    case CopyDestFormat::k_8_8_8_8:
      return {u(0, 8) | (u(1, 8) << 8) | (u(2, 8) << 16) | (u(3, 8) << 24), 0, 0, 0};
    case CopyDestFormat::k_2_10_10_10:
      return {u(0, 10) | (u(1, 10) << 10) | (u(2, 10) << 20) | (u(3, 2) << 30), 0, 0, 0};
    case CopyDestFormat::k_16_16:
      return {u(0, 16) | (u(1, 16) << 16), 0, 0, 0};
    case CopyDestFormat::k_16_16_16_16:
      return {u(0, 16) | (u(1, 16) << 16), u(2, 16) | (u(3, 16) << 16), 0, 0};
    case CopyDestFormat::k_16_16_FLOAT:
      return {h(0) | (h(1) << 16), 0, 0, 0};
    case CopyDestFormat::k_16_16_16_16_FLOAT:
      return {h(0) | (h(1) << 16), h(2) | (h(3) << 16), 0, 0};
    case CopyDestFormat::k_32_FLOAT:
      return {f(0), 0, 0, 0};
    case CopyDestFormat::k_32_32_FLOAT:
      return {f(0), f(1), 0, 0};
    case CopyDestFormat::k_32_32_32_32_FLOAT:
      return {f(0), f(1), f(2), f(3)};
    case CopyDestFormat::k_24_8:
    case CopyDestFormat::k_24_8_FLOAT:
      break;
  }
  Fail(std::string("PackResolveTexel: ") + CopyDestFormatName(format) + " is written by depth resolves only");
}

formats::PackedPixel SwapRedBlueBits(formats::ColorFormat format, formats::PackedPixel bits) {
  switch (format) {
    case formats::ColorFormat::k_8_8_8_8:
    case formats::ColorFormat::k_8_8_8_8_GAMMA:
      return {(bits.lo & ~0x00FF00FFu) | ((bits.lo & 0xFFu) << 16) | ((bits.lo >> 16) & 0xFFu), bits.hi};
    case formats::ColorFormat::k_2_10_10_10:
    case formats::ColorFormat::k_2_10_10_10_AS_10_10_10_10:
    case formats::ColorFormat::k_2_10_10_10_FLOAT:
    case formats::ColorFormat::k_2_10_10_10_FLOAT_AS_16_16_16_16:
      return {(bits.lo & ~0x3FF003FFu) | ((bits.lo & 0x3FFu) << 20) | ((bits.lo >> 20) & 0x3FFu), bits.hi};
    case formats::ColorFormat::k_16_16_16_16:
    case formats::ColorFormat::k_16_16_16_16_FLOAT:
      return {(bits.lo & ~0xFFFFu) | (bits.hi & 0xFFFFu), (bits.hi & ~0xFFFFu) | (bits.lo & 0xFFFFu)};
    case formats::ColorFormat::k_16_16:
    case formats::ColorFormat::k_16_16_FLOAT:
    case formats::ColorFormat::k_32_FLOAT:
    case formats::ColorFormat::k_32_32_FLOAT:
      return bits;
  }
  return bits;
}

core::Expected<PixelRect> ResolveRectangle(const PixelRect& rect, uint32_t width_px, uint32_t height_px,
                                           RectAlignment alignment) {
  const auto describe = [&] {
    return std::to_string(rect.x_px) + "," + std::to_string(rect.y_px) + " " + std::to_string(rect.width_px) +
           "x" + std::to_string(rect.height_px);
  };
  if (rect.width_px == 0 || rect.height_px == 0)
    return core::MakeError("resolve rectangle " + describe() + " is empty");
  uint64_t x0 = rect.x_px, y0 = rect.y_px;
  uint64_t x1 = x0 + rect.width_px, y1 = y0 + rect.height_px;
  constexpr uint64_t kMask = kResolveAlignmentPx - 1u;
  if (alignment == RectAlignment::kRequire8) {
    if (((x0 | y0 | x1 | y1) & kMask) != 0) {
      return core::MakeError("resolve rectangle " + describe() + " is not aligned to 8 pixels");
    }
  } else {
    x0 &= ~kMask;
    y0 &= ~kMask;
    x1 = (x1 + kMask) & ~kMask;
    y1 = (y1 + kMask) & ~kMask;
  }
  x1 = std::min<uint64_t>(x1, width_px);
  y1 = std::min<uint64_t>(y1, height_px);
  if (x0 >= x1 || y0 >= y1) {
    return core::MakeError("resolve rectangle " + describe() + " lies outside the " +
                           std::to_string(width_px) + "x" + std::to_string(height_px) + " surface");
  }
  return PixelRect{static_cast<uint32_t>(x0), static_cast<uint32_t>(y0), static_cast<uint32_t>(x1 - x0),
                   static_cast<uint32_t>(y1 - y0)};
}

std::vector<uint8_t> ResolvedImage::Bytes() const {
  std::vector<uint8_t> bytes;
  bytes.reserve(words.size() * 4u);
  for (uint32_t word : words) {
    for (int i = 0; i < 4; ++i) bytes.push_back(static_cast<uint8_t>(word >> (8 * i)));
  }
  return bytes;
}

core::Expected<ResolvedImage> Resolve(const SurfaceImage& source, const ResolveParams& params,
                                      const ResolveOptions& options) {
  CheckSurface(source);
  if (params.source > kDepthCopySource) {
    return core::MakeError("resolve source " + std::to_string(params.source) +
                           " is not 0-3 (colour) or 4 (depth)");
  }
  const bool is_depth = params.source == kDepthCopySource;
  if (is_depth != source.is_depth) {
    return core::MakeError(std::string("resolve source select names ") +
                           (is_depth ? "depth" : "a colour target") + " but the surface is " +
                           (source.is_depth ? "depth" : "colour"));
  }
  if (params.exp_bias < -32 || params.exp_bias > 31) {
    return core::MakeError("resolve exp_bias " + std::to_string(params.exp_bias) + " is outside -32..31");
  }
  if (params.copy_command == CopyCommand::kConstantOne || params.copy_command == CopyCommand::kNull) {
    return core::MakeError(
        "resolve copy_command constant-one / null is not supported (Xenia rejects it too)");
  }
  const core::Expected<PixelRect> rect =
      ResolveRectangle(params.rect, source.width_px, source.height_px, options.rect_alignment);
  if (!rect) return rect.error();

  const formats::MsaaSamples msaa = *formats::MsaaFromSampleCount(source.samples);
  CopySampleSelect select = SanitizeCopySampleSelect(params.sample_select, msaa, is_depth);

  ResolvedImage out;
  out.endian = params.dest_endian;
  out.source_rect = *rect;
  out.width_px = rect->width_px;
  out.height_px = rect->height_px;

  if (is_depth) {  // always the bitwise path: no bias, no averaging, no swap (GetResolveInfo, GetCopyShader)
    out.format = source.depth_format == formats::DepthFormat::kD24FS8 ? CopyDestFormat::k_24_8_FLOAT
                                                                      : CopyDestFormat::k_24_8;
    out.words_per_texel = 1;
    out.words.reserve(std::size_t{out.width_px} * out.height_px);
    const uint32_t sample = FirstSelectedSample(select);
    for (uint32_t y = 0; y < out.height_px; ++y) {
      for (uint32_t x = 0; x < out.width_px; ++x) {
        const uint32_t word = source.words[source.WordIndex(rect->x_px + x, rect->y_px + y, sample)];
        out.words.push_back(EndianSwap32(word, params.dest_endian));
      }
    }
    return out;
  }

  if (IsDepthDest(params.dest_format)) {
    return core::MakeError(std::string("resolve of a colour target to ") +
                           CopyDestFormatName(params.dest_format) + ", a depth format");
  }
  const formats::ColorFormat rt = source.color_format;
  out.format = params.dest_format;
  out.words_per_texel = DestWordsPerTexel(params.dest_format);
  out.source_is_gamma = rt == formats::ColorFormat::k_8_8_8_8_GAMMA;

  bool bitwise;
  if (options.copy_command == CopyCommandPolicy::kRawCopiesBits && params.copy_command == CopyCommand::kRaw) {
    if (formats::Traits(rt).bits_per_pixel != out.words_per_texel * 32u) {
      return core::MakeError(std::string("raw resolve from ") + std::string(formats::ColorFormatName(rt)) +
                             " to " + CopyDestFormatName(params.dest_format) + ": bits per pixel differ");
    }
    bitwise = true;
    select = static_cast<CopySampleSelect>(FirstSelectedSample(select));
  } else {
    bitwise = options.bitwise_copy_when_equivalent && params.exp_bias == 0 &&
              SelectedSampleCount(select) == 1 &&
              IsColorResolveFormatBitwiseEquivalent(
                  rt, params.dest_format, options.float7e3_to_2_10_10_10 == Float7e3To2_10_10_10::kRawBits);
  }

  const uint32_t first = FirstSelectedSample(select), count = SelectedSampleCount(select);
  const bool two_words = source.words_per_sample == 2;
  const auto sample_bits = [&](uint32_t x, uint32_t y, uint32_t s) {
    const uint32_t i = source.WordIndex(x, y, s);
    return formats::PackedPixel{source.words[i], two_words ? source.words[i + 1] : 0u};
  };
  const float factor = ExpBiasFactor(params.exp_bias, count);
  const bool gamma_linear = out.source_is_gamma && options.gamma_averaging == GammaResolveAveraging::kLinear;

  // One texel's conversion from its selected samples (`sample_at(k)` = the bits of sample first + k):
  // bitwise, or decode, average, bias, swap, pack; the endian swap included.
  const auto convert = [&](const auto& sample_at) {
    DestTexelWords words{};
    if (bitwise) {
      formats::PackedPixel bits = sample_at(0u);
      if (params.swap_red_blue) bits = SwapRedBlueBits(rt, bits);
      words = {bits.lo, bits.hi, 0, 0};
    } else {
      formats::Float4 sum = DecodeResolveSample(rt, sample_at(0u), options);
      for (uint32_t k = 1; k < count; ++k) {  // selections are consecutive samples: 0-1, 2-3, 0-3
        const formats::Float4 next = DecodeResolveSample(rt, sample_at(k), options);
        for (std::size_t c = 0; c < 4; ++c) sum[c] += next[c];
      }
      formats::Float4 value;
      for (std::size_t c = 0; c < 4; ++c) value[c] = sum[c] * factor;
      if (gamma_linear) {
        for (std::size_t c = 0; c < 3; ++c)
          value[c] = formats::DecodeUnormF32Div(formats::EncodeLinearToPwlGammaF32(value[c]), 8);
      }
      if (params.swap_red_blue) std::swap(value[0], value[2]);
      words = PackResolveTexel(params.dest_format, value, options.unknowns);
    }
    for (uint32_t w = 0; w < out.words_per_texel; ++w) words[w] = EndianSwap32(words[w], params.dest_endian);
    return words;
  };

  const uint32_t texels = out.width_px * out.height_px;
  out.words.resize(std::size_t{texels} * out.words_per_texel);
  // A one-sample conversion of a format whose channels decode independently, over enough texels: by the
  // per-channel table of resolve_channel_lut.h, built from `convert` itself (the same bits).
  std::optional<ResolveChannelLut> lut;
  if (!bitwise && count == 1 && !gamma_linear && texels >= kResolveChannelLutMinTexels)
    lut = MakeResolveChannelLut(rt, [&](uint32_t bits) {
      return convert([bits](uint32_t) { return formats::PackedPixel{bits, 0u}; });
    });
  uint32_t* dst = out.words.data();
  for (uint32_t y = 0; y < out.height_px; ++y) {
    for (uint32_t x = 0; x < out.width_px; ++x, dst += out.words_per_texel) {
      const uint32_t sx = rect->x_px + x, sy = rect->y_px + y;
      const DestTexelWords words = lut ? lut->Convert(source.words[source.WordIndex(sx, sy, first)])
                                       : convert([&](uint32_t k) { return sample_bits(sx, sy, first + k); });
      for (uint32_t w = 0; w < out.words_per_texel; ++w) dst[w] = words[w];
    }
  }
  return out;
}

void ClearSurfaceRect(SurfaceImage& surface, const PixelRect& rect, formats::PackedPixel bits) {
  CheckSurface(surface);
  const uint32_t x1 = std::min(surface.width_px, rect.x_px + rect.width_px);
  const uint32_t y1 = std::min(surface.height_px, rect.y_px + rect.height_px);
  for (uint32_t y = rect.y_px; y < y1; ++y) {
    for (uint32_t x = rect.x_px; x < x1; ++x) {
      for (uint32_t s = 0; s < surface.samples; ++s) {
        const uint32_t i = surface.WordIndex(x, y, s);
        surface.words[i] = bits.lo;
        if (surface.words_per_sample == 2) surface.words[i + 1] = bits.hi;
      }
    }
  }
}

core::Expected<ResolvedImage> ResolvePass(PassOutput& pass, const ResolveParams& params,
                                          const ResolveOptions& options) {
  SurfaceImage* source = nullptr;
  if (params.source == kDepthCopySource) {
    if (!pass.depth) return core::MakeError("resolve of depth, but the pass has no depth surface");
    source = &*pass.depth;
  } else {
    if (params.source >= pass.colors.size()) {
      return core::MakeError("resolve of colour target " + std::to_string(params.source) +
                             ", but the pass has " + std::to_string(pass.colors.size()));
    }
    source = &pass.colors[params.source];
  }
  if (params.clear.depth && !pass.depth)
    return core::MakeError("resolve depth clear, but the pass has no depth");
  core::Expected<ResolvedImage> image = Resolve(*source, params, options);
  if (!image) return image;
  const PixelRect& rect = image->source_rect;
  if (params.clear.color && params.source != kDepthCopySource)
    ClearSurfaceRect(*source, rect, params.clear.color_bits);
  if (params.clear.depth)
    ClearSurfaceRect(*pass.depth, rect, formats::PackedPixel{params.clear.depth_bits, 0u});
  return image;
}

core::Expected<Texture> ResolvedImageToTexture(const ResolvedImage& image,
                                               std::optional<std::array<TextureSign, 4>> signs) {
  TextureFormat format = TextureFormat::k_8_8_8_8;
  switch (image.format) {
    case CopyDestFormat::k_8_8_8_8:
      format = TextureFormat::k_8_8_8_8;
      break;
    case CopyDestFormat::k_2_10_10_10:
      format = TextureFormat::k_2_10_10_10;
      break;
    case CopyDestFormat::k_16_16_FLOAT:
      format = TextureFormat::k_16_16_FLOAT;
      break;
    case CopyDestFormat::k_16_16_16_16_FLOAT:
      format = TextureFormat::k_16_16_16_16_FLOAT;
      break;
    case CopyDestFormat::k_32_FLOAT:
      format = TextureFormat::k_32_FLOAT;
      break;
    case CopyDestFormat::k_32_32_32_32_FLOAT:
      format = TextureFormat::k_32_32_32_32_FLOAT;
      break;
    case CopyDestFormat::k_24_8:
    case CopyDestFormat::k_24_8_FLOAT:
    case CopyDestFormat::k_16_16:
    case CopyDestFormat::k_16_16_16_16:
    case CopyDestFormat::k_32_32_FLOAT:
      return core::MakeError(std::string("the texture unit does not read resolved ") +
                             CopyDestFormatName(image.format));
  }
  TextureLevel level{image.width_px, image.height_px, image.Bytes()};
  formats::ApplyTextureEndianSwap(static_cast<formats::TextureEndian>(static_cast<uint8_t>(image.endian)),
                                  level.bytes);
  std::vector<TextureLevel> levels;
  levels.push_back(std::move(level));
  Texture texture = MakeTexture2DFromLevels(format, std::move(levels));
  if (signs) {
    texture.signs = *signs;
  } else if (image.source_is_gamma && image.format == CopyDestFormat::k_8_8_8_8) {
    texture.signs = {TextureSign::kGamma, TextureSign::kGamma, TextureSign::kGamma, TextureSign::kUnsigned};
  }
  return texture;
}

core::ImageRgba32f DecodeResolvedImage(const ResolvedImage& image, bool gamma_to_linear) {
  core::ImageRgba32f out;
  out.width = static_cast<int>(image.width_px);
  out.height = static_cast<int>(image.height_px);
  const std::size_t texels = std::size_t{image.width_px} * image.height_px;
  out.pixels.resize(texels * 4u);
  const bool gamma = gamma_to_linear && image.format == CopyDestFormat::k_8_8_8_8;
  if (image.format == CopyDestFormat::k_16_16_16_16_FLOAT && image.words_per_texel == 2 &&
      texels >= kResolveChannelLutMinTexels) {
    // Every fp16 code's value once (HalfChannel, as below), then four lookups per texel.
    std::vector<float> half(1u << 16);
    for (uint32_t code = 0; code < half.size(); ++code) half[code] = HalfChannel(code);
    float* p = out.pixels.data();
    for (std::size_t i = 0; i < texels; ++i, p += 4) {
      const uint32_t lo = EndianSwap32(image.words[2 * i], image.endian);
      const uint32_t hi = EndianSwap32(image.words[2 * i + 1], image.endian);
      p[0] = half[lo & 0xFFFFu], p[1] = half[lo >> 16], p[2] = half[hi & 0xFFFFu], p[3] = half[hi >> 16];
    }
    return out;
  }
  float* dst = out.pixels.data();
  for (uint32_t y = 0; y < image.height_px; ++y) {
    for (uint32_t x = 0; x < image.width_px; ++x) {
      DestTexelWords w{};
      for (uint32_t i = 0; i < image.words_per_texel; ++i) {
        w[i] =
            EndianSwap32(image.words[image.WordIndex(x, y) + i], image.endian);  // each swap is an involution
      }
      const auto u8 = [&](int shift) {
        const uint32_t code = (w[0] >> shift) & 0xFFu;
        return gamma ? formats::DecodePwlGammaToLinearF32(code) : formats::DecodeUnormF32Div(code, 8);
      };
      const auto u16 = [](uint32_t word, int shift) {
        return formats::DecodeUnormF32Div((word >> shift) & 0xFFFFu, 16);
      };
      const auto h = [](uint32_t word, int shift) { return HalfChannel(word >> shift); };
      formats::Float4 rgba = {0.0f, 0.0f, 0.0f, 1.0f};
      switch (image.format) {
        case CopyDestFormat::k_8_8_8_8:
          rgba = {u8(0), u8(8), u8(16), formats::DecodeUnormF32Div(w[0] >> 24, 8)};
          break;
        case CopyDestFormat::k_2_10_10_10:
          rgba = {formats::DecodeUnormF32Div(w[0], 10), formats::DecodeUnormF32Div(w[0] >> 10, 10),
                  formats::DecodeUnormF32Div(w[0] >> 20, 10), formats::DecodeUnormF32Div(w[0] >> 30, 2)};
          break;
        case CopyDestFormat::k_24_8:
        case CopyDestFormat::k_24_8_FLOAT:
          rgba = {
              formats::DecodeDepth24(image.format == CopyDestFormat::k_24_8 ? formats::DepthFormat::kD24S8
                                                                            : formats::DepthFormat::kD24FS8,
                                     formats::DepthBitsOf(w[0])),
              formats::DecodeUnormF32Div(formats::StencilOf(w[0]), 8), 0.0f, 1.0f};
          break;
        case CopyDestFormat::k_16_16:
          rgba = {u16(w[0], 0), u16(w[0], 16), 0.0f, 1.0f};
          break;
        case CopyDestFormat::k_16_16_16_16:
          rgba = {u16(w[0], 0), u16(w[0], 16), u16(w[1], 0), u16(w[1], 16)};
          break;
        case CopyDestFormat::k_16_16_FLOAT:
          rgba = {h(w[0], 0), h(w[0], 16), 0.0f, 1.0f};
          break;
        case CopyDestFormat::k_16_16_16_16_FLOAT:
          rgba = {h(w[0], 0), h(w[0], 16), h(w[1], 0), h(w[1], 16)};
          break;
        case CopyDestFormat::k_32_FLOAT:
          rgba = {formats::F32FromBits(w[0]), 0.0f, 0.0f, 1.0f};
          break;
        case CopyDestFormat::k_32_32_FLOAT:
          rgba = {formats::F32FromBits(w[0]), formats::F32FromBits(w[1]), 0.0f, 1.0f};
          break;
        case CopyDestFormat::k_32_32_32_32_FLOAT:
          rgba = {formats::F32FromBits(w[0]), formats::F32FromBits(w[1]), formats::F32FromBits(w[2]),
                  formats::F32FromBits(w[3])};
          break;
      }
      for (std::size_t c = 0; c < 4; ++c) *dst++ = rgba[c];
    }
  }
  return out;
}

}  // namespace xs::raster
