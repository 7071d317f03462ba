#include "xenos_formats/scalar_codec.h"

#include "xenos_formats/f32_bits.h"
#include "xenos_formats/fixed16.h"
#include "xenos_formats/float20e4.h"
#include "xenos_formats/float7e3.h"
#include "xenos_formats/pwl_gamma.h"
#include "xenos_formats/unorm.h"
#include "xenos_formats/xenos_half.h"

namespace xs::formats {

std::optional<ScalarCodec> ParseScalarCodec(std::string_view name) {
  for (const ScalarCodecInfo& info : kScalarCodecs) {
    if (info.name == name) return info.codec;
  }
  return std::nullopt;
}

const ScalarCodecInfo& Info(ScalarCodec codec) { return kScalarCodecs[static_cast<std::size_t>(codec)]; }

uint32_t EncodeScalar(ScalarCodec codec, float value, const XenosUnknowns& unknowns) {
  switch (codec) {
    case ScalarCodec::k7e3:
      return Float7e3::EncodeXeniaShiftThenRne(value).Bits();
    case ScalarCodec::k7e3Exact:
      return Float7e3::EncodeExactRne(value).Bits();
    case ScalarCodec::kUnorm2:
      return EncodeUnormF32MulAddTrunc(value, 2);
    case ScalarCodec::kUnorm8:
      return EncodeUnormF32MulAddTrunc(value, 8);
    case ScalarCodec::kPwlGamma8:
      return EncodeLinearToPwlGammaF32(value);
    case ScalarCodec::kUnorm10:
      return EncodeUnormF32MulAddTrunc(value, 10);
    case ScalarCodec::kFixed16:
      return Fixed16::EncodeRoundHalfAway(value).Bits();
    case ScalarCodec::kF16:
      return XenosHalf::Encode(value, unknowns.fp16_range, unknowns.fp16_rounding).Bits();
    case ScalarCodec::kF32:
      return F32Bits(value);
    case ScalarCodec::kUnorm24:
      return EncodeUnorm24F32MulRne(value);
    case ScalarCodec::k20e4:
      return Float20e4::EncodeXeniaShiftThenRne(value).Bits();
    case ScalarCodec::k20e4Trunc:
      return Float20e4::EncodeXeniaShiftThenTruncate(value).Bits();
  }
  return 0;
}

float DecodeScalar(ScalarCodec codec, uint32_t code) {
  switch (codec) {
    case ScalarCodec::k7e3:
    case ScalarCodec::k7e3Exact:
      return Float7e3::FromBits(code).ToFloat();
    case ScalarCodec::kUnorm2:
      return DecodeUnormF32Div(code, 2);
    case ScalarCodec::kUnorm8:
      return DecodeUnormF32Div(code, 8);
    case ScalarCodec::kPwlGamma8:
      return DecodePwlGammaToLinearF32(code);
    case ScalarCodec::kUnorm10:
      return DecodeUnormF32Div(code, 10);
    case ScalarCodec::kFixed16:
      return Fixed16::FromBits(code).ToFloat();
    case ScalarCodec::kF16:
      return XenosHalf::FromBits(code).ToFloat();
    case ScalarCodec::kF32:
      return F32FromBits(code);
    case ScalarCodec::kUnorm24:
      return DecodeUnorm24(code);
    case ScalarCodec::k20e4:
    case ScalarCodec::k20e4Trunc:
      return Float20e4::FromBits(code).ToFloat();
  }
  return 0.0f;
}

uint32_t MaxNonNegativeCode(ScalarCodec codec, const XenosUnknowns& unknowns) {
  switch (codec) {
    case ScalarCodec::kFixed16:
      return 0x7FFFu;
    case ScalarCodec::kF16:
      return unknowns.fp16_range == Fp16Range::kIeee65504 ? 0x7BFFu : 0x7FFFu;
    case ScalarCodec::kF32:
      return 0x7F7FFFFFu;
    default:
      return (Info(codec).code_bits >= 32) ? 0xFFFFFFFFu : (1u << Info(codec).code_bits) - 1u;
  }
}

}  // namespace xs::formats

namespace xs::formats {
namespace {
constexpr bool RegistryFollowsEnumOrder() {
  for (std::size_t i = 0; i < kScalarCodecs.size(); ++i) {
    if (static_cast<std::size_t>(kScalarCodecs[i].codec) != i) return false;
  }
  return true;
}
static_assert(RegistryFollowsEnumOrder(), "kScalarCodecs must list every ScalarCodec in enum order");
}  // namespace
}  // namespace xs::formats
