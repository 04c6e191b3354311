#include "shading/hero_wavelength_sampler.hpp"

#include "shading/evaluation_paths.hpp"
#include "shading/shade.hpp"
#include "spectral/errors.hpp"

namespace specshade {

std::uint64_t splitmix64(std::uint64_t& state) {
  std::uint64_t z = (state += 0x9e3779b97f4a7c15ULL);
  z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ULL;
  z = (z ^ (z >> 27)) * 0x94d049bb133111ebULL;
  return z ^ (z >> 31);
}

HeroWavelengthSampler::HeroWavelengthSampler(const PreparedScene& full) : full_(full), sample_(full) {
  if (full.grid.size() < 4) throw InvalidArgument("hero-wavelength sampling needs at least 4 bands on the " + full.grid.name());
  gather({0, 1, 2, 3});  // sizes the spectra once
}

std::array<int, 4> HeroWavelengthSampler::bands_of(int hero, int bands) {
  std::array<int, 4> out{};
  for (int q = 0; q < 4; ++q) out[static_cast<std::size_t>(q)] = (hero + q * bands / 4) % bands;
  return out;
}

void HeroWavelengthSampler::gather(const std::array<int, 4>& bands) {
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

RGB HeroWavelengthSampler::pixel(const RenderPlan& plan, const std::vector<Hit>& hits, int samples, std::uint64_t stream) {
  const int N = full_.grid.size();
  const auto& w = full_.grid.to_CIE_RGB();
  RGB sum = RGB::Zero();
  for (int j = 0; j < samples; ++j) {
    const int hero = static_cast<int>(splitmix64(stream) % static_cast<std::uint64_t>(N));
    const std::array<int, 4> bands = bands_of(hero, N);
    gather(bands);
    Spectrum S = shade(SpectralPath{sample_}, sample_, plan, hits, 0);
    make_finite(S);
    for (int q = 0; q < 4; ++q) sum += w.col(bands[static_cast<std::size_t>(q)]).array() * S(q);
  }
  return sum * (static_cast<double>(N) / 4.0 / static_cast<double>(samples));
}

}  // namespace specshade
