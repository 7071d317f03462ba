// report.html in a real browser: a small compare run (96x64, every scheme) writes the page, headless Chromium
// opens it from disk with "#selftest=..." and the page asserts, through its own handlers: the readout of
// chosen pixels (codes in hex from the raw files, radiance and fp32 reference bits from the EXR files the
// frame wrote, the error in stops from them) equals what C++ read here; +1 stop doubles the linear value
// before the display transform; the wipe shows scheme A left and scheme B right; no console error. A
// screenshot of the page is kept in ${build}/report-artifacts/report.png. Also: base64 / deflate / shuffle,
// and the errors of BuildReportHtml.
#include <gtest/gtest.h>
#include <zlib.h>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "compare/compare_run.h"
#include "compare/raw_dump.h"
#include "core/image_io.h"
#include "report/report.h"
#include "scenes/builtin_scenes.h"
#include "tests/report/headless_chromium.h"

namespace xs::test {
namespace {

namespace fs = std::filesystem;

fs::path Artifacts() { return fs::path(XS_REPORT_ARTIFACTS); }

// A compare folder of the hangar at 96x64 with light bake settings, one per test (ctest runs the tests of
// this binary as parallel processes, so they must not share it).
const fs::path& CompareFolder() {
  static const fs::path folder = [] {
    const fs::path out =
        Artifacts() /
        ("compare-96x64-" + std::string(testing::UnitTest::GetInstance()->current_test_info()->name()));
    fs::create_directories(Artifacts());
    std::optional<scenes::Scene> scene = scenes::MakeBuiltinScene("hangar");
    if (!scene) {
      ADD_FAILURE() << "no hangar scene";
      return out;
    }
    compare::CompareOptions options;
    options.width_px = 96;
    options.height_px = 64;
    options.threads = 2;
    options.force = true;
    options.progress = false;
    options.output_folder = out.string();
    options.prepare.prt_strata = 2;
    options.prepare.sun_strata = 1;
    options.prepare.envmap_face_px = 16;
    options.prepare.sky_sh_face_px = 8;
    options.finish_folder = [](const fs::path& f) { return report::WriteReport(f); };
    core::Expected<compare::CompareReport> report = compare::RunCompare(*scene, options);
    if (!report) ADD_FAILURE() << report.error().message;
    return out;
  }();
  return folder;
}

std::string Hex(uint32_t v) {
  char buffer[16];
  std::snprintf(buffer, sizeof buffer, "%08x", v);
  return buffer;
}

double Luminance(const float* rgb) { return 0.2126 * rgb[0] + 0.7152 * rgb[1] + 0.0722 * rgb[2]; }

TEST(ReportPage, SelfTestPassesInChromiumAndAScreenshotIsKept) {
  if (SkipBrowserTests()) GTEST_SKIP() << "XS_SKIP_BROWSER_TESTS=1";
  ASSERT_TRUE(ChromiumAvailable())
      << "chromium not found: run scripts/install-deps.sh (or set XS_SKIP_BROWSER_TESTS=1)";
  const fs::path folder = CompareFolder();
  ASSERT_TRUE(fs::is_regular_file(folder / report::kReportFileName));
  core::Expected<compare::RawDump> dump = compare::ReadRawIndex(folder);
  ASSERT_TRUE(dump) << dump.error().message;
  core::Expected<core::ImageRgba32f> reference = core::ReadImage((folder / "fp32.exr").string());
  ASSERT_TRUE(reference) << reference.error().message;
  const uint32_t w = dump->width_px;

  // Chosen pixels per scheme: the brightest and the darkest lit pixel of the reference, and two fixed ones.
  std::vector<std::pair<uint32_t, uint32_t>> chosen = {{3, 5}, {w / 2, dump->height_px / 2}};
  std::size_t brightest = 0, darkest = 0;
  for (std::size_t p = 0; p < static_cast<std::size_t>(w) * dump->height_px; ++p) {
    const double y = Luminance(&reference->pixels[p * 4]);
    if (y > Luminance(&reference->pixels[brightest * 4])) brightest = p;
    if (y > 0 &&
        (Luminance(&reference->pixels[darkest * 4]) <= 0 || y < Luminance(&reference->pixels[darkest * 4])))
      darkest = p;
  }
  chosen.push_back({static_cast<uint32_t>(brightest % w), static_cast<uint32_t>(brightest / w)});
  chosen.push_back({static_cast<uint32_t>(darkest % w), static_cast<uint32_t>(darkest / w)});

  nlohmann::json pixels = nlohmann::json::array();
  for (const compare::RawScheme& scheme : dump->schemes) {
    const std::string stem = [&] {
      std::string s = scheme.name;
      for (char& c : s) c = c == '/' ? '_' : c;
      return s;
    }();
    core::Expected<core::ImageRgba32f> radiance = core::ReadImage((folder / (stem + ".exr")).string());
    ASSERT_TRUE(radiance) << radiance.error().message;
    std::vector<std::vector<uint32_t>> words;
    for (const compare::RawTarget& t : scheme.targets) {
      core::Expected<std::vector<uint32_t>> read = compare::ReadRawWords(folder, *dump, t);
      ASSERT_TRUE(read) << read.error().message;
      words.push_back(std::move(*read));
    }
    for (const auto& [x, y] : chosen) {
      const std::size_t p = static_cast<std::size_t>(y) * w + x;
      nlohmann::json codes = nlohmann::json::array();
      for (std::size_t t = 0; t < scheme.targets.size(); ++t) {
        const compare::RawTarget& target = scheme.targets[t];
        for (uint32_t s = 0; s < target.samples; ++s) {
          const std::size_t at = (p * target.samples + s) * target.words_per_sample;
          codes.push_back(target.words_per_sample > 1 ? Hex(words[t][at + 1]) + "_" + Hex(words[t][at])
                                                      : Hex(words[t][at]));
        }
      }
      const float* rgb = &radiance->pixels[p * 4];
      const float* ref = &reference->pixels[p * 4];
      const double yt = Luminance(rgb), yr = Luminance(ref);
      const double error_stops = yt > 0 && yr > 0 ? std::log2(yt / yr) : 0.0;
      nlohmann::json entry = {
          {"scheme", scheme.name},
          {"x", x},
          {"y", y},
          {"codes", codes},
          {"radiance", {formats::F32Bits(rgb[0]), formats::F32Bits(rgb[1]), formats::F32Bits(rgb[2])}},
          {"reference", {formats::F32Bits(ref[0]), formats::F32Bits(ref[1]), formats::F32Bits(ref[2])}},
          {"error_stops", error_stops}};
      if (!(yt > 0 && yr > 0) && yt != yr) entry.erase("error_stops");
      if (entry.contains("error_stops")) pixels.push_back(entry);
    }
  }
  ASSERT_GE(pixels.size(), 8u * 3u);
  const nlohmann::json spec = {{"pixels", pixels}, {"wipe", {{"a", "8bit"}, {"b", "fp32"}}}};
  const std::string text = spec.dump();
  const std::string hash =
      report::Base64(std::span<const uint8_t>(reinterpret_cast<const uint8_t*>(text.data()), text.size()));
  const std::string url = "file://" + fs::absolute(folder / report::kReportFileName).string();

  const ChromiumResult run = RunChromium(url + "#selftest=" + hash, Artifacts() / "selftest");
  const std::string title = TitleOf(run.dom);
  const std::size_t log_at = run.dom.find("xs-selftest-log");
  EXPECT_EQ(title.rfind("xs-selftest PASS ", 0), 0u)
      << "title: '" << title << "'\n"
      << (log_at == std::string::npos ? run.dom.substr(0, 3000) : run.dom.substr(log_at, 4000))
      << "\nstderr:\n"
      << run.err.substr(0, 3000);
  EXPECT_EQ(run.err.find("Uncaught"), std::string::npos) << run.err;

  const fs::path png = Artifacts() / "report.png";
  fs::remove(png);
  const ChromiumResult shot = RunChromium(url, Artifacts() / "screenshot", png.string(), "1500,1250");
  EXPECT_TRUE(fs::is_regular_file(png)) << shot.err.substr(0, 2000);
  if (fs::is_regular_file(png)) {
    EXPECT_GT(fs::file_size(png), 20000u);
  }
}

TEST(ReportPage, RebuildingFromTheFolderGivesTheSameBytes) {
  const fs::path folder = CompareFolder();
  core::Expected<std::string> html = report::BuildReportHtml(folder);
  ASSERT_TRUE(html) << html.error().message;
  std::ifstream in(folder / report::kReportFileName, std::ios::binary);
  const std::string written((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  EXPECT_EQ(*html, written);
  EXPECT_EQ(html->find("http://"), std::string::npos);  // nothing fetched from a network
  EXPECT_EQ(html->find("https://"), std::string::npos);
}

TEST(ReportPage, FolderErrorsAreOneLineAndNameThePath) {
  const fs::path base = Artifacts() / "errors";
  fs::remove_all(base);
  fs::create_directories(base / "empty");
  const auto message = [](const fs::path& f) {
    core::Expected<std::string> html = report::BuildReportHtml(f);
    EXPECT_FALSE(html);
    return html ? std::string() : html.error().message;
  };
  EXPECT_NE(message(base / "missing").find("no such folder"), std::string::npos);
  EXPECT_NE(message(base / "empty").find("not a xenoscope compare folder"), std::string::npos);
  // A copy of the compare folder with one raw file damaged: one byte flipped, then truncated.
  const fs::path copy = base / "copy";
  fs::copy(CompareFolder(), copy, fs::copy_options::recursive);
  const fs::path bin = copy / "raw" / "8bit.rt0.bin";
  {
    std::fstream f(bin, std::ios::in | std::ios::out | std::ios::binary);
    f.seekg(100);
    const char byte = static_cast<char>(f.get());
    f.seekp(100);
    f.put(static_cast<char>(~byte));
  }
  EXPECT_NE(message(copy).find("crc32 mismatch (corrupt raw file)"), std::string::npos) << message(copy);
  fs::resize_file(bin, 1000);
  EXPECT_NE(message(copy).find("8bit.rt0.bin': 1000 bytes"), std::string::npos) << message(copy);
  fs::remove(bin);
  EXPECT_NE(message(copy).find("8bit.rt0.bin"), std::string::npos);
  std::ofstream(copy / "raw" / "index.json") << "{\"format\": \"xenoscope-raw\", \"version\": 1}";
  EXPECT_NE(message(copy).find("missing or bad field"), std::string::npos) << message(copy);
  for (const fs::path& f : {base / "missing", base / "empty", copy})
    EXPECT_EQ(message(f).find('\n'), std::string::npos);
}

TEST(ReportEncoding, Base64DeflateAndShuffleRoundTrip) {
  EXPECT_EQ(report::Base64(std::vector<uint8_t>{}), "");
  const std::string foobar = "foobar";  // RFC 4648 section 10 test vectors
  const auto b64 = [](const std::string& s) {
    return report::Base64(std::span<const uint8_t>(reinterpret_cast<const uint8_t*>(s.data()), s.size()));
  };
  EXPECT_EQ(b64("f"), "Zg==");
  EXPECT_EQ(b64("fo"), "Zm8=");
  EXPECT_EQ(b64("foo"), "Zm9v");
  EXPECT_EQ(b64("foob"), "Zm9vYg==");
  EXPECT_EQ(b64("fooba"), "Zm9vYmE=");
  EXPECT_EQ(b64(foobar), "Zm9vYmFy");
  const std::vector<uint32_t> words = {0x04030201u, 0x08070605u, 0xDDCCBBAAu};
  EXPECT_EQ(report::ShuffleWordBytes(words),
            (std::vector<uint8_t>{0x01, 0x05, 0xAA, 0x02, 0x06, 0xBB, 0x03, 0x07, 0xCC, 0x04, 0x08, 0xDD}));
  std::vector<uint8_t> data(100000);
  for (std::size_t i = 0; i < data.size(); ++i) data[i] = static_cast<uint8_t>((i * i) >> 7);
  const std::vector<uint8_t> packed = report::Deflate(data);
  std::vector<uint8_t> back(data.size());
  uLongf size = static_cast<uLongf>(back.size());
  ASSERT_EQ(uncompress(back.data(), &size, packed.data(), static_cast<uLong>(packed.size())),
            Z_OK);  // RFC 1950
  EXPECT_EQ(back, data);
}

}  // namespace
}  // namespace xs::test
