// Deterministic periodic value noise for the built-in scenes' procedural textures
// (scenes/builtin_textures.cpp): a splitmix64 hash per lattice point and seed, bilinear value noise with a
// smoothstep weight that wraps (so a texture tiles), and its fractal sum (fBm). Every run and machine
// computes the same binary32 values: integer hashing, then IEEE add/sub/mul/div in a fixed order.
// Owns: the hash, PeriodicValueNoise and PeriodicFbm. Does not own: the images built from them.
#pragma once

#include <cstddef>
#include <cstdint>
#include <vector>

namespace xs::scenes::builtin_detail {

// A uniform value in [0, 1) for lattice point (x, y) of `seed`: the top 24 bits of splitmix64 of the key
// seed << 40 ^ x << 20 ^ y (x, y as uint32), divided by 2^24 (exact).
float Hash01(uint32_t seed, int x, int y);

// Value noise with `period` lattice cells across a `size` pixel texture, wrapping. At pixel p the lattice
// position is f = p · period / size (binary32, rounded to nearest), the cell floor(f), the weight
// s = t²(3 − 2t) with t = f − floor(f); the value is the bilinear blend a + (b − a)·s_y of the rows
// a = c00 + (c10 − c00)·s_x, b = c01 + (c11 − c01)·s_x, corners Hash01 at wrapped lattice points.
// The lattice values and, per pixel coordinate in [0, size), the cell and weight are computed once into
// tables; coordinates outside [0, size) are computed as they come (tests/scenes/value_noise_test.cpp
// compares with the per-pixel form, bit for bit).
class PeriodicValueNoise {
 public:
  PeriodicValueNoise(uint32_t seed, int period, int size);

  float operator()(int px, int py) const {
    const Axis ax = Along(px), ay = Along(py);
    const float c00 = lattice_[Index(ax.i0, ay.i0)], c10 = lattice_[Index(ax.i1, ay.i0)];
    const float c01 = lattice_[Index(ax.i0, ay.i1)], c11 = lattice_[Index(ax.i1, ay.i1)];
    const float a = c00 + (c10 - c00) * ax.s;
    const float b = c01 + (c11 - c01) * ax.s;
    return a + (b - a) * ay.s;
  }

 private:
  struct Axis {
    int i0, i1;  // lattice columns (rows) of the cell, wrapped into [0, period)
    float s;     // smoothstep of the position in the cell
  };
  Axis AxisOf(int p) const;
  Axis Along(int p) const { return p >= 0 && p < size_ ? axis_[static_cast<size_t>(p)] : AxisOf(p); }
  int Wrap(int v) const { return ((v % period_) + period_) % period_; }
  size_t Index(int x, int y) const {
    return static_cast<size_t>(y) * static_cast<size_t>(period_) + static_cast<size_t>(x);
  }
  int period_, size_;
  std::vector<float> lattice_;
  std::vector<Axis> axis_;
};

// Fractal sum of `octaves` octaves from `base_period` doubling, amplitudes 1, 1/2, 1/4 …, divided by the sum
// of the amplitudes (so in [0, 1]), accumulated in octave order. Octave o uses seed + 7919·o (mod 2^32).
class PeriodicFbm {
 public:
  PeriodicFbm(uint32_t seed, int base_period, int octaves, int size);

  float operator()(int px, int py) const {
    float sum = 0.0f, weight = 0.0f, amplitude = 1.0f;
    for (const PeriodicValueNoise& octave : octaves_) {
      sum += amplitude * octave(px, py);
      weight += amplitude;
      amplitude *= 0.5f;
    }
    return sum / weight;
  }

 private:
  std::vector<PeriodicValueNoise> octaves_;
};

}  // namespace xs::scenes::builtin_detail
