// Fuzzes the DXT/BC block decoders of xenos_formats/texture_blocks.h: the input is cut into 16-byte blocks
// (the 8-byte formats take each half), each decoded by every decoder under every BC1 palette rounding, with
// every texture endian swap applied first. The decoders are total functions of the bytes: the finding would
// be a sanitizer report (out-of-bounds palette index, shift overflow) or a palette entry outside its
// endpoints' range, checked here.
#include <algorithm>
#include <array>
#include <cstring>
#include <span>

#include "tests/fuzz/fuzz_input.h"
#include "xenos_formats/texture_blocks.h"

namespace {

void Check(bool ok) {
  if (!ok) __builtin_trap();
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  using namespace xs;
  for (size_t at = 0; at + 16 <= size; at += 16) {
    for (const xs::formats::TextureEndian endian :
         {xs::formats::TextureEndian::kNone, xs::formats::TextureEndian::k8in16,
          xs::formats::TextureEndian::k8in32, xs::formats::TextureEndian::k16in32}) {
      std::array<uint8_t, 16> block{};
      std::memcpy(block.data(), data + at, 16);
      xs::formats::ApplyTextureEndianSwap(endian, block);
      const std::span<const uint8_t, 16> whole(block);
      for (const xs::formats::Bc1PaletteRounding rounding :
           {xs::formats::Bc1PaletteRounding::kXeniaFloorThirds, xs::formats::Bc1PaletteRounding::kAmd43Over64,
            xs::formats::Bc1PaletteRounding::kD3D9Round}) {
        (void)xs::formats::DecodeDxt1Block(xs::formats::FirstHalf(whole), rounding);
        (void)xs::formats::DecodeDxt3Block(whole, rounding);
        (void)xs::formats::DecodeDxt5Block(whole, rounding);
        // Four-colour palette entries 2 and 3 lie between the endpoints, channel by channel.
        const auto palette = xs::formats::Bc1Palette(xs::formats::LoadLe16(block, 0),
                                                     xs::formats::LoadLe16(block, 2), false, rounding);
        for (int e = 2; e < 4; ++e) {
          Check(std::min(palette[0].r, palette[1].r) <= palette[e].r &&
                palette[e].r <= std::max(palette[0].r, palette[1].r));
          Check(std::min(palette[0].g, palette[1].g) <= palette[e].g &&
                palette[e].g <= std::max(palette[0].g, palette[1].g));
          Check(std::min(palette[0].b, palette[1].b) <= palette[e].b &&
                palette[e].b <= std::max(palette[0].b, palette[1].b));
        }
      }
      (void)xs::formats::DecodeDxnBlock(whole);
      (void)xs::formats::DecodeCtx1Block(xs::formats::FirstHalf(whole));
      (void)xs::formats::DecodeCtx1Block(xs::formats::SecondHalf(whole));
      (void)xs::formats::DecodeDxt5aBlock(xs::formats::FirstHalf(whole));
      (void)xs::formats::DecodeDxt5aBlock(xs::formats::SecondHalf(whole));
    }
  }
  return 0;
}
