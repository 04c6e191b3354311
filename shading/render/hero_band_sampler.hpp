#pragma once
// The spectral path by hero-wavelength Monte Carlo (Wilkie, Nawaz, Droske, Weidlich &
// Hanika 2014, "Hero wavelength spectral sampling"; as pbrt-v4 and Mitsuba 3 sample four
// wavelengths per camera sample). On the 1 nm grid of N bands, a sample draws a hero band h
// uniformly and takes the companions h + ⌊qN/4⌋ (mod N), q = 1, 2, 3; every band is in a
// sample with probability 4/N, so
//   RGB ≈ (1/M) Σ_samples (N/4) Σ_q w(λ_q) S(λ_q)
// is unbiased for the 1 nm sum Σ_λ w(λ) S(λ) (w the r̄ḡb̄ weights of the grid). The models
// run on the four sampled values, gathered from the scene prepared at 1 nm. (The continuous
// sampler with pbrt-v4's visible pdf, for spectra looked up at any wavelength, is
// spectral/integration/hero_wavelength.hpp; on a scene the bands keep the estimate unbiased for exactly
// the 1 nm reference.)

#include <array>
#include <cstdint>
#include <vector>

#include "shading/render/prepared_scene.hpp"
#include "shading/render/ray_hits.hpp"
#include "shading/render/render_plan.hpp"
#include "shading/render/shade.hpp"
#include "spectral/pcg32.hpp"

namespace specshade {

class HeroBandSampler {
 public:
  // full: the scene prepared on a uniform grid (1 nm for the reference estimate), at least 4
  // bands. Keeps a reference to it. Throws InvalidArgument for fewer bands.
  explicit HeroBandSampler(const PreparedScene& full);

  // The estimate at one pixel from `samples` samples drawn from rng.
  RGB pixel(const RenderPlan& plan, const std::vector<Hit>& hits, int samples, Pcg32& rng);

  // The four bands of a sample with hero band `hero` on `bands` bands.
  static std::array<int, 4> bands_of(int hero, int bands);

 private:
  void gather(const std::array<int, 4>& bands);

  const PreparedScene& full_;
  PreparedScene sample_;  // the scene on the four sampled wavelengths
  ShadeScratch<Spectrum> scratch_;
};

}  // namespace specshade
