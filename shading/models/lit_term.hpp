#pragma once
// What one light brings to a shading point, in either representation (spectral or RGB), so
// that each model is written once (PAPER.md: eq. (1) → eq. (2), eq. (9) → eq. (11)).

#include "shading/models/geometry.hpp"

namespace specshade {

template <class Value>
struct LitTerm {
  Value object;            // light reflected by the object's colour: C(λ) I_e(λ), or C_0 of light e
  Value light;             // the light itself: I_e(λ), or C_s of light e
  double weight = 1.0;     // a_e: 1 for the main light, <= 1 for secondary lights (PAPER.md §4)
  ShadingGeometry geometry;
};

}  // namespace specshade
