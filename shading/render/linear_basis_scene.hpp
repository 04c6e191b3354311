#pragma once
// The spectral path on a linear basis (Peercy 1993, "Linear color representations for full
// spectral rendering", SIGGRAPH '93): every spectrum the models combine is m coefficients on
// an orthonormal basis B (bands × m) of the scene's own products at 1 nm — the first m left
// singular vectors of the matrix whose columns are the products C I_e, I_e, C I_a, the
// background and E, each also times every filter's T (Peercy's characteristic vectors of the
// scene's spectra). Then
//   a spectrum s ≈ B σ,  σ = Bᵀ s;   a transmission T acts as the m × m matrix Bᵀ diag(T) B;
//   the colour is (W B) σ, W the r̄ḡb̄ weights of the grid.
// A metal's F(λ, θ) I_e(λ) varies per pixel: it is projected at run time (cost ∝ bands).

#include <Eigen/Core>
#include <vector>

#include "shading/render/prepared_scene.hpp"

namespace specshade {

struct LinearBasisScene {
  const PreparedScene* full = nullptr;  // the scene at 1 nm (for the Fresnel products)
  Eigen::MatrixXd basis;                // B: bands × m, orthonormal columns
  Eigen::Matrix<double, 3, Eigen::Dynamic> to_CIE_RGB;  // W B
  std::vector<ObjectTerms<Spectrum>> objects;           // σ of each product
  std::vector<Eigen::MatrixXd> transmission;            // Bᵀ diag(T) B per object (filters)
  Spectrum white, background;
  double captured_energy = 0;  // share of the squared singular values the m components keep
};

// Throws InvalidArgument for m < 1; m above the number of independent products is reduced.
LinearBasisScene project_scene(const PreparedScene& full, int components);

}  // namespace specshade
