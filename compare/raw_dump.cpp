#include "compare/raw_dump.h"

#include <zlib.h>

#include <bit>
#include <cstdio>
#include <fstream>
#include <iterator>
#include <nlohmann/json.hpp>
#include <span>

#include "core/atomic_file.h"
#include "xenos_formats/f32_bits.h"
#include "xenos_formats/format_traits.h"

namespace xs::compare {
namespace {

namespace fs = std::filesystem;
static_assert(std::endian::native == std::endian::little,
              "raw dumps are written as host little-endian words");

uint32_t Crc32(std::span<const uint8_t> bytes) {
  uLong crc = crc32(0L, Z_NULL, 0);
  constexpr std::size_t kChunk = std::size_t{1} << 30;  // crc32 takes a uInt length
  for (std::size_t at = 0; at < bytes.size(); at += kChunk) {
    const std::size_t n = std::min(kChunk, bytes.size() - at);
    crc = crc32(crc, bytes.data() + at, static_cast<uInt>(n));
  }
  return static_cast<uint32_t>(crc);
}

// The raw index's channel kind names (report/web/decoders.js keys on them).
const char* RawChannelKindName(formats::ChannelKind kind) {
  switch (kind) {
    case formats::ChannelKind::kNone:
      return "none";
    case formats::ChannelKind::kUnorm:
      return "unorm";
    case formats::ChannelKind::kPwlGamma8:
      return "pwl_gamma8";
    case formats::ChannelKind::kFloat7e3:
      return "float7e3";
    case formats::ChannelKind::kFixed16:
      return "fixed16";
    case formats::ChannelKind::kXenosHalf:
      return "xenos_half";
    case formats::ChannelKind::kFloat32:
      return "float32";
  }
  return "?";
}

std::string Hex32(uint32_t bits) {
  char buffer[16];
  std::snprintf(buffer, sizeof buffer, "%08x", bits);
  return buffer;
}

}  // namespace

core::Expected<std::vector<RawTarget>> WriteRawTargets(const fs::path& folder, const std::string& stem,
                                                       const std::vector<raster::SurfaceImage>& targets) {
  const fs::path raw = folder / kRawFolderName;
  std::error_code ec;
  fs::create_directories(raw, ec);
  if (ec) return core::MakeError("cannot write '" + raw.string() + "': " + ec.message());
  std::vector<RawTarget> out;
  for (std::size_t t = 0; t < targets.size(); ++t) {
    const raster::SurfaceImage& image = targets[t];
    RawTarget entry;
    entry.file = stem + ".rt" + std::to_string(t) + ".bin";
    entry.format = image.color_format;
    entry.samples = image.samples;
    entry.words_per_sample = image.words_per_sample;
    const std::span<const uint8_t> bytes(reinterpret_cast<const uint8_t*>(image.words.data()),
                                         image.words.size() * sizeof(uint32_t));
    entry.crc32 = Crc32(bytes);
    const core::Status written = core::WriteFileAtomically((raw / entry.file).string(), bytes);
    if (!written) return core::MakeError(written.error().message);
    out.push_back(entry);
  }
  return out;
}

std::string RawIndexJson(const RawDump& dump) {
  nlohmann::ordered_json schemes = nlohmann::ordered_json::array();
  for (const RawScheme& s : dump.schemes) {
    nlohmann::ordered_json targets = nlohmann::ordered_json::array();
    for (const RawTarget& t : s.targets) {
      nlohmann::ordered_json channels = nlohmann::ordered_json::array();
      for (const formats::ChannelLayout& c : formats::Traits(t.format).channels) {
        channels.push_back(
            {{"kind", RawChannelKindName(c.kind)}, {"bits", c.bits}, {"shift", c.shift}, {"word", c.word}});
      }
      targets.push_back({{"file", t.file},
                         {"format", std::string(formats::ColorFormatName(t.format))},
                         {"samples", t.samples},
                         {"words_per_sample", t.words_per_sample},
                         {"crc32", Hex32(t.crc32)},
                         {"channels", channels}});
    }
    const formats::DualTargetOptions& d = s.scheme.dual;
    schemes.push_back(
        {{"name", s.name},
         {"kind", formats::HdrSchemeKindName(s.scheme.kind)},
         {"multiplier_log2", s.scheme.kind == formats::HdrSchemeKind::kDual ? d.multiplier_log2 : 0},
         {"rt0_gamma2", d.rt0_gamma2},
         {"rt1_gamma2", d.rt1_gamma2},
         {"reconstruction",
          d.reconstruction == formats::DualReconstruction::kMax ? "max" : "ldr_below_white"},
         {"targets", targets}});
  }
  const nlohmann::ordered_json root = {
      {"format", "xenoscope-raw"},
      {"version", 1},
      {"width", dump.width_px},
      {"height", dump.height_px},
      {"exposure_stops", dump.exposure_stops},
      {"inverse_exposure", dump.inverse_exposure},
      {"inverse_exposure_bits", Hex32(formats::F32Bits(dump.inverse_exposure))},
      {"schemes", schemes}};
  return root.dump(1) + "\n";
}

core::Status WriteRawIndex(const fs::path& folder, const RawDump& dump) {
  const std::string text = RawIndexJson(dump);
  return core::WriteFileAtomically(
      (folder / kRawFolderName / kRawIndexFileName).string(),
      std::span<const uint8_t>(reinterpret_cast<const uint8_t*>(text.data()), text.size()));
}

core::Expected<RawDump> ReadRawIndex(const fs::path& folder) {
  const fs::path path = folder / kRawFolderName / kRawIndexFileName;
  const std::string shown = path.string();
  std::ifstream in(path, std::ios::binary);
  if (!in) return core::MakeError("'" + shown + "': no raw index (not a compare folder of this version?)");
  nlohmann::json root = nlohmann::json::parse(in, nullptr, false);
  if (root.is_discarded() || !root.is_object()) return core::MakeError("'" + shown + "': not valid JSON");
  const auto bad = [&](const std::string& what) -> core::Expected<RawDump> {
    return core::MakeError("'" + shown + "': " + what);
  };
  try {
    if (root.value("format", "") != "xenoscope-raw" || root.value("version", 0) != 1)
      return bad("not a xenoscope raw index of version 1");
    RawDump dump;
    dump.width_px = root.at("width").get<uint32_t>();
    dump.height_px = root.at("height").get<uint32_t>();
    if (dump.width_px == 0 || dump.height_px == 0 || dump.width_px > 8192 || dump.height_px > 8192)
      return bad("width/height outside 1..8192");
    dump.exposure_stops = root.at("exposure_stops").get<float>();
    const uint32_t inverse_bits =
        static_cast<uint32_t>(std::stoul(root.at("inverse_exposure_bits").get<std::string>(), nullptr, 16));
    dump.inverse_exposure = formats::F32FromBits(inverse_bits);
    for (const nlohmann::json& s : root.at("schemes")) {
      RawScheme scheme;
      scheme.name = s.at("name").get<std::string>();
      const std::string kind = s.at("kind").get<std::string>();
      bool known = false;
      for (formats::HdrSchemeKind k :
           {formats::HdrSchemeKind::kFp32, formats::HdrSchemeKind::k16f, formats::HdrSchemeKind::k7e3,
            formats::HdrSchemeKind::k10bit, formats::HdrSchemeKind::k8bit, formats::HdrSchemeKind::k16bit,
            formats::HdrSchemeKind::kDual}) {
        if (kind == formats::HdrSchemeKindName(k)) {
          scheme.scheme.kind = k;
          known = true;
        }
      }
      if (!known) return bad("scheme '" + scheme.name + "': unknown kind '" + kind + "'");
      formats::DualTargetOptions& d = scheme.scheme.dual;
      d.multiplier_log2 = s.at("multiplier_log2").get<int>();
      d.rt0_gamma2 = s.at("rt0_gamma2").get<bool>();
      d.rt1_gamma2 = s.at("rt1_gamma2").get<bool>();
      d.reconstruction = s.at("reconstruction").get<std::string>() == "max"
                             ? formats::DualReconstruction::kMax
                             : formats::DualReconstruction::kLdrBelowWhite;
      for (const nlohmann::json& t : s.at("targets")) {
        RawTarget target;
        target.file = t.at("file").get<std::string>();
        if (target.file.find('/') != std::string::npos || target.file.starts_with("."))
          return bad("scheme '" + scheme.name + "': bad file name '" + target.file + "'");
        const std::optional<formats::ColorFormat> format =
            formats::ParseColorFormat(t.at("format").get<std::string>());
        if (!format) return bad("scheme '" + scheme.name + "': unknown format");
        target.format = *format;
        target.samples = t.at("samples").get<uint32_t>();
        target.words_per_sample = t.at("words_per_sample").get<uint32_t>();
        if ((target.samples != 1 && target.samples != 2 && target.samples != 4) ||
            target.words_per_sample != formats::Traits(*format).bits_per_pixel / 32)
          return bad("scheme '" + scheme.name + "': bad samples or words per sample");
        target.crc32 = static_cast<uint32_t>(std::stoul(t.at("crc32").get<std::string>(), nullptr, 16));
        scheme.targets.push_back(target);
      }
      if (scheme.targets.size() != (scheme.scheme.kind == formats::HdrSchemeKind::kFp32
                                        ? 2u
                                        : static_cast<std::size_t>(scheme.scheme.TargetCount())))
        return bad("scheme '" + scheme.name + "': wrong number of targets");
      dump.schemes.push_back(scheme);
    }
    if (dump.schemes.empty() || dump.schemes.front().scheme.kind != formats::HdrSchemeKind::kFp32)
      return bad("the first scheme must be the fp32 reference");
    return dump;
  } catch (const std::exception& e) {  // nlohmann::json type/out_of_range errors, std::stoul
    return bad(std::string("missing or bad field (") + e.what() + ")");
  }
}

core::Expected<std::vector<uint32_t>> ReadRawWords(const fs::path& folder, const RawDump& dump,
                                                   const RawTarget& target) {
  const fs::path path = folder / kRawFolderName / target.file;
  const std::string shown = path.string();
  const uint64_t words = uint64_t{dump.width_px} * dump.height_px * target.samples * target.words_per_sample;
  std::ifstream in(path, std::ios::binary);
  if (!in) return core::MakeError("'" + shown + "': cannot open");
  std::error_code ec;
  const uintmax_t size = fs::file_size(path, ec);
  if (ec || size != words * 4)
    return core::MakeError("'" + shown + "': " + std::to_string(ec ? 0 : size) + " bytes, expected " +
                           std::to_string(words * 4) + " (corrupt raw file)");
  std::vector<uint32_t> out(static_cast<std::size_t>(words));
  in.read(reinterpret_cast<char*>(out.data()), static_cast<std::streamsize>(words * 4));
  if (!in) return core::MakeError("'" + shown + "': read failed");
  const uint32_t crc =
      Crc32(std::span<const uint8_t>(reinterpret_cast<const uint8_t*>(out.data()), out.size() * 4));
  if (crc != target.crc32) return core::MakeError("'" + shown + "': crc32 mismatch (corrupt raw file)");
  return out;
}

}  // namespace xs::compare
