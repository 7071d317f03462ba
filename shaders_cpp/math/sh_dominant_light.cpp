#include "shaders_cpp/math/sh_dominant_light.h"

namespace xs::shaders {

template <typename T>
DominantLightSplitT<T> SplitDominantLight(const ShRgb9T<T>& cs, const ShVec3T<T>& weights) {
  DominantLightSplitT<T> split;
  split.direction = DominantLightDirection(cs, weights);
  split.intensity = DominantLightIntensityLeastSquares(cs, split.direction);
  split.residual = SubtractDirectionalLight(cs, split.direction, split.intensity);
  return split;
}

template DominantLightSplitT<float> SplitDominantLight(const ShRgb9T<float>&, const ShVec3T<float>&);
template DominantLightSplitT<double> SplitDominantLight(const ShRgb9T<double>&, const ShVec3T<double>&);

}  // namespace xs::shaders
