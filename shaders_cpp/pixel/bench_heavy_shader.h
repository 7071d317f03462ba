// The heavy shader of the shared benchmark workloads (`heavy_*` of `xenoscope bench`; the workload's text is
// cli/bench_workloads.h): GGX with Smith-Schlick and Schlick's Fresnel under one point light with
// inverse-square falloff, SH9 ambient with Ramamoorthi-Hanrahan's Grace Cathedral coefficients, Reinhard and
// a square root. Owns: the shader, on lanes (run-time dispatch to the best Highway target of the CPU), and
// its scalar per-lane form, which is the reference the lane form must equal bit for bit
// (tests/shaders_cpp/pixel/bench_heavy_shader_test.cpp). Not part of the Halo 3 material.
//
// Inputs: varying 0 = surface position (x, y, z), varying 1 = unnormalised normal. Output: target 0 =
// (sqrt(c / (1 + c)), alpha).
#pragma once

#include "raster/shader.h"

namespace xs::shaders {

struct BenchHeavyParams {
  float light_y = 0.5f;  // the light's y (the bench moves it a little per frame)
  float alpha = 1.0f;    // the output alpha
};

// The reference: the workload's formulas in scalar binary32, lane by lane (all 16 lanes).
void ShadeBenchHeavyScalar(const BenchHeavyParams& params, const raster::PixelInputs& in,
                           raster::PixelOutputs& out);

// The same on lanes (HWY_DYNAMIC_DISPATCH to the chosen target).
void ShadeBenchHeavyLanes(const BenchHeavyParams& params, const raster::PixelInputs& in,
                          raster::PixelOutputs& out);

class BenchHeavyShader final : public raster::PixelShader {
 public:
  BenchHeavyParams params;
  void Shade(const raster::PixelInputs& in, raster::PixelOutputs& out) const override {
    ShadeBenchHeavyLanes(params, in, out);
  }
};

}  // namespace xs::shaders
