#include "bake/lightmap/lightmap_bake.h"

#include <algorithm>
#include <atomic>
#include <cstring>
#include <mutex>
#include <thread>

#include <tbb/global_control.h>
#include <tbb/parallel_for.h>
#include <tbb/task_arena.h>

#include "bake/lightmap/lightmap_denoise.h"
#include "bake/lightmap/lightmap_seams.h"
#include "shaders_cpp/math/lightmap_decode.h"

namespace xs::bake {
namespace {

struct Fnv {
  uint64_t h = 0xcbf29ce484222325ull;
  void Bytes(const void* data, size_t n) {
    const auto* p = static_cast<const unsigned char*>(data);
    for (size_t i = 0; i < n; ++i) {
      h ^= p[i];
      h *= 0x100000001b3ull;
    }
  }
  template <typename T>
  void Value(const T& v) {
    Bytes(&v, sizeof(T));
  }
  template <typename T>
  void Vector(const std::vector<T>& v) {
    Value(static_cast<uint64_t>(v.size()));
    if (!v.empty()) Bytes(v.data(), v.size() * sizeof(T));
  }
  void String(const std::string& s) {
    Value(static_cast<uint64_t>(s.size()));
    Bytes(s.data(), s.size());
  }
  void Texture(const scenes::SceneTextureRef& t) {
    Value(t.image);
    Value(t.sampler);
    Value(t.texcoord);
    Value(t.scale);
    Value(t.transform.offset);
    Value(t.transform.rotation_rad);
    Value(t.transform.scale);
  }
};

}  // namespace

uint64_t SceneContentHash(const scenes::Scene& scene) {
  Fnv f;
  f.String("xenoscope scene v1");
  f.Value(static_cast<uint64_t>(scene.meshes.size()));
  for (const scenes::MeshInstance& m : scene.meshes) {
    f.String(m.name);
    f.Value(m.node);
    f.Value(m.mesh);
    f.Value(m.primitive);
    f.Value(m.material);
    f.Value(static_cast<uint8_t>(m.is_static));
    f.Vector(m.positions);
    f.Vector(m.normals);
    f.Vector(m.tangents);
    f.Vector(m.texcoords0);
    f.Vector(m.texcoords1);
    f.Vector(m.colors);
    f.Vector(m.indices);
  }
  f.Value(static_cast<uint64_t>(scene.materials.size()));
  for (const scenes::SceneMaterial& m : scene.materials) {
    f.Value(m.base_color_factor);
    f.Texture(m.base_color_texture);
    f.Value(m.metallic_factor);
    f.Value(m.roughness_factor);
    f.Texture(m.metallic_roughness_texture);
    f.Texture(m.normal_texture);
    f.Texture(m.occlusion_texture);
    f.Value(m.emissive_factor);
    f.Texture(m.emissive_texture);
    f.Value(m.emissive_strength);
    f.Value(static_cast<int>(m.alpha_mode));
    f.Value(m.alpha_cutoff);
    f.Value(static_cast<uint8_t>(m.double_sided));
  }
  f.Value(static_cast<uint64_t>(scene.images.size()));
  for (const scenes::SceneImage& image : scene.images) {
    f.Value(image.pixels.width);
    f.Value(image.pixels.height);
    f.Vector(image.pixels.pixels);
  }
  for (const scenes::SceneSampler& s : scene.samplers) {
    f.Value(static_cast<int>(s.wrap_s));
    f.Value(static_cast<int>(s.wrap_t));
  }
  f.Value(static_cast<uint64_t>(scene.lights.size()));
  for (const scenes::SceneLight& l : scene.lights) {
    f.Value(static_cast<int>(l.type));
    f.Value(l.color);
    f.Value(l.intensity);
    f.Value(l.range_m);
    f.Value(l.inner_cone_rad);
    f.Value(l.outer_cone_rad);
    f.Value(l.position);
    f.Value(l.direction);
  }
  const scenes::SceneEnvironment& e = scene.environment;
  f.Value(static_cast<int>(e.kind));
  f.Value(e.uniform_radiance);
  f.Value(e.turbidity);
  f.Value(e.sun_direction);
  f.Value(static_cast<uint8_t>(e.sun_disk));
  f.Value(static_cast<uint8_t>(e.sun_light));
  f.Value(e.ground_radiance);
  f.Value(e.radiance_scale);
  if (e.kind == scenes::EnvironmentKind::kMap &&
      e.map) {  // the map's identity: its texels, layout and rotation
    f.String("environment map");
    f.Value(static_cast<int>(e.map->layout));
    f.Value(e.map->width_px);
    f.Value(e.map->height_px);
    f.Vector(e.map->rgb);
    f.Value(e.map_rotation_rad);
  }
  return f.h;
}

LightmapSession::LightmapSession(const scenes::Scene& scene, LightmapTracer tracer)
    : scene_(scene), tracer_(std::move(tracer)) {}

core::Expected<std::unique_ptr<LightmapSession>> LightmapSession::Prepare(const scenes::Scene& scene,
                                                                          const LightmapOptions& options) {
  if (options.samples == 0) return core::MakeError("light-map bake: --samples must be at least 1");
  if (options.page_size_cap_px < 8)
    return core::MakeError("light-map bake: the page size cap must be at least 8");
  core::Expected<LightmapLayout> layout = BuildLightmapLayout(scene, options);
  if (!layout) return core::MakeError(layout.error().message);
  std::vector<bool> include(scene.meshes.size());
  for (size_t m = 0; m < scene.meshes.size(); ++m) include[m] = layout->meshes[m].lightmapped;
  core::Expected<LightmapTracer> tracer = LightmapTracer::Build(scene, include);
  if (!tracer) return core::MakeError(tracer.error().message);
  std::unique_ptr<LightmapSession> session(new LightmapSession(scene, std::move(tracer.value())));
  session->layout_ = std::move(layout.value());
  {
    std::unique_ptr<tbb::task_arena> arena;
    if (options.threads > 0) arena = std::make_unique<tbb::task_arena>(static_cast<int>(options.threads));
    const auto rasterize = [&] {
      session->surfaces_ = RasterizeLightmapTexels(scene, session->layout_, session->tracer_, options);
    };
    if (arena)
      arena->execute(rasterize);
    else
      rasterize();
  }
  core::Expected<LightmapTransport> transport =
      LightmapTransport::Make(scene, session->layout_, session->surfaces_, session->tracer_, options);
  if (!transport) return core::MakeError(transport.error().message);
  session->transport_ = std::make_unique<LightmapTransport>(std::move(transport.value()));

  LightmapPlan& plan = session->plan_;
  plan.scene_source = scene.source;
  plan.scene_hash = SceneContentHash(scene);
  plan.options = options;
  plan.options_json = LightmapOptionsJson(options);
  plan.pages = session->layout_.pages;
  plan.setup_rays = session->surfaces_.unocclude_rays;
  for (size_t m = 0; m < scene.meshes.size(); ++m) {
    const scenes::MeshInstance& mesh = scene.meshes[m];
    const LightmapMeshLayout& ml = session->layout_.meshes[m];
    LightmapPlanMesh pm;
    pm.name = mesh.name;
    pm.node = mesh.node;
    pm.mesh = mesh.mesh;
    pm.primitive = mesh.primitive;
    pm.lightmapped = ml.lightmapped;
    pm.from_texcoord1 = ml.from_texcoord1;
    pm.charts = static_cast<uint32_t>(ml.charts.size());
    for (const LightmapChartRect& r : ml.charts) {
      auto it = std::find_if(pm.page_bounds.begin(), pm.page_bounds.end(),
                             [&](const LightmapChartRect& b) { return b.page == r.page; });
      if (it == pm.page_bounds.end()) {
        pm.page_bounds.push_back(r);
      } else {
        it->x0 = std::min(it->x0, r.x0);
        it->y0 = std::min(it->y0, r.y0);
        it->x1 = std::max(it->x1, r.x1);
        it->y1 = std::max(it->y1, r.y1);
      }
    }
    std::sort(pm.page_bounds.begin(), pm.page_bounds.end(),
              [](const LightmapChartRect& a, const LightmapChartRect& b) { return a.page < b.page; });
    plan.meshes.push_back(std::move(pm));
  }
  for (const LightmapTexel& t : session->surfaces_.texels) {
    plan.texels.push_back({t.page, t.x, t.y, t.state, glm::vec3(t.position), glm::vec3(t.normal)});
  }
  if (options.seams) plan.seams = FindLightmapSeams(scene, session->layout_, session->surfaces_);
  return session;
}

std::vector<size_t> LightmapShardTexels(size_t texel_count, uint32_t index, uint32_t count) {
  std::vector<size_t> out;
  for (size_t k = index; k < texel_count; k += count) out.push_back(k);
  return out;
}

std::vector<LightmapTexelSum> LightmapSession::BakeShard(uint32_t index, uint32_t count,
                                                         const std::function<void(double)>& progress) const {
  const std::vector<size_t> texels = LightmapShardTexels(surfaces_.texels.size(), index, count);
  std::vector<LightmapTexelSum> sums(texels.size());
  std::atomic<size_t> done{0};
  std::mutex progress_mutex;
  const auto work = [&] {
    tbb::parallel_for(size_t{0}, texels.size(), [&](size_t j) {
      const LightmapTexel& texel = surfaces_.texels[texels[j]];
      if (texel.state == LightmapTexelState::kValid) sums[j] = transport_->BakeTexel(texel);
      const size_t n = done.fetch_add(1) + 1;
      if (progress && n % 256 == 0) {
        std::unique_lock lock(progress_mutex, std::try_to_lock);
        if (lock.owns_lock()) progress(static_cast<double>(n) / static_cast<double>(texels.size()));
      }
    });
  };
  if (plan_.options.threads > 0) {
    tbb::task_arena arena(static_cast<int>(plan_.options.threads));
    arena.execute(work);
  } else {
    work();
  }
  return sums;
}

LightmapResult FinishLightmap(const LightmapPlan& plan, const std::vector<LightmapTexelSum>& sums) {
  LightmapResult result;
  result.rays = plan.setup_rays;
  for (const LightmapPageSize& size : plan.pages) {
    LightmapPageImage page;
    page.width = size.width;
    page.height = size.height;
    const size_t n = static_cast<size_t>(size.width) * size.height;
    for (auto& c : page.sh) c.assign(n, 0.0f);
    for (auto& c : page.position) c.assign(n, 0.0f);
    for (auto& c : page.normal) c.assign(n, 0.0f);
    for (auto& c : page.linear) c.assign(n, 0.0f);
    for (auto& c : page.dominant) c.assign(n, 0.0f);
    page.valid.assign(n, 0.0f);
    page.state.assign(n, LightmapTexelState::kEmpty);
    result.pages.push_back(std::move(page));
  }
  const double samples = plan.options.samples;
  for (size_t k = 0; k < plan.texels.size(); ++k) {
    const LightmapPlanTexel& t = plan.texels[k];
    LightmapPageImage& page = result.pages[t.page];
    const size_t at = static_cast<size_t>(t.y) * page.width + t.x;
    page.state[at] = t.state;
    for (int c = 0; c < 3; ++c) {
      page.position[static_cast<size_t>(c)][at] = t.position[c];
      page.normal[static_cast<size_t>(c)][at] = t.normal[c];
    }
    if (t.state != LightmapTexelState::kValid) {
      ++page.count_invalid;
      continue;
    }
    ++page.count_valid;
    page.valid[at] = 1.0f;
    result.rays += sums[k].rays;
    for (size_t i = 0; i < 27; ++i) page.sh[i][at] = static_cast<float>(sums[k].sh[i] / samples);
  }
  if (plan.options.denoise) {
    for (LightmapPageImage& page : result.pages)
      DenoiseLightmapPage(page, 1.0 / plan.options.texels_per_meter, LightmapDenoiseSettings{},
                          plan.options.threads);
  }
  if (plan.options.seams && !plan.seams.empty()) {
    std::vector<uint32_t> page_of(plan.texels.size());
    std::vector<size_t> at_of(plan.texels.size());
    for (size_t k = 0; k < plan.texels.size(); ++k) {
      const LightmapPlanTexel& t = plan.texels[k];
      page_of[k] = t.page;
      at_of[k] = static_cast<size_t>(t.y) * plan.pages[t.page].width + t.x;
    }
    BlendLightmapSeams(result.pages, plan.seams, page_of, at_of);
  }
  // Dilation.
  static constexpr int kDx[8] = {-1, 0, 1, -1, 1, -1, 0, 1};
  static constexpr int kDy[8] = {-1, -1, -1, 0, 0, 1, 1, 1};
  for (LightmapPageImage& page : result.pages) {
    const auto w = static_cast<int>(page.width), h = static_cast<int>(page.height);
    for (uint32_t round = 0; round < plan.options.gutter_px; ++round) {
      const std::vector<LightmapTexelState> before = page.state;
      for (int y = 0; y < h; ++y) {
        for (int x = 0; x < w; ++x) {
          const size_t at = static_cast<size_t>(y) * page.width + static_cast<size_t>(x);
          if (before[at] != LightmapTexelState::kEmpty && before[at] != LightmapTexelState::kInvalid)
            continue;
          std::array<double, 27> sum{};
          int count = 0;
          for (int k = 0; k < 8; ++k) {
            const int nx = x + kDx[k], ny = y + kDy[k];
            if (nx < 0 || ny < 0 || nx >= w || ny >= h) continue;
            const size_t nb = static_cast<size_t>(ny) * page.width + static_cast<size_t>(nx);
            if (before[nb] != LightmapTexelState::kValid && before[nb] != LightmapTexelState::kFilled)
              continue;
            ++count;
            for (size_t i = 0; i < 27; ++i) sum[i] += page.sh[i][nb];
          }
          if (count == 0) continue;
          page.state[at] = LightmapTexelState::kFilled;
          for (size_t i = 0; i < 27; ++i) page.sh[i][at] = static_cast<float>(sum[i] / count);
        }
      }
    }
    // Shipped layout.
    for (size_t at = 0; at < page.state.size(); ++at) {
      if (page.state[at] == LightmapTexelState::kFilled) ++page.count_filled;
      if (page.state[at] != LightmapTexelState::kValid && page.state[at] != LightmapTexelState::kFilled)
        continue;
      shaders::LightmapTexelSh9 texel;
      for (size_t i = 0; i < 9; ++i)
        texel.coefficients[i] =
            glm::dvec3(page.sh[3 * i][at], page.sh[3 * i + 1][at], page.sh[3 * i + 2][at]);
      const shaders::LightmapTexelLinearDominant shipped = shaders::LightmapTexelLinearDominantFromSh9(texel);
      for (size_t i = 0; i < 4; ++i) {
        for (int c = 0; c < 3; ++c)
          page.linear[3 * i + static_cast<size_t>(c)][at] = static_cast<float>(shipped.linear[i][c]);
      }
      for (int c = 0; c < 3; ++c)
        page.dominant[static_cast<size_t>(c)][at] = static_cast<float>(shipped.dominant_intensity[c]);
    }
  }
  return result;
}

}  // namespace xs::bake
