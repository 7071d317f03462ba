#include "golden/golden_run.h"

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <map>
#include <memory>
#include <optional>

#include "core/atomic_file.h"
#include "core/terminal_progress.h"
#include "frame/frame.h"
#include "frame/lightmap_cache.h"
#include "raster/renderer.h"
#include "raster/surface_readout.h"
#include "scenes/builtin_scenes.h"
#include "scenes/environment_map.h"
#include "scenes/gltf_loader.h"
#include "scenes/unlit_draw.h"

namespace xs::golden {
namespace {

namespace fs = std::filesystem;

double SecondsSince(std::chrono::steady_clock::time_point start) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

// A built-in name, or a glTF file relative to the manifest (cli/scene_source.h's rule).
core::Expected<scenes::Scene> LoadCaseScene(const Manifest& manifest, const std::string& scene) {
  const bool looks_like_file =
      scene.find('/') != std::string::npos || scene.ends_with(".gltf") || scene.ends_with(".glb");
  if (!looks_like_file) {
    if (std::optional<scenes::Scene> builtin = scenes::MakeBuiltinScene(scene)) return std::move(*builtin);
  }
  const fs::path file = manifest.folder / scene;
  std::error_code ec;
  if (!fs::exists(file, ec)) {
    std::string names;
    for (const scenes::BuiltinSceneInfo& info : scenes::BuiltinScenes())
      names += (names.empty() ? "" : ", ") + info.name;
    return core::MakeError("scene '" + scene + "': no built-in scene of that name (" + names +
                           ") and no file '" + file.string() + "'");
  }
  return scenes::LoadGltf(file.string());
}

// Scenes and prepared scenes shared by the cases of one run.
class SceneCache {
 public:
  explicit SceneCache(const Manifest& manifest) : manifest_(manifest) {}
  core::Expected<const scenes::Scene*> Get(const std::string& name) {
    auto it = scenes_.find(name);
    if (it == scenes_.end()) {
      core::Expected<scenes::Scene> scene = LoadCaseScene(manifest_, name);
      if (!scene) return core::MakeError(scene.error().message);
      it = scenes_.emplace(name, std::make_unique<scenes::Scene>(std::move(*scene))).first;
    }
    return it->second.get();
  }
  // The prepared scene of a frame case: the case's environment map if any (read as `--envmap` reads it), and
  // with spec.lightmap a quality, the scene's light map from the light-map cache (frame/lightmap_cache.h:
  // LightmapCacheDir(), baked there on first use, under the same environment).
  core::Expected<std::shared_ptr<const frame::PreparedScene>> Prepared(const CaseSpec& spec, int threads) {
    const std::string& name = spec.scene;
    std::string key =
        name + "\n" + std::to_string(spec.prt_strata) + "\n" + spec.lightmap + "\n" + spec.lightmap_source;
    if (!spec.envmap.empty()) {
      char angles[64];
      std::snprintf(angles, sizeof(angles), "\n%.17g\n%.17g", spec.envmap_rotation_deg,
                    spec.envmap_scale_stops);
      key += "\n" + spec.envmap + angles;
    }
    if (const auto it = prepared_.find(key); it != prepared_.end()) return it->second;
    core::Expected<const scenes::Scene*> scene = Get(name);
    if (!scene) return core::MakeError(scene.error().message);
    frame::PrepareOptions options;
    options.prt_strata = spec.prt_strata;
    options.threads = threads;
    scenes::Scene lit = **scene;
    if (!spec.envmap.empty()) {
      // The case's map, read as `--envmap` reads it (scenes/environment_map.h) and applied by the same rule.
      core::Expected<scenes::EnvironmentMapImage> map =
          scenes::ReadEnvironmentMap((manifest_.folder / spec.envmap).string());
      if (!map) return core::MakeError(map.error().message);
      lit.environment = scenes::MapEnvironment(
          lit.environment, std::make_shared<const scenes::EnvironmentMapImage>(std::move(*map)),
          spec.envmap_rotation_deg, spec.envmap_scale_stops);
    }
    if (spec.lightmap != "none") {
      frame::LightmapCacheRequest request;
      request.options.samples = *bake::LightmapQualitySamples(spec.lightmap);  // checked by the manifest
      request.options.quality = spec.lightmap;
      frame::FrameLightmapOptions frame_options;
      frame_options.source =
          spec.lightmap_source == "dxt5" ? frame::LightmapSource::kDxt5 : frame::LightmapSource::kFloat;
      core::Expected<std::shared_ptr<frame::FrameLightmap>> lightmap =
          frame::CachedFrameLightmap(lit, request, frame_options);
      if (!lightmap) return core::MakeError("scene '" + name + "': light map: " + lightmap.error().message);
      options.lightmap = std::move(*lightmap);
    }
    core::Expected<std::shared_ptr<const frame::PreparedScene>> made = frame::PrepareScene(lit, options);
    if (!made) return core::MakeError("scene '" + name + "': " + made.error().message);
    prepared_[key] = *made;
    return *made;
  }

 private:
  const Manifest& manifest_;
  std::map<std::string, std::unique_ptr<scenes::Scene>> scenes_;
  std::map<std::string, std::shared_ptr<const frame::PreparedScene>> prepared_;
};

core::Expected<RenderedCase> Render(SceneCache& cache, const CaseSpec& spec, int threads) {
  RenderedCase out;
  if (spec.scheme) {
    core::Expected<std::shared_ptr<const frame::PreparedScene>> prepared = cache.Prepared(spec, threads);
    if (!prepared) return core::MakeError(prepared.error().message);
    frame::FrameOptions options;
    options.scheme = *spec.scheme;
    options.width_px = spec.width_px;
    options.height_px = spec.height_px;
    options.msaa = spec.msaa;
    options.threads = threads;
    options.exposure_stops = spec.exposure_stops;
    options.bloom = spec.bloom;
    options.display = spec.display;
    options.float_blend =
        spec.float_blend == "skip" ? frame::FloatBlend::kSkipBlendedDraws : frame::FloatBlend::kEmulate;
    core::Expected<frame::FrameResult> result = frame::RenderFrame(**prepared, options);
    if (!result) return core::MakeError("scene '" + spec.scene + "': " + result.error().message);
    for (const raster::SurfaceImage& target : result->targets) {
      const std::vector<uint8_t> bytes = raster::SurfaceBytesLittleEndian(target);
      out.raw.insert(out.raw.end(), bytes.begin(), bytes.end());
    }
    out.display = std::move(result->display);
    return out;
  }
  core::Expected<const scenes::Scene*> scene = cache.Get(spec.scene);
  if (!scene) return core::MakeError(scene.error().message);
  const float aspect = static_cast<float>(spec.width_px) / static_cast<float>(spec.height_px);
  core::Expected<scenes::UnlitDraws> draws = scenes::BuildUnlitDraws(**scene, (*scene)->camera, aspect);
  if (!draws) return core::MakeError("scene '" + spec.scene + "': " + draws.error().message);
  raster::RendererOptions renderer_options;
  renderer_options.threads = threads;
  renderer_options.float_blend =
      spec.float_blend == "host" ? raster::FloatBlendPolicy::kHost : raster::FloatBlendPolicy::kRefuse;
  raster::Renderer renderer(renderer_options);
  const raster::TargetSetup targets =
      scenes::UnlitTargets(spec.width_px, spec.height_px, *spec.format, spec.msaa);
  core::Expected<raster::PassOutput> frame =
      scenes::RenderUnlit(renderer, targets, **scene, *draws, {0.0f, 0.0f, 0.0f, 1.0f});
  if (!frame) return core::MakeError("scene '" + spec.scene + "': " + frame.error().message);
  const raster::SurfaceImage& color = frame->colors.at(0);
  out.raw = raster::SurfaceBytesLittleEndian(color);
  out.display = raster::ToUnorm8Display(raster::DecodeSamplesAveraged(color));
  return out;
}

std::string Percent(uint64_t count, uint64_t total) {
  char text[32];
  std::snprintf(text, sizeof text, "%.3g %%",
                total > 0 ? 100.0 * static_cast<double>(count) / static_cast<double>(total) : 0.0);
  return text;
}

// Writes actual / expected / diff PNGs into the failure folder; returns the paths written.
std::vector<std::string> WriteFailureImages(const fs::path& folder, const std::string& name,
                                            const core::ImageRgba8& actual, const core::ImageRgba8* expected,
                                            std::string* problem) {
  std::vector<std::string> written;
  std::error_code ec;
  fs::create_directories(folder, ec);
  const auto put = [&](const std::string& suffix, const core::ImageRgba8& image) {
    const fs::path path = fs::absolute(folder / (name + suffix), ec);
    const core::Status s = core::WriteImagePng8(path.string(), image);
    if (s)
      written.push_back(path.string());
    else if (problem)
      *problem = s.error().message;
  };
  put("-actual.png", actual);
  if (expected) {
    put("-expected.png", *expected);
    if (expected->width == actual.width && expected->height == actual.height)
      put("-diff.png", DifferenceImage(actual, *expected));
  }
  return written;
}

CaseResult VerifyCase(const Manifest& manifest, SceneCache& cache, const CaseSpec& spec,
                      const RunOptions& options) {
  CaseResult r;
  r.name = spec.name;
  const auto start = std::chrono::steady_clock::now();
  const auto finish = [&](Outcome outcome, std::string message) {
    r.outcome = outcome;
    r.message = std::move(message);
    r.seconds = SecondsSince(start);
    if (spec.expected_failure && outcome != Outcome::kError) {
      if (outcome == Outcome::kPass) {
        r.outcome = Outcome::kUnexpectedPass;
        r.message += "; listed as an expected failure (" + *spec.expected_failure + "): take it off the list";
      } else {
        r.outcome = Outcome::kExpectedFailure;
        r.message = "expected failure (" + *spec.expected_failure + "): " + r.message;
      }
    }
    return r;
  };
  core::Expected<RenderedCase> rendered = Render(cache, spec, options.threads);
  if (!rendered) return finish(Outcome::kError, rendered.error().message);
  if (spec.raw_fnv1a64.empty() || !spec.raw_bytes)
    return finish(Outcome::kError, "no expected checksum in the manifest (run golden update)");
  const uint64_t hash = Fnv1a64(rendered->raw);
  if (*spec.raw_bytes != rendered->raw.size())
    return finish(Outcome::kSize, "raw targets are " + std::to_string(rendered->raw.size()) +
                                      " bytes, the manifest expects " + std::to_string(*spec.raw_bytes));
  const bool checksum_ok =
      std::find(spec.raw_fnv1a64.begin(), spec.raw_fnv1a64.end(), hash) != spec.raw_fnv1a64.end();
  if (checksum_ok) return finish(Outcome::kPass, "raw checksum " + Hex64(hash));
  const std::string mismatch =
      "raw checksum " + Hex64(hash) + " != expected " + Hex64(spec.raw_fnv1a64.front());
  const fs::path png = manifest.folder / spec.png;
  const core::Expected<core::ImageRgba8> expected = core::ReadImageRgba8(png.string());
  if (!expected) return finish(Outcome::kError, mismatch + "; expected image: " + expected.error().message);
  std::string problem;
  if (expected->width != rendered->display.width || expected->height != rendered->display.height) {
    r.images = WriteFailureImages(options.out_folder, spec.name, rendered->display, &*expected, &problem);
    if (!problem.empty()) return finish(Outcome::kError, mismatch + "; " + problem);
    return finish(Outcome::kSize, mismatch + "; display " + std::to_string(rendered->display.width) + "x" +
                                      std::to_string(rendered->display.height) + " vs expected " +
                                      std::to_string(expected->width) + "x" +
                                      std::to_string(expected->height));
  }
  if (!spec.tolerance) {
    r.images = WriteFailureImages(options.out_folder, spec.name, rendered->display, &*expected, &problem);
    if (!problem.empty()) return finish(Outcome::kError, mismatch + "; " + problem);
    return finish(Outcome::kFail, mismatch + " (no tolerance rule: exact bytes required)");
  }
  const DisplayDiff d = JudgeDisplay(rendered->display, *expected, *spec.tolerance);
  const std::string judged = mismatch + "; display: " + std::to_string(d.differing_px) + " px (" +
                             Percent(d.differing_px, d.pixels) + ") differ, max " +
                             std::to_string(d.max_error) + " codes; tolerance " +
                             DescribeRule(*spec.tolerance);
  if (d.verdict == Verdict::kPass) return finish(Outcome::kPass, judged + ": within");
  r.images = WriteFailureImages(options.out_folder, spec.name, rendered->display, &*expected, &problem);
  if (!problem.empty()) return finish(Outcome::kError, judged + "; " + problem);
  return finish(d.verdict == Verdict::kWarn ? Outcome::kWarn : Outcome::kFail, judged);
}

std::string XmlEscape(const std::string& text) {
  std::string out;
  for (unsigned char c : text) {
    switch (c) {
      case '&':
        out += "&amp;";
        break;
      case '<':
        out += "&lt;";
        break;
      case '>':
        out += "&gt;";
        break;
      case '"':
        out += "&quot;";
        break;
      case '\'':
        out += "&apos;";
        break;
      default:
        if (c < 0x20 && c != '\t' && c != '\n')
          out += ' ';  // not allowed in XML 1.0
        else
          out.push_back(static_cast<char>(c));
    }
  }
  return out;
}

std::string Seconds3(double s) {
  char text[32];
  std::snprintf(text, sizeof text, "%.3f", s);
  return text;
}

}  // namespace

const char* OutcomeName(Outcome outcome) {
  switch (outcome) {
    case Outcome::kPass:
      return "PASS";
    case Outcome::kWarn:
      return "WARN";
    case Outcome::kFail:
      return "FAIL";
    case Outcome::kSize:
      return "SIZE";
    case Outcome::kError:
      return "ERROR";
    case Outcome::kExpectedFailure:
      return "XFAIL";
    case Outcome::kUnexpectedPass:
      return "XPASS";
    case Outcome::kUpdated:
      return "UPDATED";
    case Outcome::kKept:
      return "KEPT";
  }
  return "?";
}

int OutcomeExit(Outcome outcome) {
  switch (outcome) {
    case Outcome::kWarn:
    case Outcome::kUnexpectedPass:
      return kExitWarn;
    case Outcome::kFail:
      return kExitFail;
    case Outcome::kSize:
      return kExitSize;
    case Outcome::kError:
      return kExitFileError;
    default:
      return kExitPass;
  }
}

core::Expected<RenderedCase> RenderCase(const Manifest& manifest, const CaseSpec& spec, int threads) {
  SceneCache cache(manifest);
  return Render(cache, spec, threads);
}

RunReport Verify(const fs::path& path, const RunOptions& options, std::string* error) {
  const auto start = std::chrono::steady_clock::now();
  RunReport report;
  report.manifest = path.string();
  const core::Expected<Manifest> manifest = LoadManifest(path);
  if (!manifest) {
    if (error) *error = manifest.error().message;
    report.exit_code = kExitFileError;
    return report;
  }
  SceneCache cache(*manifest);
  core::TerminalProgress progress("xenoscope golden");
  for (std::size_t i = 0; i < manifest->cases.size(); ++i) {
    const CaseSpec& spec = manifest->cases[i];
    if (options.progress)
      progress.Stage(spec.name + " (" + std::to_string(i + 1) + "/" + std::to_string(manifest->cases.size()) +
                     ")");
    CaseResult r = VerifyCase(*manifest, cache, spec, options);
    progress.Done();
    report.exit_code = std::max(report.exit_code, OutcomeExit(r.outcome));
    if (options.on_case) options.on_case(r);
    report.cases.push_back(std::move(r));
  }
  report.seconds = SecondsSince(start);
  return report;
}

RunReport Update(const fs::path& path, const RunOptions& options, std::string* error) {
  const auto start = std::chrono::steady_clock::now();
  RunReport report;
  report.manifest = path.string();
  const auto failed = [&](const std::string& message) {
    if (error) *error = message;
    report.exit_code = kExitFileError;
    report.seconds = SecondsSince(start);
    return report;
  };
  const core::Expected<Manifest> manifest = LoadManifest(path);
  if (!manifest) return failed(manifest.error().message);
  SceneCache cache(*manifest);
  core::TerminalProgress progress("xenoscope golden");
  std::vector<CaseUpdate> updates;
  std::vector<core::ImageRgba8> images;
  for (std::size_t i = 0; i < manifest->cases.size(); ++i) {
    const CaseSpec& spec = manifest->cases[i];
    CaseResult r;
    r.name = spec.name;
    const auto case_start = std::chrono::steady_clock::now();
    if (spec.expected_failure) {
      r.outcome = Outcome::kKept;
      r.message = "expected failure (" + *spec.expected_failure + "): expectation kept";
    } else {
      if (options.progress)
        progress.Stage(spec.name + " (" + std::to_string(i + 1) + "/" +
                       std::to_string(manifest->cases.size()) + ")");
      core::Expected<RenderedCase> rendered = Render(cache, spec, options.threads);
      progress.Done();
      if (!rendered)
        return failed(path.string() + ": " + spec.pointer + " (" + spec.name +
                      "): " + rendered.error().message);
      const uint64_t hash = Fnv1a64(rendered->raw);
      updates.push_back({spec.name, rendered->raw.size(), hash, spec.png});
      images.push_back(std::move(rendered->display));
      r.outcome = Outcome::kUpdated;
      r.message = "raw checksum " + Hex64(hash) + " (" + std::to_string(rendered->raw.size()) + " bytes), " +
                  spec.png;
    }
    r.seconds = SecondsSince(case_start);
    report.cases.push_back(std::move(r));
  }
  const core::Expected<std::string> text = RewriteManifest(path, updates);
  if (!text) return failed(text.error().message);
  for (std::size_t i = 0; i < updates.size(); ++i) {
    const core::Status s = core::WriteImagePng8((manifest->folder / updates[i].png).string(), images[i]);
    if (!s) return failed(s.error().message);
  }
  const core::Status s = core::WriteFileAtomically(
      path.string(), std::span<const uint8_t>(reinterpret_cast<const uint8_t*>(text->data()), text->size()));
  if (!s) return failed(s.error().message);
  if (options.on_case)
    for (const CaseResult& r : report.cases) options.on_case(r);
  report.seconds = SecondsSince(start);
  return report;
}

std::string CaseLine(const CaseResult& result) {
  std::string status = OutcomeName(result.outcome);
  status.resize(7, ' ');
  return status + " " + result.name + "  " + result.message;
}

std::string SummaryLine(const RunReport& report, const char* action) {
  std::map<std::string, int> counts;
  for (const CaseResult& r : report.cases) ++counts[OutcomeName(r.outcome)];
  std::string parts;
  for (const char* name : {"PASS", "XFAIL", "XPASS", "WARN", "FAIL", "SIZE", "ERROR", "UPDATED", "KEPT"}) {
    const auto it = counts.find(name);
    if (it == counts.end()) continue;
    parts += (parts.empty() ? "" : ", ") + std::to_string(it->second) + " " + name;
  }
  return std::string("golden ") + action + " " + report.manifest + ": " +
         std::to_string(report.cases.size()) + " cases" + (parts.empty() ? "" : ": " + parts) + " in " +
         Seconds3(report.seconds) + " s; exit " + std::to_string(report.exit_code);
}

std::string JunitXml(const RunReport& report) {
  uint64_t failures = 0, errors = 0, skipped = 0;
  for (const CaseResult& r : report.cases) {
    failures += r.outcome == Outcome::kFail || r.outcome == Outcome::kSize;
    errors += r.outcome == Outcome::kError;
    skipped += r.outcome == Outcome::kExpectedFailure;
  }
  const std::string suite = XmlEscape(fs::path(report.manifest).filename().string());
  const std::string counts = " tests=\"" + std::to_string(report.cases.size()) + "\" failures=\"" +
                             std::to_string(failures) + "\" errors=\"" + std::to_string(errors) +
                             "\" skipped=\"" + std::to_string(skipped) + "\" time=\"" +
                             Seconds3(report.seconds) + "\"";
  std::string xml = "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n";
  xml += "<testsuites name=\"xenoscope golden\"" + counts + ">\n";
  xml += "  <testsuite name=\"" + suite + "\"" + counts + ">\n";
  for (const CaseResult& r : report.cases) {
    xml += "    <testcase classname=\"" + suite + "\" name=\"" + XmlEscape(r.name) + "\" time=\"" +
           Seconds3(r.seconds) + "\"";
    std::string body;
    const std::string message = XmlEscape(std::string(OutcomeName(r.outcome)) + ": " + r.message);
    if (r.outcome == Outcome::kFail || r.outcome == Outcome::kSize)
      body += "      <failure message=\"" + message + "\" type=\"" + OutcomeName(r.outcome) + "\"/>\n";
    else if (r.outcome == Outcome::kError)
      body += "      <error message=\"" + message + "\" type=\"ERROR\"/>\n";
    else if (r.outcome == Outcome::kExpectedFailure)
      body += "      <skipped message=\"" + message + "\"/>\n";
    std::string out = XmlEscape(CaseLine(r)) + "\n";
    for (const std::string& image : r.images) out += "[[ATTACHMENT|" + XmlEscape(image) + "]]\n";
    body += "      <system-out>" + out + "</system-out>\n";
    xml += ">\n" + body + "    </testcase>\n";
  }
  xml += "  </testsuite>\n</testsuites>\n";
  return xml;
}

}  // namespace xs::golden
