// `xenoscope formats [--json]`: the render-target traits table, the depth formats, the exposure-range table
// of the HDR schemes beside the talk's values, and the defaults of every hardware unknown.
#include <cstdio>
#include <nlohmann/json.hpp>
#include <string>

#include "cli/commands.h"
#include "xenos_formats/exposure_range.h"
#include "xenos_formats/format_traits.h"
#include "xenos_formats/hardware_unknowns.h"
#include "xenos_formats/hdr_scheme.h"

namespace xs::cli {
namespace {

struct FormatsOptions {
  bool json = false;
  double threshold_percent = 1.5;
  double headroom_stops = 5.0;
  std::string fp16_range = "ieee";
};

std::string ChannelsText(const formats::ColorFormatTraits& t) {
  static constexpr const char* kNames = "RGBA";
  std::string out;
  for (std::size_t i = 0; i < 4; ++i) {
    const formats::ChannelLayout& c = t.channels[i];
    if (c.kind == formats::ChannelKind::kNone) continue;
    if (!out.empty()) out += ' ';
    out += kNames[i];
    out += ':';
    out += formats::ChannelKindName(c.kind);
    if (c.kind == formats::ChannelKind::kUnorm) out += std::to_string(c.bits);
  }
  return out;
}

std::string RangeText(float lo, float hi) {
  char buffer[64];
  std::snprintf(buffer, sizeof buffer, "[%g, %g]", static_cast<double>(lo), static_cast<double>(hi));
  return buffer;
}

std::string TargetsText(const formats::HdrScheme& scheme) {
  std::string out;
  for (int t = 0; t < scheme.TargetCount(); ++t) {
    if (t > 0) out += " + ";
    const formats::HdrTarget target = scheme.Target(t);
    out += target.format ? std::string(formats::ColorFormatName(*target.format)) : std::string("host f32x4");
  }
  return out;
}

const formats::TalkExposureEntry* TalkEntryFor(const std::string& name) {
  for (const formats::TalkExposureEntry& entry : formats::TalkExposureTable()) {
    if (entry.scheme == name) return &entry;
  }
  return nullptr;
}

int RunFormats(const FormatsOptions& options) {
  formats::XenosUnknowns unknowns;
  unknowns.fp16_range =
      options.fp16_range == "extended" ? formats::Fp16Range::kExtended131008 : formats::Fp16Range::kIeee65504;
  formats::ExposureCriterion criterion;
  criterion.banding_threshold = options.threshold_percent / 100.0;
  criterion.headroom_stops = options.headroom_stops;
  formats::ExposureCriterion no_headroom = criterion;
  no_headroom.headroom_stops = 0.0;

  nlohmann::json json;
  if (!options.json) {
    std::printf(
        "Colour render-target formats (RB_COLOR_INFO.format; sources: docs/evidence/xenos.md §1-2)\n");
    std::printf("%3s  %-32s %4s %4s  %-44s %-16s %-5s %-5s %-15s %s\n", "#", "format", "bpp", "B/px",
                "channels", "storage", "add", "other", "blend precision", "RGB range");
  }
  for (const formats::ColorFormatTraits& t : formats::kColorFormatTraits) {
    const std::string name(formats::ColorFormatName(t.format));
    if (options.json) {
      json["formats"].push_back(
          {{"number", static_cast<int>(t.format)},
           {"name", name},
           {"bits_per_pixel", t.bits_per_pixel},
           {"bytes_per_pixel", t.BytesPerPixel()},
           {"channel_count", t.channel_count},
           {"channels", ChannelsText(t)},
           {"storage_format", std::string(formats::ColorFormatName(t.storage_format))},
           {"blend_rate_add", std::string(formats::BlendRateName(t.blend_rate_add))},
           {"blend_rate_other", std::string(formats::BlendRateName(t.blend_rate_other))},
           {"blendable", t.Blendable()},
           {"blend_precision", std::string(formats::BlendPrecisionName(t.blend_precision))},
           {"rgb_min", t.rgb_min},
           {"rgb_max", t.rgb_max},
           {"summary", std::string(t.summary)}});
    } else {
      std::printf("%3d  %-32s %4u %4u  %-44s %-16s %-5s %-5s %-15s %s\n", static_cast<int>(t.format),
                  name.c_str(), t.bits_per_pixel, t.BytesPerPixel(), ChannelsText(t).c_str(),
                  std::string(formats::ColorFormatName(t.storage_format)).c_str(),
                  std::string(formats::BlendRateName(t.blend_rate_add)).c_str(),
                  std::string(formats::BlendRateName(t.blend_rate_other)).c_str(),
                  std::string(formats::BlendPrecisionName(t.blend_precision)).c_str(),
                  RangeText(t.rgb_min, t.rgb_max).c_str());
    }
  }
  if (!options.json) std::printf("\nDepth formats (RB_DEPTH_INFO.depth_format; docs/evidence/xenos.md §3)\n");
  for (const formats::DepthFormatTraits& d : formats::kDepthFormatTraits) {
    if (options.json) {
      json["depth_formats"].push_back({{"number", static_cast<int>(d.format)},
                                       {"name", std::string(formats::DepthFormatName(d.format))},
                                       {"bits_per_pixel", d.bits_per_pixel},
                                       {"summary", std::string(d.summary)}});
    } else {
      std::printf("%3d  %-8s %4u  %s\n", static_cast<int>(d.format),
                  std::string(formats::DepthFormatName(d.format)).c_str(), d.bits_per_pixel,
                  std::string(d.summary).c_str());
    }
  }

  if (!options.json) {
    std::printf(
        "\nExposure range of the HDR schemes (model: stops below white whose relative step, averaged over "
        "one "
        "stop,\nis <= %.3g %%; white = max level / 2^%g; 'no headroom' puts white at the max level)\n",
        options.threshold_percent, options.headroom_stops);
    std::printf("%-9s %-40s %5s %9s %7s %11s %6s  %s\n", "scheme", "targets", "bpp", "max", "stops",
                "no-headroom", "talk", "agreement");
  }
  for (const formats::HdrScheme& scheme : formats::AllHdrSchemes()) {
    const std::string name = scheme.Name();
    const formats::ValueLadder ladder = formats::ValueLadder::ForScheme(scheme, unknowns);
    const formats::ExposureRange range = formats::ComputeExposureRange(ladder, criterion);
    const formats::ExposureRange open = formats::ComputeExposureRange(ladder, no_headroom);
    uint32_t bpp = 0;
    for (int t = 0; t < scheme.TargetCount(); ++t) bpp += scheme.Target(t).BitsPerPixel();
    const formats::TalkExposureEntry* talk = TalkEntryFor(name);
    if (options.json) {
      nlohmann::json row = {{"scheme", name},
                            {"targets", TargetsText(scheme)},
                            {"bits_per_pixel", bpp},
                            {"max_value", range.max_value},
                            {"white", range.white},
                            {"stops", range.usable_stops},
                            {"stops_no_headroom", open.usable_stops}};
      if (talk) {
        row["talk_stops"] = talk->talk_stops;
        row["talk_label"] = std::string(talk->talk_label);
        row["note"] = std::string(talk->note);
      }
      json["exposure_range"].push_back(row);
    } else {
      char talk_text[16] = "-";
      if (talk) std::snprintf(talk_text, sizeof talk_text, "%g", talk->talk_stops);
      std::printf("%-9s %-40s %5u %9.4g %7.2f %11.2f %6s  %s\n", name.c_str(), TargetsText(scheme).c_str(),
                  bpp, range.max_value, range.usable_stops, open.usable_stops, talk_text,
                  talk ? std::string(talk->note).c_str() : "not in the talk's table (reference)");
    }
  }

  const formats::XenosUnknowns defaults;
  if (options.json) {
    json["criterion"] = {{"banding_threshold", criterion.banding_threshold},
                         {"headroom_stops", criterion.headroom_stops},
                         {"window_stops", criterion.window_stops}};
    json["unknowns"] = {
        {"fp16_range", formats::Fp16RangeName(unknowns.fp16_range)},
        {"fp16_rounding",
         defaults.fp16_rounding == formats::Fp16Rounding::kNearestEven ? "nearest-even" : "toward-zero"},
        {"float7e3_rounding", "xenia-shift-then-rne"},
        {"depth20e4_rounding", "nearest-even"},
        {"nan_policy", "zero"},
        {"blend_precision", "f32"},
        {"quantize_source_before_blend", defaults.quantize_source_before_blend}};
    std::printf("%s\n", json.dump(2).c_str());
  } else {
    std::printf(
        "\nHardware unknowns and their defaults (xenos_formats/hardware_unknowns.h): fp16 range %s (IEEE "
        "+-65504 "
        "as Xenia;\nextended 131008 selectable), fp16 rounding nearest-even, 7e3 denormals Xenia "
        "shift-then-RNE "
        "(7e3-exact selectable),\n20e4 nearest-even (truncate selectable), NaN -> 0, blending in f32, shader "
        "output not quantised before blending.\n",
        formats::Fp16RangeName(unknowns.fp16_range));
  }
  return 0;
}

}  // namespace

void AddFormatsCommand(CLI::App& app, int& exit_code) {
  auto options = std::make_shared<FormatsOptions>();
  CLI::App* cmd = app.add_subcommand("formats",
                                     "Traits of every render-target format and the exposure range "
                                     "of each HDR scheme");
  cmd->add_flag("--json", options->json, "Print JSON instead of tables");
  cmd->add_option("--threshold", options->threshold_percent, "Banding threshold of the exposure model, in %")
      ->check(CLI::Range(0.001, 100.0))
      ->capture_default_str();
  cmd->add_option("--headroom", options->headroom_stops, "Stops reserved above white")
      ->check(CLI::Range(0.0, 64.0))
      ->capture_default_str();
  cmd->add_option("--fp16-range", options->fp16_range,
                  "Xenos fp16 range policy: ieee (65504) or extended (131008)")
      ->check(CLI::IsMember({"ieee", "extended"}))
      ->capture_default_str();
  cmd->callback([options, &exit_code] { exit_code = RunFormats(*options); });
}

}  // namespace xs::cli
