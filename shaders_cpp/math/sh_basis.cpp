#include "shaders_cpp/math/sh_basis.h"

namespace xs::shaders {

const char* ShBasisLabel(int i) {
  static constexpr std::array<const char*, 9> kLabels = {
      "l=0 m=0: K0",           "l=1 m=-1: -K1*y",   "l=1 m=0: K1*z",          "l=1 m=1: -K1*x",
      "l=2 m=-2: K2*x*y",      "l=2 m=-1: -K2*y*z", "l=2 m=0: K20*(3*z^2-1)", "l=2 m=1: -K2*x*z",
      "l=2 m=2: K22*(x^2-y^2)"};
  return (i >= 0 && i < 9) ? kLabels[static_cast<std::size_t>(i)] : "not an order-2 SH index";
}

}  // namespace xs::shaders
