// The page's JavaScript decoders (report/web/decoders.js) against the C++ codecs, bit for bit, in headless
// Chromium: every code of the 2-, 8-, 10- and 16-bit channel kinds, a dense sample of binary32 patterns, the
// pixel decode of every colour format from its channel layout (as the raw index carries it), the dual
// reconstruction on every code pair of one channel for four dual configurations, and the frame's display path
// (composite + Halo tone curve + PWL gamma) on a sweep of colours. The expected values come from
// xenos_formats / shaders_cpp; the page only compares.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "compare/raw_dump.h"
#include "report/web_assets.h"
#include "shaders_cpp/post/tone_curve.h"
#include "tests/report/headless_chromium.h"
#include "xenos_formats/color_format.h"
#include "xenos_formats/format_traits.h"
#include "xenos_formats/hdr_scheme.h"
#include "xenos_formats/rt_pixel_codec.h"

namespace xs::test {
namespace {

namespace fs = std::filesystem;

// A sequence of pseudo-random words (xorshift32), for samples.
struct Words {
  uint32_t state = 0x9E3779B9u;
  uint32_t Next() {
    state ^= state << 13;
    state ^= state >> 17;
    state ^= state << 5;
    return state;
  }
};

nlohmann::json ChannelCase(const std::string& kind, int bits, formats::ChannelKind cpp_kind,
                           const std::vector<uint32_t>& codes) {
  nlohmann::json expected = nlohmann::json::array();
  for (uint32_t code : codes)
    expected.push_back(formats::F32Bits(formats::DecodeChannel(cpp_kind, bits, code)));
  return {{"kind", kind}, {"bits", bits}, {"codes", codes}, {"expected", expected}};
}

std::vector<uint32_t> AllCodes(int bits) {
  std::vector<uint32_t> codes(std::size_t{1} << bits);
  for (std::size_t i = 0; i < codes.size(); ++i) codes[i] = static_cast<uint32_t>(i);
  return codes;
}

// The channel layouts as the raw index writes them, one target per colour format.
nlohmann::json FormatLayouts() {
  compare::RawDump dump;
  dump.width_px = dump.height_px = 1;
  compare::RawScheme scheme;
  scheme.name = "all formats";
  for (formats::ColorFormat format : formats::kAllColorFormats) {
    compare::RawTarget target;
    target.file = std::string(formats::ColorFormatName(format));
    target.format = format;
    target.words_per_sample = formats::Traits(format).bits_per_pixel / 32;
    scheme.targets.push_back(target);
  }
  dump.schemes.push_back(scheme);
  return nlohmann::json::parse(compare::RawIndexJson(dump))["schemes"][0]["targets"];
}

std::string Page(const nlohmann::json& cases) {
  std::string page =
      "<!DOCTYPE html><html><head><meta charset=\"utf-8\"><title>xs-decoders pending</title></head>"
      "<body><pre id=\"log\"></pre><script type=\"application/json\" id=\"cases\">";
  page += cases.dump();
  page += "</script><script>\n";
  page.append(report::DecodersJs());
  page += R"JS(
</script><script>
"use strict";
const cases = JSON.parse(document.getElementById("cases").textContent);
const bits = (v) => XsDecode.bitsOf(v) >>> 0;
const same = (got, want) => got === want || (Number.isNaN(XsDecode.fromBits(got)) && Number.isNaN(XsDecode.fromBits(want)));
let checks = 0, failures = [];
const fail = (m) => { if (failures.length < 20) failures.push(m); else failures.length++; };
for (const c of cases.channels) {
  c.codes.forEach((code, i) => { ++checks; const got = bits(XsDecode.decodeChannel(c.kind, c.bits, code));
    if (!same(got, c.expected[i])) fail(`${c.kind}/${c.bits} code ${code.toString(16)}: ${got.toString(16)} != ${c.expected[i].toString(16)}`); });
}
for (const f of cases.pixels) {
  const out = [0, 0, 0, 0];
  f.words.forEach(([lo, hi], i) => { XsDecode.decodePixel(f.layout.channels, lo, hi, out);
    for (let k = 0; k < 4; ++k) { ++checks; const got = bits(out[k]);
      if (!same(got, f.expected[i][k])) fail(`${f.layout.format} ${hi.toString(16)}_${lo.toString(16)} [${k}]: ${got.toString(16)} != ${f.expected[i][k].toString(16)}`); } });
}
for (const d of cases.dual) {
  const d0 = [0, 0, 0, 1], d1 = [0, 0, 0, 1], out = [0, 0, 0];
  let i = 0;
  for (let c0 = 0; c0 < 256; ++c0) for (let c1 = 0; c1 < 2 ** d.rt1_bits; ++c1, ++i) {
    d0[0] = d0[1] = d0[2] = XsDecode.unorm(c0, 8); d1[0] = d1[1] = d1[2] = XsDecode.unorm(c1, d.rt1_bits);
    XsDecode.reconstruct(d.scheme, d0, d1, out); ++checks;
    if (bits(out[0]) !== d.expected[i]) fail(`${d.name} codes ${c0}, ${c1}: ${out[0]} != bits ${d.expected[i].toString(16)}`);
  }
}
{
  const out = [0, 0, 0];
  cases.display.inputs.forEach((rgb, i) => { XsDecode.haloDisplay(...rgb.map(XsDecode.fromBits), out); ++checks;
    if (out.join() !== cases.display.expected[i].join()) fail(`display ${rgb.map((b) => b.toString(16))}: ${out} != ${cases.display.expected[i]}`); });
}
document.getElementById("log").textContent = failures.join("\n");
document.title = failures.length === 0 ? `xs-decoders PASS ${checks}` : `xs-decoders FAIL ${failures.length} of ${checks}`;
</script></body></html>
)JS";
  return page;
}

TEST(ReportDecoders, AgreeBitForBitWithXenosFormatsInChromium) {
  if (SkipBrowserTests()) GTEST_SKIP() << "XS_SKIP_BROWSER_TESTS=1";
  ASSERT_TRUE(ChromiumAvailable())
      << "chromium not found: run scripts/install-deps.sh (or set XS_SKIP_BROWSER_TESTS=1)";
  nlohmann::json cases;
  cases["channels"] = nlohmann::json::array({
      ChannelCase("unorm", 2, formats::ChannelKind::kUnorm, AllCodes(2)),
      ChannelCase("unorm", 8, formats::ChannelKind::kUnorm, AllCodes(8)),
      ChannelCase("unorm", 10, formats::ChannelKind::kUnorm, AllCodes(10)),
      ChannelCase("unorm", 16, formats::ChannelKind::kUnorm, AllCodes(16)),
      ChannelCase("pwl_gamma8", 8, formats::ChannelKind::kPwlGamma8, AllCodes(8)),
      ChannelCase("float7e3", 10, formats::ChannelKind::kFloat7e3, AllCodes(10)),
      ChannelCase("fixed16", 16, formats::ChannelKind::kFixed16, AllCodes(16)),
      ChannelCase("xenos_half", 16, formats::ChannelKind::kXenosHalf, AllCodes(16)),
  });
  // binary32: 2^17 patterns spread over every exponent (high 16 bits stepping, low bits random) plus the
  // edges.
  std::vector<uint32_t> f32_codes = {0u,          0x80000000u, 1u,          0x80000001u,
                                     0x007FFFFFu, 0x00800000u, 0x3F800000u, 0x7F7FFFFFu,
                                     0x7F800000u, 0xFF800000u, 0x7FC00000u, 0xFFC00001u};
  Words words;
  for (uint32_t high = 0; high < 65536u; ++high) {
    f32_codes.push_back((high << 16) | (words.Next() & 0xFFFFu));
    f32_codes.push_back((high << 16) | (words.Next() >> 16));
  }
  cases["channels"].push_back(ChannelCase("float32", 32, formats::ChannelKind::kFloat32, f32_codes));

  // Every colour format's pixel decode through its layout: 2048 random pixels each.
  cases["pixels"] = nlohmann::json::array();
  const nlohmann::json layouts = FormatLayouts();
  for (std::size_t f = 0; f < formats::kAllColorFormats.size(); ++f) {
    nlohmann::json pixel_words = nlohmann::json::array(), expected = nlohmann::json::array();
    for (int i = 0; i < 2048; ++i) {
      const formats::PackedPixel pixel{
          words.Next(),
          formats::Traits(formats::kAllColorFormats[f]).bits_per_pixel > 32 ? words.Next() : 0u};
      const formats::Float4 v = formats::DecodePixel(formats::kAllColorFormats[f], pixel);
      pixel_words.push_back({pixel.lo, pixel.hi});
      expected.push_back(
          {formats::F32Bits(v[0]), formats::F32Bits(v[1]), formats::F32Bits(v[2]), formats::F32Bits(v[3])});
    }
    cases["pixels"].push_back({{"layout", layouts[f]}, {"words", pixel_words}, {"expected", expected}});
  }

  // Dual reconstruction on every (RT0, RT1) code pair of a channel.
  const auto dual_case = [](const std::string& name, formats::HdrScheme scheme) {
    const int rt1_bits = formats::Traits(scheme.dual.rt1_format).channels[0].bits;
    nlohmann::json expected = nlohmann::json::array();
    for (uint32_t c0 = 0; c0 < 256u; ++c0) {
      for (uint32_t c1 = 0; c1 < (1u << rt1_bits); ++c1) {
        const float v0 = formats::DecodeUnormF32Div(c0, 8), v1 = formats::DecodeUnormF32Div(c1, rt1_bits);
        const formats::TargetValues decoded = {formats::Float4{v0, v0, v0, 1.0f},
                                               formats::Float4{v1, v1, v1, 1.0f}};
        expected.push_back(formats::F32Bits(formats::ReconstructRadiance(scheme, decoded)[0]));
      }
    }
    const nlohmann::json js_scheme = {
        {"kind", "dual"},
        {"multiplier_log2", scheme.dual.multiplier_log2},
        {"rt0_gamma2", scheme.dual.rt0_gamma2},
        {"rt1_gamma2", scheme.dual.rt1_gamma2},
        {"reconstruction",
         scheme.dual.reconstruction == formats::DualReconstruction::kMax ? "max" : "ldr_below_white"}};
    return nlohmann::json{
        {"name", name}, {"rt1_bits", rt1_bits}, {"scheme", js_scheme}, {"expected", expected}};
  };
  formats::HdrScheme dual88{formats::HdrSchemeKind::kDual, {}};
  formats::HdrScheme dual810 = dual88;
  dual810.dual.rt1_format = formats::ColorFormat::k_2_10_10_10;
  formats::HdrScheme ldr = dual88;
  ldr.dual.reconstruction = formats::DualReconstruction::kLdrBelowWhite;
  formats::HdrScheme gamma2 = dual88;
  gamma2.dual.rt0_gamma2 = gamma2.dual.rt1_gamma2 = true;
  gamma2.dual.multiplier_log2 = 5;
  cases["dual"] = {dual_case("dual8+8", dual88), dual_case("dual8+10", dual810),
                   dual_case("dual8+8-ldr", ldr), dual_case("dual8+8/M=2^5/g2", gamma2)};

  // Display: exposed colours from 0 to 4 (past the white point 1.494) in fine steps, channels staggered, plus
  // zero, NaN and huge values.
  nlohmann::json inputs = nlohmann::json::array(), display = nlohmann::json::array();
  std::vector<float> sweep = {0.0f, -0.0f, 1.0e30f, std::nanf(""), 1.4938015821857216f, 1.0f};
  for (int i = 0; i < 40000; ++i) sweep.push_back(static_cast<float>(i) * (4.0f / 40000.0f));
  for (int i = 0; i < 4000; ++i)
    sweep.push_back(std::ldexp(1.0f + static_cast<float>(words.Next() % 1000) / 1000.0f, -(i % 24)));
  for (std::size_t i = 0; i + 2 < sweep.size(); ++i) {
    const glm::vec3 rgb(sweep[i], sweep[i + 1], sweep[(i * 7 + 3) % sweep.size()]);
    const glm::vec3 shown = shaders::ApplyCompositeColor(rgb);
    inputs.push_back({formats::F32Bits(rgb.x), formats::F32Bits(rgb.y), formats::F32Bits(rgb.z)});
    display.push_back({shaders::EncodeDisplayCode(shown.x), shaders::EncodeDisplayCode(shown.y),
                       shaders::EncodeDisplayCode(shown.z)});
  }
  cases["display"] = {{"inputs", inputs}, {"expected", display}};

  const fs::path work = fs::path(XS_REPORT_ARTIFACTS) / "decoders";
  fs::create_directories(work);
  const fs::path page = work / "decoders_test.html";
  std::ofstream(page, std::ios::binary) << Page(cases);
  const ChromiumResult run = RunChromium("file://" + fs::absolute(page).string(), work);
  const std::string title = TitleOf(run.dom);
  EXPECT_EQ(title.rfind("xs-decoders PASS ", 0), 0u) << "title: '" << title << "'\n"
                                                     << run.dom.substr(0, 4000) << "\nstderr:\n"
                                                     << run.err.substr(0, 2000);
  EXPECT_EQ(run.err.find("Uncaught"), std::string::npos) << run.err;
}

}  // namespace
}  // namespace xs::test
