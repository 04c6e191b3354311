#pragma once
// A scene with every spectrum sampled on one SpectralGrid and the λ-dependent products of the
// paper's models formed once (PAPER.md §2: C(λ) I_e(λ), I_e(λ), C(λ) I_a(λ)), in both
// representations: spectra for the spectral path, their r̄ḡb̄ integrals for the RGB path.
// The renderer and the exact path (exact_terms.hpp) both start from it.

#include <Eigen/Core>
#include <string>
#include <vector>

#include "shading/render/rgb_lights.hpp"
#include "shading/scene/scene.hpp"
#include "spectral/spectral_grid.hpp"

namespace specshade {

bool is_metal(ModelKind kind);

// What each representation knows of one object: the λ-dependent products of the models.
template <class Value>
struct ObjectTerms {
  Value ambient_object;             // C I_a           | C_0 under the ambient light
  std::vector<Value> object_light;  // C I_e           | C_0e
  std::vector<Value> light;         // I_e (Y = 1)     | C_se
};

struct PreparedObject {
  const SceneObject* object = nullptr;
  ObjectTerms<Spectrum> spectral;
  ObjectTerms<RGB> rgb;
  // Transmission of a filtering translucent object: T(λ) = its colour; in RGB the colour of T
  // under the white relative to the white, channel by channel.
  Spectrum transmission_spectral;
  RGB transmission_rgb;
  Spectrum reflectance;  // C(λ), R(λ) for metals
  Spectrum n, k;         // complex index on the grid (metals with measured data)
  bool has_complex_index = false;
};

struct PreparedScene {
  SpectralGrid grid;
  std::vector<Spectrum> lights;  // I_e at Y = 1
  Spectrum ambient;              // I_a at Y = ambient_scale
  Spectrum white_spectrum;       // E at Y = 1 (C̄_max)
  RGB white_rgb;
  Spectrum background_spectrum;  // C_bg I_main
  RGB background_rgb;
  std::vector<PreparedObject> objects;
  std::vector<Eigen::Vector3d> light_directions;  // unit
  std::vector<double> light_weights;              // a_e
};

// Samples the scene on `grid` (normally SpectralGrid(scene.wavelengths)); the RGB terms are
// integrated with the spectra the light assumption substitutes. Throws InvalidArgument for a
// scene without lights, a light or ambient of zero luminance, or a conductor Fresnel term
// without n, k data.
PreparedScene prepare_scene(const Scene& scene, const SpectralGrid& grid, RGBLights rgb_lights);

}  // namespace specshade
