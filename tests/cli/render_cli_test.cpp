// `xenoscope render`: a tiny glTF written here (JSON with a base64 data: buffer) rendered to PNG, EXR and raw
// words; the raw size and a pixel's bits; and every input error (one line on stderr starting
// "xenoscope render: ", exit status 2, no output file and no temporary left behind).
#include <gtest/gtest.h>
#include <unistd.h>

#include <algorithm>
#include <cstdint>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include "tests/cli/cli_fixtures.h"
#include "tests/cli/run_cli.h"
#include "xenos_formats/rt_pixel_codec.h"

namespace xs::test {
namespace {

namespace fs = std::filesystem;

class RenderCli : public TempFolderTest {
 protected:
  void SetUp() override {
    TempFolderTest::SetUp();
    Write("quad.gltf", QuadGltf());
  }
};

bool OneLine(const std::string& text) {
  return !text.empty() && text.back() == '\n' && text.find('\n') == text.size() - 1;
}

TEST_F(RenderCli, WritesPngExrAndRaw) {
  const CliResult r = RunCli("render " + Path("quad.gltf") + " --format 8888 --width 64 --height 48 --out " +
                             Path("a.png") + " --raw " + Path("a.raw") + " --threads 2");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_TRUE(r.err.empty()) << r.err;  // piped: no progress
  EXPECT_TRUE(OneLine(r.out)) << r.out;
  EXPECT_NE(r.out.find("64x48 8_8_8_8 1x"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("2 triangles"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("EDRAM tiles"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("1 predicated-tiling pass"), std::string::npos) << r.out;
  const std::string png = ReadWhole(Path("a.png"));
  ASSERT_GE(png.size(), 8u);
  EXPECT_EQ(png.substr(0, 8), std::string("\x89PNG\r\n\x1a\n", 8));
  const std::string raw = ReadWhole(Path("a.raw"));
  ASSERT_EQ(raw.size(), 64u * 48u * 4u);
  // The quad fills the middle of the default camera's view: the centre pixel is the red factor, opaque.
  const std::size_t centre = (24u * 64u + 32u) * 4u;
  uint32_t word = 0;
  for (int i = 0; i < 4; ++i) word |= static_cast<uint32_t>(static_cast<uint8_t>(raw[centre + i])) << (8 * i);
  EXPECT_EQ(word, formats::EncodePixel(formats::ColorFormat::k_8_8_8_8, {1.0f, 0.0f, 0.0f, 1.0f}).lo);
  // The corner is the clear colour, opaque black.
  uint32_t corner = 0;
  for (int i = 0; i < 4; ++i) corner |= static_cast<uint32_t>(static_cast<uint8_t>(raw[i])) << (8 * i);
  EXPECT_EQ(corner, formats::EncodePixel(formats::ColorFormat::k_8_8_8_8, {0.0f, 0.0f, 0.0f, 1.0f}).lo);

  const CliResult exr = RunCli("render " + Path("quad.gltf") +
                               " --format 8888 --width 32 --height 32 --msaa 4 --out " + Path("b.EXR"));
  ASSERT_EQ(exr.exit_code, 0) << exr.err;
  EXPECT_NE(exr.out.find("averaged"), std::string::npos) << exr.out;
  const std::string exr_bytes = ReadWhole(Path("b.EXR"));
  ASSERT_GE(exr_bytes.size(), 4u);
  EXPECT_EQ(exr_bytes.substr(0, 4), std::string("\x76\x2f\x31\x01", 4));
  EXPECT_EQ(Files(), (std::vector<std::string>{"a.png", "a.raw", "b.EXR", "quad.gltf"}));
}

TEST_F(RenderCli, RawSizeIsPixelsTimesSamplesTimesBytes) {
  struct Case {
    const char* format;
    int msaa;
    std::size_t bytes_per_sample;
  };
  for (const Case& c : {Case{"8888", 1, 4}, Case{"7e3", 2, 4}, Case{"16_16_16_16_float", 4, 8},
                        Case{"32_32_float", 1, 8}, Case{"8_8_8_8_gamma", 4, 4}}) {
    const std::string raw = Path(std::string("r_") + c.format + ".raw");
    const CliResult r = RunCli("render " + Path("quad.gltf") + " --width 40 --height 24 --format " +
                               c.format + " --msaa " + std::to_string(c.msaa) + " --raw " + raw);
    ASSERT_EQ(r.exit_code, 0) << c.format << ": " << r.err;
    EXPECT_EQ(fs::file_size(raw), 40u * 24u * static_cast<std::size_t>(c.msaa) * c.bytes_per_sample)
        << c.format;
  }
}

TEST_F(RenderCli, ThreadsAndTheReferencePathGiveTheSameBytes) {
  const std::string common = "render " + Path("quad.gltf") + " --width 50 --height 30 --msaa 4 --format 7e3";
  ASSERT_EQ(RunCli(common + " --threads 0 --raw " + Path("t0.raw")).exit_code, 0);
  ASSERT_EQ(RunCli(common + " --threads 3 --raw " + Path("t3.raw")).exit_code, 0);
  ASSERT_EQ(RunCli(common + " --reference --raw " + Path("ref.raw")).exit_code, 0);
  const std::string t0 = ReadWhole(Path("t0.raw"));
  EXPECT_EQ(t0.size(), 50u * 30u * 4u * 4u);
  EXPECT_EQ(t0, ReadWhole(Path("t3.raw")));
  EXPECT_EQ(t0, ReadWhole(Path("ref.raw")));
}

// Each error: exit 2, one line starting "xenoscope render: ", nothing on stdout, no file written.
void ExpectInputError(const CliResult& r, const std::string& part) {
  EXPECT_EQ(r.exit_code, 2) << r.err;
  EXPECT_TRUE(OneLine(r.err)) << r.err;
  EXPECT_EQ(r.err.rfind("xenoscope render: ", 0), 0u) << r.err;
  EXPECT_NE(r.err.find(part), std::string::npos) << r.err;
  EXPECT_TRUE(r.out.empty()) << r.out;
}

TEST_F(RenderCli, InputErrorsAreOneLineExitTwoAndWriteNothing) {
  const std::string outputs = " --out " + Path("x.png") + " --raw " + Path("x.raw");
  ExpectInputError(RunCli("render " + Path("missing.gltf") + outputs),
                   "cannot load '" + Path("missing.gltf"));
  Write("bad.gltf", "{\"asset\": {\"version\": \"2.0\"}, \"meshes\": [");
  ExpectInputError(RunCli("render " + Path("bad.gltf") + outputs), "cannot load '" + Path("bad.gltf"));
  ExpectInputError(RunCli("render " + Path("quad.gltf") + " --format 9_9_9" + outputs),
                   "unknown colour format '9_9_9' (accepted: 8_8_8_8");
  ExpectInputError(RunCli("render " + Path("quad.gltf") + " --format 8888 --out " + Path("x.jpg") +
                          " --raw " + Path("x.raw")),
                   "unknown image type '.jpg'");
  ExpectInputError(
      RunCli("render " + Path("quad.gltf") + " --format 8888 --out " + Path("no/such/dir/x.png")),
      "no folder");
  ExpectInputError(RunCli("render " + Path("quad.gltf") + " --msaa 3" + outputs), "--msaa");
  // A BLEND material into an fp16 target is refused by default (the hardware cannot blend fp16).
  Write("blend.gltf", QuadGltf("[1.0, 0.0, 0.0, 0.5]", "BLEND"));
  ExpectInputError(RunCli("render " + Path("blend.gltf") + " --format 16f" + outputs), "refused");
  EXPECT_EQ(Files(), (std::vector<std::string>{"bad.gltf", "blend.gltf", "quad.gltf"}));
  // ... and drawn with the host policy.
  const CliResult host = RunCli("render " + Path("blend.gltf") + " --format 16f --float-blend host --raw " +
                                Path("h.raw") + " --width 8 --height 8");
  EXPECT_EQ(host.exit_code, 0) << host.err;
  EXPECT_EQ(fs::file_size(Path("h.raw")), 8u * 8u * 8u);
}

// OpenImageIO lives in a module loaded on the first image read or EXR write (core/image_codec_module.h);
// PNG is written in-process (core/png_encode.h). Without the module, raw and PNG output still work, and an
// EXR output fails with one line naming the module, a non-zero status and no EXR file.
TEST_F(RenderCli, MissingImageModuleFailsOnlyWhatNeedsIt) {
  const std::string module = Path("no_such_module.so");
  const std::string prefix = "XENOSCOPE_IMAGE_MODULE='" + module + "' ";
  const std::string quad = "render " + Path("quad.gltf") + " --format 8888 --width 8 --height 8";
  const CliResult ok = RunCli(quad + " --raw " + Path("ok.raw") + " --out " + Path("ok.png"), "", prefix);
  EXPECT_EQ(ok.exit_code, 0) << ok.err;
  EXPECT_EQ(fs::file_size(Path("ok.raw")), 8u * 8u * 4u);
  EXPECT_EQ(ReadWhole(Path("ok.png")).substr(0, 8), std::string("\x89PNG\r\n\x1a\n", 8));
  const CliResult exr = RunCli(quad + " --out " + Path("x.exr"), "", prefix);
  EXPECT_NE(exr.exit_code, 0);
  EXPECT_TRUE(OneLine(exr.err)) << exr.err;
  EXPECT_NE(exr.err.find("cannot write '" + Path("x.exr") + "': image support is unavailable: cannot load '" +
                         module + "'"),
            std::string::npos)
      << exr.err;
  EXPECT_EQ(Files(), (std::vector<std::string>{"ok.png", "ok.raw", "quad.gltf"}));
}

TEST_F(RenderCli, BadOptionValuesAreRejectedByTheParser) {
  for (const char* args : {" --width 0", " --height 9000", " --threads -2", " --float-blend maybe"}) {
    const CliResult r = RunCli("render " + Path("quad.gltf") + args + " --raw " + Path("y.raw"));
    EXPECT_EQ(r.exit_code, 2) << args;
    EXPECT_TRUE(OneLine(r.err)) << args << ": " << r.err;
  }
  EXPECT_EQ(Files(), (std::vector<std::string>{"quad.gltf"}));
}

}  // namespace
}  // namespace xs::test
