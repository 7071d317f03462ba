#include "bake/lightmap/lightmap_files.h"

#include <OpenEXR/ImfChannelList.h>
#include <OpenEXR/ImfFrameBuffer.h>
#include <OpenEXR/ImfHeader.h>
#include <OpenEXR/ImfIO.h>
#include <OpenEXR/ImfInputFile.h>
#include <OpenEXR/ImfOutputFile.h>

#include <algorithm>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <nlohmann/json.hpp>
#include <optional>

#include "bake/lightmap/lightmap_compress.h"
#include "core/atomic_file.h"

namespace xs::bake {
namespace {

class MemoryOStream : public Imf::OStream {
 public:
  MemoryOStream() : Imf::OStream("memory") {}
  void write(const char c[], int n) override {
    if (pos_ + static_cast<size_t>(n) > bytes_.size()) bytes_.resize(pos_ + static_cast<size_t>(n));
    std::memcpy(bytes_.data() + pos_, c, static_cast<size_t>(n));
    pos_ += static_cast<size_t>(n);
  }
  uint64_t tellp() override { return pos_; }
  void seekp(uint64_t pos) override { pos_ = pos; }
  const std::vector<uint8_t>& Bytes() const { return bytes_; }

 private:
  std::vector<uint8_t> bytes_;
  size_t pos_ = 0;
};

struct NamedChannel {
  std::string name;
  const std::vector<float>* data;
};

core::Status WriteExr(const std::string& path, uint32_t width, uint32_t height,
                      const std::vector<NamedChannel>& channels) {
  try {
    Imf::Header header(static_cast<int>(width), static_cast<int>(height));
    header.compression() = Imf::ZIP_COMPRESSION;
    Imf::FrameBuffer frame;
    for (const NamedChannel& c : channels) {
      header.channels().insert(c.name, Imf::Channel(Imf::FLOAT));
      frame.insert(c.name,
                   Imf::Slice(Imf::FLOAT, const_cast<char*>(reinterpret_cast<const char*>(c.data->data())),
                              sizeof(float), sizeof(float) * width));
    }
    MemoryOStream stream;
    {
      Imf::OutputFile file(stream, header);
      file.setFrameBuffer(frame);
      file.writePixels(static_cast<int>(height));
    }
    return core::WriteFileAtomically(path, stream.Bytes());
  } catch (const std::exception& e) {
    std::string what = e.what();
    std::replace(what.begin(), what.end(), '\n', ' ');
    return core::MakeError("cannot write '" + path + "': " + what);
  }
}

std::string Hex64(uint64_t v) {
  char text[17];
  std::snprintf(text, sizeof(text), "%016llx", static_cast<unsigned long long>(v));
  return text;
}

constexpr const char* kChannelSuffix[3] = {".R", ".G", ".B"};
constexpr const char* kAxisSuffix[3] = {".X", ".Y", ".Z"};

// --- binary helpers
void PutBytes(std::vector<uint8_t>& out, const void* p, size_t n) {
  const auto* b = static_cast<const uint8_t*>(p);
  out.insert(out.end(), b, b + n);
}
template <typename T>
void Put(std::vector<uint8_t>& out, const T& v) {
  PutBytes(out, &v, sizeof(T));
}
struct Reader {
  const std::vector<uint8_t>& bytes;
  size_t pos = 0;
  bool ok = true;
  template <typename T>
  T Get() {
    T v{};
    if (pos + sizeof(T) > bytes.size()) {
      ok = false;
      return v;
    }
    std::memcpy(&v, bytes.data() + pos, sizeof(T));
    pos += sizeof(T);
    return v;
  }
  std::string String() {
    const auto n = Get<uint32_t>();
    if (!ok || pos + n > bytes.size()) {
      ok = false;
      return {};
    }
    std::string s(reinterpret_cast<const char*>(bytes.data() + pos), n);
    pos += n;
    return s;
  }
};
void PutString(std::vector<uint8_t>& out, const std::string& s) {
  Put(out, static_cast<uint32_t>(s.size()));
  PutBytes(out, s.data(), s.size());
}

// The plan as bytes (also what plan_hash hashes).
std::vector<uint8_t> PlanBytes(const LightmapPlan& plan) {
  std::vector<uint8_t> out;
  PutString(out, plan.scene_source);
  Put(out, plan.scene_hash);
  PutString(out, plan.options_json);
  Put(out, plan.setup_rays);
  Put(out, static_cast<uint32_t>(plan.pages.size()));
  for (const LightmapPageSize& p : plan.pages) {
    Put(out, p.width);
    Put(out, p.height);
  }
  Put(out, static_cast<uint32_t>(plan.meshes.size()));
  for (const LightmapPlanMesh& m : plan.meshes) {
    PutString(out, m.name);
    Put(out, m.node);
    Put(out, m.mesh);
    Put(out, m.primitive);
    Put(out, static_cast<uint8_t>(m.lightmapped));
    Put(out, static_cast<uint8_t>(m.from_texcoord1));
    Put(out, m.charts);
    Put(out, static_cast<uint32_t>(m.page_bounds.size()));
    for (const LightmapChartRect& r : m.page_bounds) {
      Put(out, r.page);
      Put(out, r.x0);
      Put(out, r.y0);
      Put(out, r.x1);
      Put(out, r.y1);
    }
  }
  Put(out, static_cast<uint64_t>(plan.texels.size()));
  for (const LightmapPlanTexel& t : plan.texels) {
    Put(out, t.page);
    Put(out, t.x);
    Put(out, t.y);
    Put(out, static_cast<uint8_t>(t.state));
    Put(out, t.position);
    Put(out, t.normal);
  }
  Put(out, static_cast<uint64_t>(plan.seams.size()));
  for (const auto& [a, b] : plan.seams) {
    Put(out, a);
    Put(out, b);
  }
  return out;
}

bool ReadPlan(Reader& r, LightmapPlan& plan) {
  plan.scene_source = r.String();
  plan.scene_hash = r.Get<uint64_t>();
  plan.options_json = r.String();
  const std::optional<LightmapOptions> options = LightmapOptionsFromJson(plan.options_json);
  if (!options) return false;
  plan.options = *options;
  plan.setup_rays = r.Get<uint64_t>();
  const auto pages = r.Get<uint32_t>();
  if (!r.ok || pages > (1u << 16)) return false;
  for (uint32_t i = 0; i < pages && r.ok; ++i) plan.pages.push_back({r.Get<uint32_t>(), r.Get<uint32_t>()});
  const auto meshes = r.Get<uint32_t>();
  if (!r.ok || meshes > (1u << 24)) return false;
  for (uint32_t i = 0; i < meshes && r.ok; ++i) {
    LightmapPlanMesh m;
    m.name = r.String();
    m.node = r.Get<int>();
    m.mesh = r.Get<int>();
    m.primitive = r.Get<int>();
    m.lightmapped = r.Get<uint8_t>() != 0;
    m.from_texcoord1 = r.Get<uint8_t>() != 0;
    m.charts = r.Get<uint32_t>();
    const auto rects = r.Get<uint32_t>();
    if (!r.ok || rects > pages) return false;
    for (uint32_t k = 0; k < rects; ++k) {
      LightmapChartRect rect;
      rect.page = r.Get<uint32_t>();
      rect.x0 = r.Get<uint32_t>();
      rect.y0 = r.Get<uint32_t>();
      rect.x1 = r.Get<uint32_t>();
      rect.y1 = r.Get<uint32_t>();
      m.page_bounds.push_back(rect);
    }
    plan.meshes.push_back(std::move(m));
  }
  const auto texels = r.Get<uint64_t>();
  if (!r.ok || texels > (r.bytes.size() - r.pos) / 37 + 1) return false;
  plan.texels.resize(texels);
  for (LightmapPlanTexel& t : plan.texels) {
    t.page = r.Get<uint32_t>();
    t.x = r.Get<uint32_t>();
    t.y = r.Get<uint32_t>();
    t.state = static_cast<LightmapTexelState>(r.Get<uint8_t>());
    t.position = r.Get<glm::vec3>();
    t.normal = r.Get<glm::vec3>();
    if (t.page >= plan.pages.size() || t.x >= plan.pages[t.page].width || t.y >= plan.pages[t.page].height)
      return false;
  }
  const auto seams = r.Get<uint64_t>();
  if (!r.ok || seams > (r.bytes.size() - r.pos) / 8) return false;
  plan.seams.resize(seams);
  for (auto& [a, b] : plan.seams) {
    a = r.Get<uint32_t>();
    b = r.Get<uint32_t>();
    if (a >= b || b >= plan.texels.size()) return false;
  }
  return r.ok;
}

uint64_t Fnv64(const std::vector<uint8_t>& bytes) {
  uint64_t h = 0xcbf29ce484222325ull;
  for (uint8_t b : bytes) {
    h ^= b;
    h *= 0x100000001b3ull;
  }
  return h;
}

constexpr char kShardMagic[8] = {'X', 'S', 'L', 'M', 'S', 'H', 'R', 'D'};
constexpr uint32_t kShardVersion = 3;  // 2: the plan carries seam pairs; 3: the plan only in shard 0

}  // namespace

std::string LightmapPageFileName(size_t page) { return "lightmap_page" + std::to_string(page) + ".exr"; }
std::string LightmapShippedFileName(size_t page) {
  return "lightmap_page" + std::to_string(page) + "_shipped.exr";
}

std::string LightmapJson(const LightmapPlan& plan, const LightmapResult& result, bool compress) {
  nlohmann::ordered_json j;
  j["format"] = "xenoscope-lightmap";
  j["version"] = kLightmapFormatVersion;
  j["scene"] = plan.scene_source;
  j["scene_hash"] = Hex64(plan.scene_hash);
  j["options"] = nlohmann::ordered_json::parse(plan.options_json);
  j["basis"] =
      "order-2 real SH, Condon-Shortley phase, coefficient i = l(l+1)+m, of incident radiance over the "
      "hemisphere of the texel normal (lower hemisphere zero)";
  j["units"] = "scene radiance, cd/m2 (the frame's units)";
  nlohmann::ordered_json pages = nlohmann::ordered_json::array();
  for (size_t p = 0; p < result.pages.size(); ++p) {
    const LightmapPageImage& page = result.pages[p];
    pages.push_back({{"index", p},
                     {"width", page.width},
                     {"height", page.height},
                     {"file", LightmapPageFileName(p)},
                     {"shipped_file", LightmapShippedFileName(p)},
                     {"texels_valid", page.count_valid},
                     {"texels_invalid", page.count_invalid},
                     {"texels_filled", page.count_filled}});
    if (compress) {  // Halo's DXT5 pages (lightmap_compress.h): files and range constants
      nlohmann::ordered_json files = nlohmann::ordered_json::array();
      for (int k = 0; k < kLightmapCompressedVectors; ++k)
        files.push_back({LightmapDdsFileName(p, k, false), LightmapDdsFileName(p, k, true)});
      pages.back()["dxt5"] = {{"files", files}, {"range", LightmapCompressionRanges(page)}};
    }
  }
  j["pages"] = pages;
  nlohmann::ordered_json meshes = nlohmann::ordered_json::array();
  for (const LightmapPlanMesh& m : plan.meshes) {
    nlohmann::ordered_json rects = nlohmann::ordered_json::array();
    for (const LightmapChartRect& r : m.page_bounds) {
      const double w = plan.pages[r.page].width, h = plan.pages[r.page].height;
      rects.push_back({{"page", r.page},
                       {"x0", r.x0},
                       {"y0", r.y0},
                       {"x1", r.x1},
                       {"y1", r.y1},
                       {"uv", {r.x0 / w, r.y0 / h, r.x1 / w, r.y1 / h}}});
    }
    meshes.push_back(
        {{"name", m.name},
         {"node", m.node},
         {"mesh", m.mesh},
         {"primitive", m.primitive},
         {"lightmapped", m.lightmapped},
         {"uv_source", !m.lightmapped ? "none" : (m.from_texcoord1 ? "TEXCOORD_1" : "generated")},
         {"charts", m.charts},
         {"rects", rects}});
  }
  j["meshes"] = meshes;
  j["rays_traced"] = result.rays;
  return j.dump(2) + "\n";
}

core::Status WriteLightmapFolder(const std::string& dir, const LightmapPlan& plan,
                                 const LightmapResult& result, double seconds, uint32_t threads,
                                 bool compress) {
  if (compress) {
    if (core::Status s = WriteCompressedLightmapPages(dir, result); !s) return s;
  }
  for (size_t p = 0; p < result.pages.size(); ++p) {
    const LightmapPageImage& page = result.pages[p];
    std::vector<std::string> names;
    std::vector<NamedChannel> channels;
    for (size_t i = 0; i < 9; ++i) {
      for (size_t c = 0; c < 3; ++c)
        channels.push_back({"sh" + std::to_string(i) + kChannelSuffix[c], &page.sh[3 * i + c]});
    }
    for (size_t c = 0; c < 3; ++c) channels.push_back({std::string("P") + kAxisSuffix[c], &page.position[c]});
    for (size_t c = 0; c < 3; ++c) channels.push_back({std::string("N") + kAxisSuffix[c], &page.normal[c]});
    channels.push_back({"valid", &page.valid});
    const std::string path = (std::filesystem::path(dir) / LightmapPageFileName(p)).string();
    if (core::Status s = WriteExr(path, page.width, page.height, channels); !s) return s;
    std::vector<NamedChannel> shipped;
    for (size_t i = 0; i < 4; ++i) {
      for (size_t c = 0; c < 3; ++c)
        shipped.push_back({"lsh" + std::to_string(i) + kChannelSuffix[c], &page.linear[3 * i + c]});
    }
    for (size_t c = 0; c < 3; ++c)
      shipped.push_back({std::string("dominant") + kChannelSuffix[c], &page.dominant[c]});
    const std::string shipped_path = (std::filesystem::path(dir) / LightmapShippedFileName(p)).string();
    if (core::Status s = WriteExr(shipped_path, page.width, page.height, shipped); !s) return s;
  }
  nlohmann::ordered_json run;
  run["seconds"] = seconds;
  run["rays_traced"] = result.rays;
  run["mrays_per_second"] = seconds > 0.0 ? static_cast<double>(result.rays) / seconds / 1e6 : 0.0;
  run["threads"] = threads;
  const std::string run_text = run.dump(2) + "\n";
  const std::string run_path = (std::filesystem::path(dir) / "lightmap_run.json").string();
  if (core::Status s = core::WriteFileAtomically(
          run_path, std::span(reinterpret_cast<const uint8_t*>(run_text.data()), run_text.size()));
      !s)
    return s;
  const std::string text = LightmapJson(plan, result, compress);
  return core::WriteFileAtomically((std::filesystem::path(dir) / "lightmap.json").string(),
                                   std::span(reinterpret_cast<const uint8_t*>(text.data()), text.size()));
}

core::Status WriteLightmapShard(const std::string& path, const LightmapPlan& plan, uint32_t index,
                                uint32_t count, const std::vector<LightmapTexelSum>& sums) {
  const std::vector<uint8_t> plan_bytes = PlanBytes(plan);
  nlohmann::ordered_json header;
  header["scene"] = plan.scene_source;
  header["scene_hash"] = Hex64(plan.scene_hash);
  header["options"] = plan.options_json;
  header["plan_hash"] = Hex64(Fnv64(plan_bytes));
  header["shard"] = index;
  header["count"] = count;
  header["texels"] = sums.size();
  header["plan_texels"] = plan.texels.size();
  const std::string header_text = header.dump();
  std::vector<uint8_t> out;
  PutBytes(out, kShardMagic, sizeof(kShardMagic));
  Put(out, kShardVersion);
  PutString(out, header_text);
  // The plan (37 bytes a texel) once, in shard 0; the others name it by plan_hash.
  if (index == 0) out.insert(out.end(), plan_bytes.begin(), plan_bytes.end());
  for (const LightmapTexelSum& s : sums) {
    PutBytes(out, s.sh.data(), sizeof(double) * s.sh.size());
    Put(out, s.rays);
  }
  return core::WriteFileAtomically(path, out);
}

core::Expected<LightmapMerged> MergeLightmapShards(const std::vector<std::string>& paths) {
  if (paths.empty()) return core::MakeError("no shard files given");
  struct Loaded {
    std::string path;
    nlohmann::json header;
    LightmapPlan plan;
    std::vector<LightmapTexelSum> sums;
    uint32_t shard = 0, count = 0;
  };
  std::vector<Loaded> shards;
  for (const std::string& path : paths) {
    std::ifstream in(path, std::ios::binary);
    if (!in) return core::MakeError("cannot read shard '" + path + "'");
    const std::vector<uint8_t> bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    if (bytes.size() < 12 || std::memcmp(bytes.data(), kShardMagic, 8) != 0)
      return core::MakeError("'" + path + "' is not a light-map shard");
    Reader r{bytes, 8};
    if (r.Get<uint32_t>() != kShardVersion)
      return core::MakeError("shard '" + path + "': unsupported version");
    Loaded s;
    s.path = path;
    const std::string header_text = r.String();
    s.header = nlohmann::json::parse(header_text, nullptr, false);
    if (!r.ok || s.header.is_discarded() || !s.header.contains("shard") || !s.header.contains("count"))
      return core::MakeError("shard '" + path + "': damaged header");
    const auto unsigned_field = [&](const char* key) {
      return s.header.contains(key) && s.header[key].is_number_unsigned();
    };
    if (!unsigned_field("plan_texels") || !unsigned_field("shard") || !unsigned_field("count") ||
        !unsigned_field("texels") || !s.header.contains("scene_hash") ||
        !s.header["scene_hash"].is_string() || !s.header.contains("options") ||
        !s.header["options"].is_string() || !s.header.contains("plan_hash") ||
        !s.header["plan_hash"].is_string())
      return core::MakeError("shard '" + path + "': damaged header");
    const uint64_t plan_texels = s.header["plan_texels"].get<uint64_t>();
    s.shard = s.header["shard"].get<uint32_t>();
    s.count = s.header["count"].get<uint32_t>();
    if (s.count == 0 || s.shard >= s.count) return core::MakeError("shard '" + path + "': bad shard index");
    if (s.shard == 0) {
      const size_t plan_start = r.pos;
      if (!ReadPlan(r, s.plan)) return core::MakeError("shard '" + path + "': damaged plan");
      const std::vector<uint8_t> plan_bytes(bytes.begin() + static_cast<std::ptrdiff_t>(plan_start),
                                            bytes.begin() + static_cast<std::ptrdiff_t>(r.pos));
      if (Hex64(Fnv64(plan_bytes)) != s.header.value("plan_hash", "") ||
          s.plan.texels.size() != plan_texels ||
          Hex64(s.plan.scene_hash) != s.header.value("scene_hash", "") ||
          s.plan.options_json != s.header.value("options", ""))
        return core::MakeError("shard '" + path + "': the plan does not match its hash (damaged file)");
    }
    // The texels k < plan_texels with k mod count = shard (LightmapShardTexels), 224 bytes of sums each.
    const uint64_t expected = plan_texels > s.shard ? (plan_texels - s.shard + s.count - 1) / s.count : 0;
    if (s.header["texels"].get<uint64_t>() != expected ||
        expected > (bytes.size() - std::min(bytes.size(), r.pos)) / (27 * sizeof(double) + sizeof(uint64_t)))
      return core::MakeError("shard '" + path + "': wrong texel count");
    s.sums.resize(expected);
    for (LightmapTexelSum& sum : s.sums) {
      for (double& v : sum.sh) v = r.Get<double>();
      sum.rays = r.Get<uint64_t>();
    }
    if (!r.ok || r.pos != bytes.size()) return core::MakeError("shard '" + path + "': truncated or overlong");
    shards.push_back(std::move(s));
  }
  const Loaded& first = shards.front();
  std::vector<const Loaded*> by_index(first.count, nullptr);
  for (const Loaded& s : shards) {
    if (s.header.value("scene_hash", "") != first.header.value("scene_hash", ""))
      return core::MakeError("shard '" + s.path + "' is of another scene than '" + first.path + "'");
    if (s.header.value("options", "") != first.header.value("options", ""))
      return core::MakeError("shard '" + s.path + "' was baked with other options than '" + first.path + "'");
    if (s.header.value("plan_hash", "") != first.header.value("plan_hash", ""))
      return core::MakeError("shard '" + s.path + "' has another texel plan than '" + first.path + "'");
    if (s.count != first.count)
      return core::MakeError("shard '" + s.path + "' is one of " + std::to_string(s.count) + ", '" +
                             first.path + "' one of " + std::to_string(first.count));
    if (by_index[s.shard] != nullptr)
      return core::MakeError("shard " + std::to_string(s.shard) + "/" + std::to_string(s.count) +
                             " given twice ('" + by_index[s.shard]->path + "', '" + s.path + "')");
    by_index[s.shard] = &s;
  }
  for (uint32_t i = 0; i < first.count; ++i) {
    if (by_index[i] == nullptr)
      return core::MakeError("shard " + std::to_string(i) + "/" + std::to_string(first.count) +
                             " is missing");
  }
  LightmapMerged merged;
  merged.plan = by_index[0]->plan;
  merged.sums.resize(merged.plan.texels.size());
  for (uint32_t i = 0; i < first.count; ++i) {
    const std::vector<size_t> texels = LightmapShardTexels(merged.plan.texels.size(), i, first.count);
    for (size_t j = 0; j < texels.size(); ++j) merged.sums[texels[j]] = by_index[i]->sums[j];
  }
  return merged;
}

core::Expected<ExrChannels> ReadExrChannels(const std::string& path) {
  try {
    Imf::InputFile file(path.c_str());
    const Imath::Box2i dw = file.header().dataWindow();
    ExrChannels out;
    out.width = dw.max.x - dw.min.x + 1;
    out.height = dw.max.y - dw.min.y + 1;
    Imf::FrameBuffer frame;
    const size_t n = static_cast<size_t>(out.width) * static_cast<size_t>(out.height);
    for (auto it = file.header().channels().begin(); it != file.header().channels().end(); ++it) {
      std::vector<float>& data = out.channels[it.name()];
      data.resize(n);
      frame.insert(it.name(), Imf::Slice(Imf::FLOAT, reinterpret_cast<char*>(data.data()), sizeof(float),
                                         sizeof(float) * static_cast<size_t>(out.width)));
    }
    file.setFrameBuffer(frame);
    file.readPixels(dw.min.y, dw.max.y);
    return out;
  } catch (const std::exception& e) {
    std::string what = e.what();
    std::replace(what.begin(), what.end(), '\n', ' ');
    return core::MakeError("cannot read '" + path + "': " + what);
  }
}

}  // namespace xs::bake
