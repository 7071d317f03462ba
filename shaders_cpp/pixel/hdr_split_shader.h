// The last step of every lit pixel shader of the frame: exposed radiance split into the render targets of an
// HDR scheme (xenos_formats/hdr_scheme.h SplitRadiance; docs/evidence/halo3.md §1.4 for `dual`, whose two
// targets are written by the same draw, MRT). Owns: the wrapping shader, the target count. Does not own: the
// per-lane split and the fp32 reference's layout (hdr_split_lanes.h), the shading (the wrapped shader), the
// split rule, the target formats.
//
// The wrapped shader writes (rgb, alpha) to its target 0. The split clamps negative colours to 0
// (clamp_positive) for every scheme, fp32 included, so that all schemes see the same input.
// fp32 (HdrSchemeKind::kFp32) has no Xenos target; the frame stores it as two k_32_32_FLOAT targets:
// target 0 = (r, g), target 1 = (b, a); both carry alpha in their fourth output so that SrcAlpha blending of
// either target uses the pixel's alpha.
#pragma once

#include "raster/shader.h"
#include "shaders_cpp/pixel/hdr_split_lanes.h"
#include "xenos_formats/hdr_scheme.h"

namespace xs::shaders {

// Number of colour targets a scheme's frame binds: 2 for dual and for the fp32 reference, else 1.
inline int HdrSchemeTargetCount(const formats::HdrScheme& scheme) {
  return scheme.kind == formats::HdrSchemeKind::kDual || scheme.kind == formats::HdrSchemeKind::kFp32 ? 2 : 1;
}

class HdrSplitShader final : public raster::PixelShader {
 public:
  HdrSplitShader(const raster::PixelShader* inner, const formats::HdrScheme& scheme)
      : inner_(inner), scheme_(scheme) {}

  // The split runs on lanes (hdr_split_lanes.h); SplitRadianceBlockScalar is its reference, same bytes.
  void Shade(const raster::PixelInputs& in, raster::PixelOutputs& out) const override {
    inner_->Shade(in, out);
    SplitRadianceBlockLanes(scheme_, out);
  }
  bool WritesDepth() const override { return inner_->WritesDepth(); }
  bool MayDiscard() const override { return inner_->MayDiscard(); }
  bool ReadsDepth() const override { return inner_->ReadsDepth(); }
  int ColorOutputs() const override { return HdrSchemeTargetCount(scheme_); }

 private:
  const raster::PixelShader* inner_;
  formats::HdrScheme scheme_;
};

}  // namespace xs::shaders
