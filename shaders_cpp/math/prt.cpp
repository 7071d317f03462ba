// Explicit instantiations of the PRT templates (prt.h) for the shader (float) and bake/test (double)
// precisions, so both are compiled under the module's warnings even before a caller uses them.
#include "shaders_cpp/math/prt.h"

namespace xs::shaders {

template PrtVertexOutputT<float> PrtVertex(const PrtTransferT<float, 4>&, const ShCoefficients9T<float>&,
                                           const ShVec3T<float>&, const ShVec3T<float>&);
template PrtVertexOutputT<float> PrtVertex(const PrtTransferT<float, 9>&, const ShCoefficients9T<float>&,
                                           const ShVec3T<float>&, const ShVec3T<float>&);
template PrtVertexOutputT<double> PrtVertex(const PrtTransferT<double, 4>&, const ShCoefficients9T<double>&,
                                            const ShVec3T<double>&, const ShVec3T<double>&);
template PrtVertexOutputT<double> PrtVertex(const PrtTransferT<double, 9>&, const ShCoefficients9T<double>&,
                                            const ShVec3T<double>&, const ShVec3T<double>&);
template PrtVertexOutputT<float> PrtVertexAmbient(const PrtAmbientT<float>&, const ShCoefficients9T<float>&,
                                                  const ShVec3T<float>&, const ShVec3T<float>&);
template PrtVertexOutputT<double> PrtVertexAmbient(const PrtAmbientT<double>&,
                                                   const ShCoefficients9T<double>&, const ShVec3T<double>&,
                                                   const ShVec3T<double>&);

}  // namespace xs::shaders
