#include "bake/dxt/bc3_encoder.h"

#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <limits>
#include <numeric>

namespace xs::bake {
namespace {

// --- Alpha (BC4) -------------------------------------------------------------------------------------------

struct Bc4Choice {
  uint32_t a0 = 0, a1 = 0;
  uint64_t error = std::numeric_limits<uint64_t>::max();
};

// Sum of squared errors of the best entry per value, stopping once it reaches `bound`.
uint64_t Bc4Error(const std::array<uint8_t, 8>& palette, std::span<const uint8_t, 16> values,
                  uint64_t bound) {
  uint64_t sum = 0;
  for (const uint8_t v : values) {
    uint32_t best = std::numeric_limits<uint32_t>::max();
    for (const uint8_t p : palette) {
      const int d = int{v} - int{p};
      best = std::min(best, static_cast<uint32_t>(d * d));
    }
    sum += best;
    if (sum >= bound) return sum;
  }
  return sum;
}

// Every (a0, a1) with a0 in [a0_centre ± r], a1 in [a1_centre ± r], both in [0, 255], that satisfies the
// mode's order (a0 > a1 for 8 entries, a0 <= a1 for 6), in a fixed order; the first of equal errors wins.
void SearchBc4(std::span<const uint8_t, 16> values, int a0_centre, int a1_centre, int r, bool eight_entries,
               Bc4Choice& best) {
  for (int a0 = std::max(0, a0_centre - r); a0 <= std::min(255, a0_centre + r); ++a0) {
    for (int a1 = std::max(0, a1_centre - r); a1 <= std::min(255, a1_centre + r); ++a1) {
      if ((a0 > a1) != eight_entries) continue;
      const auto palette = formats::Bc4Palette(static_cast<uint32_t>(a0), static_cast<uint32_t>(a1));
      const uint64_t error = Bc4Error(palette, values, best.error);
      if (error < best.error) best = {static_cast<uint32_t>(a0), static_cast<uint32_t>(a1), error};
    }
  }
}

// Least-squares endpoints for the current assignment of values to palette entries: value ≈ (1 − w) a0 + w a1
// with w = k/7 (8 entries: entry 0 → k = 0, entry 1 → k = 7, entry j ≥ 2 → k = j − 1) or k/5 (6 entries, the
// exact 0 and 255 entries left out). Returns false when the assignment does not determine both endpoints.
bool RefitBc4(std::span<const uint8_t, 16> values, const Bc4Choice& choice, bool eight_entries, int& a0_out,
              int& a1_out) {
  const auto palette = formats::Bc4Palette(choice.a0, choice.a1);
  const int steps = eight_entries ? 7 : 5;
  double ww = 0, w1 = 0, n = 0, vw = 0, v1 = 0;  // sums of w², w(1 − w)... built from w and 1
  for (const uint8_t v : values) {
    uint32_t best_d = std::numeric_limits<uint32_t>::max(), best_k = 0;
    for (uint32_t k = 0; k < 8; ++k) {
      const int d = int{v} - int{palette[k]};
      if (static_cast<uint32_t>(d * d) < best_d) best_d = static_cast<uint32_t>(d * d), best_k = k;
    }
    if (!eight_entries && best_k >= 6) continue;  // the exact 0 / 255 entries
    const int k = best_k == 0 ? 0 : best_k == 1 ? steps : static_cast<int>(best_k) - 1;
    const double w = static_cast<double>(k) / steps, value = v;
    ww += w * w, w1 += w, n += 1, vw += value * w, v1 += value;
  }
  // Normal equations for (a0, a1) with basis (1 − w, w): [Σ(1−w)², Σw(1−w); Σw(1−w), Σw²].
  const double aa = n - 2 * w1 + ww, ab = w1 - ww, bb = ww;
  const double ax = v1 - vw, bx = vw;
  const double det = aa * bb - ab * ab;
  if (!(det > 1e-9)) return false;
  a0_out = static_cast<int>(std::floor((bb * ax - ab * bx) / det + 0.5));
  a1_out = static_cast<int>(std::floor((aa * bx - ab * ax) / det + 0.5));
  return true;
}

// One mode's search. The extreme values need not sit on the extreme entries (seven values spaced by 19 fit
// eight entries spaced by 19, not by range/7), so each hypothesis "lo sits on interval p, hi on interval q"
// (p ∈ {0, 1, 2}, q counted down from the top likewise) gives a centre pair searched ±r (the plain range
// ±2r), then twice around the least-squares refit of the best pair so far.
void SearchBc4Mode(std::span<const uint8_t, 16> values, int lo, int hi, int r, bool eight_entries,
                   Bc4Choice& best) {
  const int intervals = eight_entries ? 7 : 5;
  Bc4Choice mode_best;
  for (int p = 0; p <= 2; ++p) {
    for (int q = 0; q <= 2; ++q) {
      if (p + q >= intervals - 1) continue;
      const double step = static_cast<double>(hi - lo) / (intervals - p - q);
      const int low_end = static_cast<int>(std::floor(lo - p * step + 0.5));
      const int high_end = static_cast<int>(std::floor(hi + q * step + 0.5));
      const int radius = p == 0 && q == 0 ? 2 * r : r;
      // 8 entries: a0 is the high end; 6 entries: a0 is the low end.
      if (eight_entries) {
        SearchBc4(values, high_end, low_end, radius, true, mode_best);
      } else {
        SearchBc4(values, low_end, high_end, radius, false, mode_best);
      }
    }
  }
  for (int refit = 0; refit < 2 && mode_best.error > 0; ++refit) {
    int a0 = 0, a1 = 0;
    if (mode_best.error == std::numeric_limits<uint64_t>::max() ||
        !RefitBc4(values, mode_best, eight_entries, a0, a1)) {
      break;
    }
    const uint64_t before = mode_best.error;
    SearchBc4(values, a0, a1, r, eight_entries, mode_best);
    if (mode_best.error >= before) break;
  }
  if (mode_best.error < best.error) best = mode_best;
}

// --- Colour (BC1, 4-colour mode) ---------------------------------------------------------------------------

struct Vec3 {
  double x = 0, y = 0, z = 0;
};
Vec3 operator+(Vec3 a, Vec3 b) { return {a.x + b.x, a.y + b.y, a.z + b.z}; }
Vec3 operator-(Vec3 a, Vec3 b) { return {a.x - b.x, a.y - b.y, a.z - b.z}; }
Vec3 operator*(double s, Vec3 a) { return {s * a.x, s * a.y, s * a.z}; }
double Dot(Vec3 a, Vec3 b) { return a.x * b.x + a.y * b.y + a.z * b.z; }

struct Endpoints565 {
  int r[2] = {0, 0}, g[2] = {0, 0}, b[2] = {0, 0};
  uint32_t Packed(int e) const { return static_cast<uint32_t>((r[e] << 11) | (g[e] << 5) | b[e]); }
};

// Round to nearest (half up) of c·max/255 for c clamped to [0, 255]: the 5- or 6-bit code whose
// bit-replicated expansion is nearest to c, up to the replication's ±1 (the local search then fixes that).
int QuantizeChannel(double c, int max_code) {
  const double clamped = std::clamp(c, 0.0, 255.0);
  return static_cast<int>(std::floor(clamped * max_code / 255.0 + 0.5));
}

Endpoints565 Quantize(Vec3 a, Vec3 b) {
  Endpoints565 e;
  e.r[0] = QuantizeChannel(a.x, 31), e.g[0] = QuantizeChannel(a.y, 63), e.b[0] = QuantizeChannel(a.z, 31);
  e.r[1] = QuantizeChannel(b.x, 31), e.g[1] = QuantizeChannel(b.y, 63), e.b[1] = QuantizeChannel(b.z, 31);
  return e;
}

uint32_t SquaredRgbError(const formats::Rgba8& p, const formats::Rgba8& q) {
  const int dr = int{p.r} - int{q.r}, dg = int{p.g} - int{q.g}, db = int{p.b} - int{q.b};
  return static_cast<uint32_t>(dr * dr + dg * dg + db * db);
}

// The exact error of a pair against the decoder's palette, and the index of the best entry per texel (the
// lowest index on a tie).
uint64_t ColourError(const Endpoints565& e, std::span<const formats::Rgba8, 16> texels,
                     formats::Bc1PaletteRounding rounding, uint32_t* indices) {
  const auto palette = formats::Bc1Palette(e.Packed(0), e.Packed(1), false, rounding);
  uint64_t sum = 0;
  uint32_t bits = 0;
  for (int i = 0; i < formats::kBlockTexels; ++i) {
    uint32_t best = std::numeric_limits<uint32_t>::max(), best_k = 0;
    for (uint32_t k = 0; k < 4; ++k) {
      const uint32_t d = SquaredRgbError(texels[i], palette[k]);
      if (d < best) best = d, best_k = k;
    }
    sum += best;
    bits |= best_k << (2 * i);
  }
  if (indices != nullptr) *indices = bits;
  return sum;
}

// Greedy descent over the six 5:6:5 components, one code up or down at a time, moving to the best strictly
// better neighbour each round.
uint64_t RefineEndpoints(Endpoints565& e, std::span<const formats::Rgba8, 16> texels,
                         const Bc3EncodeOptions& options) {
  uint64_t error = ColourError(e, texels, options.rounding, nullptr);
  for (int round = 0; round < options.colour_refine_rounds && error > 0; ++round) {
    Endpoints565 best = e;
    uint64_t best_error = error;
    for (int component = 0; component < 6; ++component) {
      for (const int step : {-1, 1}) {
        Endpoints565 trial = e;
        int* channel = component % 3 == 0 ? trial.r : component % 3 == 1 ? trial.g : trial.b;
        const int max_code = component % 3 == 1 ? 63 : 31;
        int& code = channel[component / 3];
        if (code + step < 0 || code + step > max_code) continue;
        code += step;
        const uint64_t trial_error = ColourError(trial, texels, options.rounding, nullptr);
        if (trial_error < best_error) best = trial, best_error = trial_error;
      }
    }
    if (best_error >= error) break;
    e = best, error = best_error;
  }
  return error;
}

// The dominant eigenvector of the texels' covariance by 16 power iterations from the column of the largest
// variance; a zero vector when the block has one colour.
Vec3 PrincipalAxis(const std::array<Vec3, 16>& points) {
  Vec3 mean;
  for (const Vec3& p : points) mean = mean + p;
  mean = (1.0 / 16.0) * mean;
  double c[3][3] = {};
  for (const Vec3& p : points) {
    const Vec3 d = p - mean;
    const double v[3] = {d.x, d.y, d.z};
    for (int i = 0; i < 3; ++i)
      for (int j = 0; j < 3; ++j) c[i][j] += v[i] * v[j];
  }
  int start = 0;
  for (int i = 1; i < 3; ++i)
    if (c[i][i] > c[start][start]) start = i;
  if (c[start][start] <= 0.0) return {};
  Vec3 axis{c[0][start], c[1][start], c[2][start]};
  for (int iteration = 0; iteration < 16; ++iteration) {
    const Vec3 next{c[0][0] * axis.x + c[0][1] * axis.y + c[0][2] * axis.z,
                    c[1][0] * axis.x + c[1][1] * axis.y + c[1][2] * axis.z,
                    c[2][0] * axis.x + c[2][1] * axis.y + c[2][2] * axis.z};
    const double norm = std::sqrt(Dot(next, next));
    if (norm == 0.0) break;
    axis = (1.0 / norm) * next;
  }
  return axis;
}

// Cluster fit: the texels ordered along the principal axis are split into four runs (palette weights 1, 2/3,
// 1/3, 0 of endpoint a), every one of the 969 splits is solved by least squares for (a, b), and the split
// with the least squared error wins (the first on a tie).
bool ClusterFit(const std::array<Vec3, 16>& points, Vec3 axis, Vec3& a_out, Vec3& b_out) {
  std::array<int, 16> order{};
  std::iota(order.begin(), order.end(), 0);
  std::array<double, 16> t{};
  for (int i = 0; i < 16; ++i) t[i] = Dot(points[i], axis);
  std::stable_sort(order.begin(), order.end(), [&](int p, int q) { return t[p] < t[q]; });
  std::array<Vec3, 17> prefix{};
  for (int i = 0; i < 16; ++i) prefix[i + 1] = prefix[i] + points[order[i]];
  double sum_sq = 0;
  for (const Vec3& p : points) sum_sq += Dot(p, p);

  double best_error = std::numeric_limits<double>::infinity();
  bool found = false;
  for (int c0 = 0; c0 <= 16; ++c0) {
    for (int c1 = 0; c0 + c1 <= 16; ++c1) {
      for (int c2 = 0; c0 + c1 + c2 <= 16; ++c2) {
        const int c3 = 16 - c0 - c1 - c2;
        const Vec3 x0 = prefix[c0], x1 = prefix[c0 + c1] - prefix[c0];
        const Vec3 x2 = prefix[c0 + c1 + c2] - prefix[c0 + c1], x3 = prefix[16] - prefix[c0 + c1 + c2];
        const double aa = c0 + c1 * (4.0 / 9.0) + c2 * (1.0 / 9.0);
        const double bb = c3 + c2 * (4.0 / 9.0) + c1 * (1.0 / 9.0);
        const double ab = (c1 + c2) * (2.0 / 9.0);
        const Vec3 ax = x0 + (2.0 / 3.0) * x1 + (1.0 / 3.0) * x2;
        const Vec3 bx = x3 + (1.0 / 3.0) * x1 + (2.0 / 3.0) * x2;
        const double det = aa * bb - ab * ab;
        if (!(det > 1e-9)) continue;
        const Vec3 a = (1.0 / det) * ((bb * ax) - (ab * bx));
        const Vec3 b = (1.0 / det) * ((aa * bx) - (ab * ax));
        const double error =
            sum_sq - 2.0 * (Dot(a, ax) + Dot(b, bx)) + aa * Dot(a, a) + 2.0 * ab * Dot(a, b) + bb * Dot(b, b);
        if (error < best_error) best_error = error, a_out = a, b_out = b, found = true;
      }
    }
  }
  return found;
}

// For one colour the channels are independent given a shared index, so the best block is, per channel, the
// best endpoint pair for palette entry 2 (one third from colour0) or the best single endpoint at entry 0,
// whichever index gives the lower total: found by exhaustive search over the 32 or 64 codes (tables built
// once per rounding rule).
struct SingleColourEntry {
  uint8_t e0 = 0, e1 = 0;
  uint16_t error = 0;  // squared
};
using SingleColourTable = std::array<SingleColourEntry, 256>;

SingleColourTable BuildSingleColourTable(int bits, bool one_third, formats::Bc1PaletteRounding rounding) {
  SingleColourTable table{};
  const int codes = 1 << bits;
  const auto expand = [bits](int c) {
    return bits == 5 ? formats::Expand5To8(static_cast<uint32_t>(c))
                     : formats::Expand6To8(static_cast<uint32_t>(c));
  };
  for (int v = 0; v < 256; ++v) {
    SingleColourEntry best{0, 0, UINT16_MAX};
    for (int e0 = 0; e0 < codes; ++e0) {
      for (int e1 = 0; e1 < (one_third ? codes : 1); ++e1) {
        const uint32_t value =
            one_third ? formats::Bc1OneThird(expand(e0), expand(e1), rounding) : expand(e0);
        const int d = v - static_cast<int>(value);
        if (d * d < best.error)
          best = {static_cast<uint8_t>(e0), static_cast<uint8_t>(one_third ? e1 : e0),
                  static_cast<uint16_t>(d * d)};
      }
    }
    table[static_cast<std::size_t>(v)] = best;
  }
  return table;
}

const SingleColourTable& SingleColour(int bits, bool one_third, formats::Bc1PaletteRounding rounding) {
  static const auto tables = [] {
    std::array<std::array<std::array<SingleColourTable, 2>, 2>, 3> all{};
    for (int r = 0; r < 3; ++r)
      for (int b = 0; b < 2; ++b)
        for (int t = 0; t < 2; ++t)
          all[r][b][t] =
              BuildSingleColourTable(b == 0 ? 5 : 6, t == 1, static_cast<formats::Bc1PaletteRounding>(r));
    return all;
  }();
  return tables[static_cast<std::size_t>(rounding)][bits == 5 ? 0 : 1][one_third ? 1 : 0];
}

Endpoints565 SingleColourEndpoints(const formats::Rgba8& c, formats::Bc1PaletteRounding rounding) {
  Endpoints565 best;
  int best_error = INT32_MAX;
  for (const bool one_third : {false, true}) {
    const SingleColourEntry& r = SingleColour(5, one_third, rounding)[c.r];
    const SingleColourEntry& g = SingleColour(6, one_third, rounding)[c.g];
    const SingleColourEntry& b = SingleColour(5, one_third, rounding)[c.b];
    const int error = r.error + g.error + b.error;
    if (error < best_error) {
      best_error = error;
      best.r[0] = r.e0, best.r[1] = r.e1, best.g[0] = g.e0, best.g[1] = g.e1, best.b[0] = b.e0,
      best.b[1] = b.e1;
    }
  }
  return best;
}

std::array<uint8_t, 8> PackBc1(const Endpoints565& e, uint32_t indices) {
  const uint32_t c0 = e.Packed(0), c1 = e.Packed(1);
  return {static_cast<uint8_t>(c0),
          static_cast<uint8_t>(c0 >> 8),
          static_cast<uint8_t>(c1),
          static_cast<uint8_t>(c1 >> 8),
          static_cast<uint8_t>(indices),
          static_cast<uint8_t>(indices >> 8),
          static_cast<uint8_t>(indices >> 16),
          static_cast<uint8_t>(indices >> 24)};
}

}  // namespace

std::array<uint8_t, 8> EncodeBc4Block(std::span<const uint8_t, 16> values, int search_radius) {
  const auto [lo_it, hi_it] = std::minmax_element(values.begin(), values.end());
  const int lo = *lo_it, hi = *hi_it;
  Bc4Choice best;
  if (lo == hi) {
    best = {static_cast<uint32_t>(lo), static_cast<uint32_t>(lo), 0};  // 6-entry mode, entry 0 exact
  } else {
    SearchBc4Mode(values, lo, hi, search_radius, true, best);
    // The 6-entry codebook spends its two extra entries on exact 0 and 255, so its range is fitted to the
    // other values (all of them when every value is 0 or 255, where any pair is exact).
    int inner_lo = 256, inner_hi = -1;
    for (const uint8_t v : values) {
      if (v != 0 && v != 255) inner_lo = std::min(inner_lo, int{v}), inner_hi = std::max(inner_hi, int{v});
    }
    if (inner_hi < 0) inner_lo = inner_hi = 0;
    SearchBc4Mode(values, inner_lo, inner_hi, search_radius, false, best);
  }
  const auto palette = formats::Bc4Palette(best.a0, best.a1);
  uint64_t indices = 0;
  for (int i = 0; i < formats::kBlockTexels; ++i) {
    uint32_t best_d = std::numeric_limits<uint32_t>::max(), best_k = 0;
    for (uint32_t k = 0; k < 8; ++k) {
      const int d = int{values[i]} - int{palette[k]};
      if (static_cast<uint32_t>(d * d) < best_d) best_d = static_cast<uint32_t>(d * d), best_k = k;
    }
    indices |= uint64_t{best_k} << (3 * i);
  }
  std::array<uint8_t, 8> block{static_cast<uint8_t>(best.a0), static_cast<uint8_t>(best.a1)};
  for (int byte = 0; byte < 6; ++byte) block[2 + byte] = static_cast<uint8_t>(indices >> (8 * byte));
  return block;
}

std::array<uint8_t, 8> EncodeBc1ColourBlock(std::span<const formats::Rgba8, 16> texels,
                                            const Bc3EncodeOptions& options) {
  std::array<Vec3, 16> points{};
  for (int i = 0; i < 16; ++i)
    points[i] = {static_cast<double>(texels[i].r), static_cast<double>(texels[i].g),
                 static_cast<double>(texels[i].b)};

  // Start points: the cluster fit, and the extremes along the axis (which wins on some two-colour blocks).
  std::vector<Endpoints565> starts;
  const Vec3 axis = PrincipalAxis(points);
  if (Dot(axis, axis) == 0.0) {
    const Endpoints565 e = SingleColourEndpoints(texels[0], options.rounding);
    uint32_t indices = 0;
    ColourError(e, texels, options.rounding, &indices);
    return PackBc1(e, indices);
  } else {
    Vec3 a, b;
    if (ClusterFit(points, axis, a, b)) starts.push_back(Quantize(a, b));
    int lo = 0, hi = 0;
    for (int i = 1; i < 16; ++i) {
      if (Dot(points[i], axis) < Dot(points[lo], axis)) lo = i;
      if (Dot(points[i], axis) > Dot(points[hi], axis)) hi = i;
    }
    starts.push_back(Quantize(points[hi], points[lo]));
  }

  Endpoints565 best_endpoints;
  uint64_t best_error = std::numeric_limits<uint64_t>::max();
  for (Endpoints565 e : starts) {
    const uint64_t error = RefineEndpoints(e, texels, options);
    if (error < best_error) best_error = error, best_endpoints = e;
  }
  uint32_t indices = 0;
  ColourError(best_endpoints, texels, options.rounding, &indices);
  return PackBc1(best_endpoints, indices);
}

std::array<uint8_t, 16> EncodeBc3Block(std::span<const formats::Rgba8, 16> texels,
                                       const Bc3EncodeOptions& options) {
  std::array<uint8_t, 16> alpha_values{};
  for (int i = 0; i < 16; ++i) alpha_values[i] = texels[i].a;
  const auto alpha = EncodeBc4Block(alpha_values, options.alpha_search_radius);
  const auto colour = EncodeBc1ColourBlock(texels, options);
  std::array<uint8_t, 16> block{};
  std::copy(alpha.begin(), alpha.end(), block.begin());
  std::copy(colour.begin(), colour.end(), block.begin() + 8);
  return block;
}

uint64_t Bc3BlockSquaredError(std::span<const uint8_t, 16> block, std::span<const formats::Rgba8, 16> texels,
                              formats::Bc1PaletteRounding rounding) {
  const auto decoded = formats::DecodeDxt5Block(block, rounding);
  uint64_t sum = 0;
  for (int i = 0; i < formats::kBlockTexels; ++i) {
    const int da = int{decoded[i].a} - int{texels[i].a};
    sum += SquaredRgbError(decoded[i], texels[i]) + static_cast<uint64_t>(da * da);
  }
  return sum;
}

std::vector<uint8_t> EncodeBc3Image(std::span<const formats::Rgba8> texels, int width, int height,
                                    const Bc3EncodeOptions& options) {
  const int blocks_x = (width + 3) / 4, blocks_y = (height + 3) / 4;
  std::vector<uint8_t> out(static_cast<std::size_t>(blocks_x) * blocks_y * 16);
  tbb::parallel_for(tbb::blocked_range<int>(0, blocks_y), [&](const tbb::blocked_range<int>& rows) {
    for (int by = rows.begin(); by < rows.end(); ++by) {
      for (int bx = 0; bx < blocks_x; ++bx) {
        std::array<formats::Rgba8, 16> block_texels{};
        for (int i = 0; i < 16; ++i) {
          const int x = std::min(bx * 4 + i % 4, width - 1), y = std::min(by * 4 + i / 4, height - 1);
          block_texels[i] = texels[static_cast<std::size_t>(y) * width + x];
        }
        const auto block = EncodeBc3Block(block_texels, options);
        std::copy(block.begin(), block.end(),
                  out.begin() + (static_cast<std::size_t>(by) * blocks_x + bx) * 16);
      }
    }
  });
  return out;
}

std::vector<formats::Rgba8> DecodeBc3Image(std::span<const uint8_t> blocks, int width, int height,
                                           formats::Bc1PaletteRounding rounding) {
  const int blocks_x = (width + 3) / 4;
  std::vector<formats::Rgba8> out(static_cast<std::size_t>(width) * height);
  for (int y = 0; y < height; ++y) {
    for (int x = 0; x < width; ++x) {
      const std::size_t at = (static_cast<std::size_t>(y / 4) * blocks_x + x / 4) * 16;
      const std::span<const uint8_t, 16> block(blocks.data() + at, 16);
      out[static_cast<std::size_t>(y) * width + x] =
          formats::DecodeDxt5Texel(block, (y % 4) * 4 + x % 4, rounding);
    }
  }
  return out;
}

}  // namespace xs::bake
