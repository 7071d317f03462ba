// `xenoscope render SCENE --scheme S`: the full frame from the CLI on the built-in scenes at small sizes —
// the outputs (display PNG, scene-referred EXR read back, raw targets of the scheme's size), the report line,
// --stats, and one-line errors that write nothing.
#include <gtest/gtest.h>
#include <stdlib.h>

#include <algorithm>
#include <filesystem>
#include <string>
#include <vector>

#include "core/image_io.h"
#include "tests/cli/cli_fixtures.h"
#include "tests/cli/run_cli.h"

namespace xs::test {
namespace {

namespace fs = std::filesystem;

using RenderFrameCli = TempFolderTest;

TEST_F(RenderFrameCli, WritesDisplayHdrAndRawForEachScheme) {
  struct Case {
    const char* scheme;
    size_t bytes_per_pixel;
  };
  for (const Case& c : {Case{"7e3", 4}, Case{"dual8+8", 8}, Case{"16f", 8}, Case{"fp32", 16}}) {
    const std::string base = std::string("h_") + c.scheme;
    const CliResult r =
        RunCli("render hangar --scheme " + std::string(c.scheme) +
               " --width 64 --height 36 --threads 2 --prt-strata 3 --out " + Path(base + ".png") +
               " --hdr-out " + Path(base + ".exr") + " --raw " + Path(base + ".raw") + " --stats");
    ASSERT_EQ(r.exit_code, 0) << c.scheme << ": " << r.err;
    EXPECT_NE(r.out.find("scheme " + std::string(c.scheme)), std::string::npos) << r.out;
    EXPECT_NE(r.out.find("EDRAM tiles"), std::string::npos) << r.out;
    for (const char* pass : {"albedo+normal", "static lighting", "dynamic lights", "transparents", "resolve",
                             "postprocess", "meter"})
      EXPECT_NE(r.out.find(pass), std::string::npos) << c.scheme << " lacks pass " << pass << ":\n" << r.out;
    EXPECT_EQ(fs::file_size(Path(base + ".raw")), 64u * 36u * c.bytes_per_pixel) << c.scheme;
    const core::Expected<core::ImageRgba32f> hdr = core::ReadImage(Path(base + ".exr"));
    ASSERT_TRUE(hdr) << hdr.error().message;
    EXPECT_EQ(hdr->width, 64);
    EXPECT_EQ(hdr->height, 36);
    float max_radiance = 0.0f;
    for (size_t i = 0; i < hdr->pixels.size(); i += 4) max_radiance = std::max(max_radiance, hdr->pixels[i]);
    EXPECT_GT(max_radiance, 100.0f) << c.scheme;  // cd/m^2: the sky through the opening
    const core::Expected<core::ImageRgba32f> png = core::ReadImage(Path(base + ".png"));
    ASSERT_TRUE(png) << png.error().message;
    EXPECT_EQ(png->width, 64);
  }
  const CliResult outdoor = RunCli(
      "render outdoor --width 48 --height 27 --prt-strata 2 --exposure -12 --display srgb --no-bloom --out " +
      Path("o.png"));
  ASSERT_EQ(outdoor.exit_code, 0) << outdoor.err;
  EXPECT_NE(outdoor.out.find("scheme 7e3"), std::string::npos) << outdoor.out;  // the default scheme
  EXPECT_NE(outdoor.out.find("exposure -12.000 stops,"), std::string::npos) << outdoor.out;
}

TEST_F(RenderFrameCli, ErrorsAreOneLineExitTwoAndWriteNothing) {
  const std::string out = " --width 32 --height 18 --out " + Path("x.png");
  struct Case {
    std::string args, message;
  };
  const std::vector<Case> cases = {
      {"render hangar --scheme 9e9" + out, "unknown HDR scheme '9e9'"},
      {"render hangar --scheme 7e3 --format 8888" + out, "exclude each other"},
      {"render hangar --exposure bright" + out, "--exposure 'bright'"},
      {"render hangar --exposure nan" + out, "--exposure 'nan'"},
      {"render hangarr" + out, "unknown scene 'hangarr' (built-in: hangar"},
      {"render " + Path("missing.glb") + out, "cannot load '" + Path("missing.glb")},
      {"render hangar --hdr-out " + Path("x.png") + out, "must be an .exr"},
      {"render hangar --float-blend host" + out, "emulate or skip"},
      {"render hangar --format 8888 --stats" + out, "belong to the frame form"},
      {"render hangar --format 8888 --display srgb" + out, "belong to the frame form"},
      {"render hangar --format 8888 --prt-strata 3" + out, "belong to the frame form"},
      {"render hangar --out " + Path("no/dir/x.png"), "no folder"},
  };
  for (const Case& c : cases) {
    const CliResult r = RunCli(c.args);
    EXPECT_EQ(r.exit_code, 2) << c.args << "\n" << r.err;
    EXPECT_EQ(r.err.rfind("xenoscope render: ", 0), 0u) << r.err;
    EXPECT_NE(r.err.find(c.message), std::string::npos) << c.args << "\n" << r.err;
    EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
  }
  EXPECT_TRUE(Files().empty());
}

}  // namespace
}  // namespace xs::test
