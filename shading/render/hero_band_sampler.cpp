#include "shading/render/hero_band_sampler.hpp"

#include <algorithm>

#include "shading/render/evaluation_paths.hpp"
#include "shading/render/shade.hpp"
#include "spectral/errors.hpp"

namespace specshade {

HeroBandSampler::HeroBandSampler(const PreparedScene& full) : full_(full), sample_(full) {
  if (full.grid.size() < 4) throw InvalidArgument("hero-wavelength sampling needs at least 4 bands on the " + full.grid.name());
  gather({0, 1, 2, 3});  // sizes the spectra once
}

std::array<int, 4> HeroBandSampler::bands_of(int hero, int bands) {
  std::array<int, 4> out{};
  for (int q = 0; q < 4; ++q) out[static_cast<std::size_t>(q)] = (hero + q * bands / 4) % bands;
  return out;
}

void HeroBandSampler::gather(const std::array<int, 4>& bands) {
  auto take = [&bands](const Spectrum& from, Spectrum& to) {
    if (from.size() == 0) return;  // absent (no n, k)
    to.resize(4);
    for (int q = 0; q < 4; ++q) to(q) = from(bands[static_cast<std::size_t>(q)]);
  };
  for (std::size_t e = 0; e < full_.lights.size(); ++e) take(full_.lights[e], sample_.lights[e]);
  take(full_.ambient, sample_.ambient);
  take(full_.white_spectrum, sample_.white_spectrum);
  take(full_.background_spectrum, sample_.background_spectrum);
  for (std::size_t i = 0; i < full_.objects.size(); ++i) {
    const PreparedObject& f = full_.objects[i];
    PreparedObject& s = sample_.objects[i];
    take(f.spectral.ambient_object, s.spectral.ambient_object);
    for (std::size_t e = 0; e < f.spectral.light.size(); ++e) {
      take(f.spectral.object_light[e], s.spectral.object_light[e]);
      take(f.spectral.light[e], s.spectral.light[e]);
    }
    take(f.transmission_spectral, s.transmission_spectral);
    take(f.reflectance, s.reflectance);
    take(f.n, s.n);
    take(f.k, s.k);
  }
}

RGB HeroBandSampler::pixel(const RenderPlan& plan, const std::vector<Hit>& hits, int samples, Pcg32& rng) {
  const int N = full_.grid.size();
  const auto& w = full_.grid.to_CIE_RGB();
  RGB sum = RGB::Zero();
  for (int j = 0; j < samples; ++j) {
    const int hero = std::min(N - 1, static_cast<int>(rng.uniform() * N));
    const std::array<int, 4> bands = bands_of(hero, N);
    gather(bands);
    Spectrum S = shade(SpectralShading{sample_}, sample_, plan, hits, 0, scratch_);
    make_finite(S);
    for (int q = 0; q < 4; ++q) sum += w.col(bands[static_cast<std::size_t>(q)]).array() * S(q);
  }
  return sum * (static_cast<double>(N) / 4.0 / static_cast<double>(samples));
}

}  // namespace specshade
