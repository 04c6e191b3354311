// Stress tests of the shading models (PAPER.md §2-4): every model and every Fresnel / facet
// variant over millions of random and adversarial inputs (grazing and back-facing cosines,
// ±0, rounding a hair outside [0, 1], L = −V, Beckmann m -> 0 and α -> 90°, conductors with
// k -> 0 and n -> 1, R -> 1 in eq. (19), exponents 0 and 1e4, zero, denormal and huge
// intensities), counting evaluations and non-finite results, plus the analytic limits.
//
// The contract measured here:
// - "physically scaled" finite inputs — intensities and colours in [0, 1e6], weights in
//   [0, 1], Beckmann lobes either from eq. (14) (lobes_from_constraint, any m >= 1e-150) or
//   raw with w <= 1 and m >= 1e-8 — give finite results, also after rounding to float (the
//   image storage), with a relative rounding error <= 2^-24;
// - huge inputs (intensities 1e300, raw mirror lobes m = 1e-150 with w = 1, whose D(0) is
//   kBeckmannCap = 1e300) may saturate to +Inf, but never give NaN.
//   (G/(N·V) is at most 2/(V·H) <= 4e12 since H exists only for ‖L + V‖ > 1e-12, so
//   physically scaled results are below 4e12 · 2e16 · 1e6 < FLT_MAX.)
#include <gtest/gtest.h>

#include <Eigen/Geometry>

#include <array>
#include <bit>
#include <cfloat>
#include <chrono>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <limits>
#include <map>
#include <random>
#include <span>
#include <sstream>
#include <string>
#include <vector>

#include "shading/models/fresnel.hpp"
#include "shading/models/geometry.hpp"
#include "image/image.hpp"
#include "shading/models/metal.hpp"
#include "shading/models/microfacet.hpp"
#include "shading/models/phong.hpp"
#include "shading/models/translucency.hpp"
#include "spectral/spectral_grid.hpp"

namespace specshade {
namespace {

constexpr double kDenormal = 5e-324;
constexpr double kHair = 1.0 + 1e-15;
constexpr std::array<FresnelModel, 4> kFresnelModels{FresnelModel::NormalIncidence, FresnelModel::CookTorranceFromR,
                                                     FresnelModel::ExactConductor, FresnelModel::Schlick};

// Counts evaluations and non-finite results; keeps a description of the first offender.
struct Tally {
  std::int64_t evaluations = 0;
  std::int64_t non_finite = 0;
  std::int64_t nan = 0;
  std::string first;
  std::string first_nan;

  template <class Describe>
  void check(double v, const char* function, const Describe& describe) {
    ++evaluations;
    if (std::isfinite(v)) return;
    ++non_finite;
    if (first.empty() || (std::isnan(v) && first_nan.empty())) {
      const std::string text = std::string(function) + " = " + std::to_string(v) + " at " + describe();
      if (first.empty()) first = text;
      if (std::isnan(v)) first_nan = text;
    }
    if (std::isnan(v)) ++nan;
  }
  template <class Describe>
  void check(const RGB& v, const char* function, const Describe& describe) {
    ++evaluations;
    if (v.allFinite()) return;
    ++non_finite;
    const bool is_nan = v.isNaN().any();
    if (is_nan) ++nan;
    if (first.empty() || (is_nan && first_nan.empty())) {
      std::ostringstream s;
      s.precision(17);
      s << function << " = (" << v.transpose() << ") at " << describe();
      if (first.empty()) first = s.str();
      if (is_nan) first_nan = s.str();
    }
  }
};

// Records violated invariants (limits, ranges), counted per kind, with the first input of each.
struct Violations {
  std::int64_t count = 0;
  std::map<std::string, std::pair<std::int64_t, std::string>> kinds;
  template <class Describe>
  void expect(bool ok, const char* what, const Describe& describe) {
    if (ok) return;
    ++count;
    auto& kind = kinds[what];
    if (kind.first++ == 0) kind.second = describe();
  }
  std::string report() const {
    std::string r;
    for (const auto& [what, kind] : kinds)
      r += "\n  " + std::to_string(kind.first) + " x " + what + ", first at " + kind.second;
    return r;
  }
};

std::string fmt(double x) {
  char buffer[40];
  std::snprintf(buffer, sizeof buffer, "%.17g", x);
  return buffer;
}
std::string fmt(const Eigen::Vector3d& v) {
  char buffer[80];
  std::snprintf(buffer, sizeof buffer, "(%.17g, %.17g, %.17g)", v.x(), v.y(), v.z());
  return buffer;
}

class Inputs {
 public:
  explicit Inputs(std::uint64_t seed) : rng_(seed) {}

  double uniform(double lo = 0.0, double hi = 1.0) { return std::uniform_real_distribution<double>(lo, hi)(rng_); }
  std::size_t index(std::size_t n) { return std::uniform_int_distribution<std::size_t>(0, n - 1)(rng_); }
  bool chance(double p) { return uniform() < p; }
  template <std::size_t N>
  double pick(const std::array<double, N>& values) { return values[index(N)]; }
  // 10^u, u uniform in [lo, hi]: magnitudes over many decades.
  double decades(double lo, double hi) { return std::pow(10.0, uniform(lo, hi)); }

  Eigen::Vector3d unit() {
    std::normal_distribution<double> normal;
    for (;;) {
      const Eigen::Vector3d v(normal(rng_), normal(rng_), normal(rng_));
      const double n = v.norm();
      if (n > 1e-3) return v / n;
    }
  }

  // A cosine as a caller may pass one: mostly in [0, 1], often exactly at or a rounding
  // error outside the ends, or grazing over many decades.
  double cosine() {
    static const std::array<double, 16> kAdversarial{
        0.0, -0.0, kDenormal, -kDenormal, 1e-300, -1e-300, 1e-16, -1e-16, 1e-8, 0.5, 1.0 - 1e-16, 1.0, kHair,
        std::nextafter(1.0, 2.0), std::nextafter(1.0, 0.0), 2.2250738585072014e-308};
    switch (index(4)) {
      case 0: return pick(kAdversarial);
      case 1: return decades(-320, 0);
      default: return uniform();
    }
  }

  // Intensities / colour channels, physically scaled ([0, 1e6]).
  double intensity() {
    static constexpr std::array<double, 8> kSpecial{0.0, kDenormal, 1e-300, 1e-16, 1.0, 1e6, 0.5, 1e-3};
    switch (index(4)) {
      case 0: return pick(kSpecial);
      case 1: return decades(-30, 6);
      default: return uniform();
    }
  }
  RGB colour() { return RGB(intensity(), intensity(), intensity()); }

  double exponent() {
    static constexpr std::array<double, 7> kSpecial{0.0, 1.0, 1e4, 1e-300, 2.0, 0.5, 1e3};
    return chance(0.5) ? pick(kSpecial) : uniform(0, 100);
  }
  double unit_parameter() {  // d, W, w, a_e, t_h in [0, 1]
    static constexpr std::array<double, 5> kSpecial{0.0, 1.0, kDenormal, 1.0 - 1e-16, 0.5};
    return chance(0.4) ? pick(kSpecial) : uniform();
  }
  double roughness() {  // raw lobes, physically scaled: m >= 1e-8
    static constexpr std::array<double, 7> kSpecial{1e-8, 1e-6, 1e-3, 0.1, 0.4, 10.0, 1e4};
    return chance(0.5) ? pick(kSpecial) : decades(-8, 2);
  }
  double constraint_roughness() {  // eq. (14): any m >= 1e-150
    static constexpr std::array<double, 6> kSpecial{1e-150, 1e-100, 1e-8, 0.1, 0.4, 1e4};
    return chance(0.5) ? pick(kSpecial) : decades(-150, 2);
  }
  double index_n() {
    static constexpr std::array<double, 16> kSpecial{0.0,         kDenormal, 1e-300, 1e-100,   1.0, 1.0 + 1e-15,
                                                     1.0 - 1e-15, 1.0 + 1e-8, 0.2,   1.5,      3.0, 1e100,
                                                     1e101,       1e300,      kMaxIndexFromReflectance, 1e-101};
    switch (index(3)) {
      case 0: return pick(kSpecial);
      case 1: return decades(-3, 2);
      default: return uniform(0, 5);
    }
  }
  double index_k() {
    static constexpr std::array<double, 9> kSpecial{0.0, kDenormal, 1e-300, 1e-15, 1e-8, 1.0, 5.0, 1e100, 1e300};
    switch (index(3)) {
      case 0: return pick(kSpecial);
      case 1: return decades(-3, 2);
      default: return uniform(0, 10);
    }
  }

  // A surface normal: the z axis (exact tangents) or random.
  Eigen::Vector3d normal() { return chance(0.3) ? Eigen::Vector3d(0, 0, 1) : unit(); }

  // A unit vector perpendicular to N (to rounding).
  Eigen::Vector3d tangent(const Eigen::Vector3d& N) {
    for (;;) {
      const Eigen::Vector3d t = N.cross(unit());
      const double n = t.norm();
      if (n > 1e-3) return t / n;
    }
  }
  // Tiny normal components: exactly 0, ±0, denormal, slightly negative from rounding.
  double grazing_offset() {
    static constexpr std::array<double, 10> kOffsets{0.0, -0.0, kDenormal, -kDenormal, 1e-300, -1e-300,
                                                     1e-17,  -1e-17, 1e-12, -1e-12};
    return pick(kOffsets);
  }
  // Lengths a caller may pass (the inputs are normalised by from_directions).
  double length() {
    static constexpr std::array<double, 8> kLengths{1.0, 1.0, 1.0, 1.0, kDenormal, 1e-300, 1e300, 0.0};
    return pick(kLengths);
  }

  // N, L, V: random, and the degenerate configurations.
  void directions(Eigen::Vector3d& N, Eigen::Vector3d& L, Eigen::Vector3d& V) {
    N = normal();
    switch (index(10)) {
      case 0: L = unit(); V = unit(); break;
      case 1: L = unit(); V = -L; break;  // L = −V exactly
      case 2: L = unit(); V = L; break;
      case 3: L = unit(); V = 2.0 * N.dot(L) * N - L; break;  // viewer at the mirror direction
      case 4: L = tangent(N) + grazing_offset() * N; V = unit(); break;  // grazing light
      case 5: L = unit(); V = tangent(N) + grazing_offset() * N; break;  // grazing view
      case 6: {  // both grazing, mirrored (L -> −V along the horizon)
        const Eigen::Vector3d t = tangent(N);
        L = t + grazing_offset() * N;
        V = -t + grazing_offset() * N;
        break;
      }
      case 7: L = N; V = unit(); break;
      case 8: L = N; V = N; break;
      default: {  // a hair from the normal: N·L = 1 + rounding
        L = N + 1e-9 * tangent(N);
        V = N + uniform(-1e-8, 1e-8) * tangent(N);
        break;
      }
    }
    if (chance(0.1)) L *= length();
    if (chance(0.1)) V *= length();
    if (chance(0.05)) N *= length();
  }

 private:
  std::mt19937_64 rng_;
};

bool in_unit(double x) { return x >= 0.0 && x <= 1.0; }

// The invariants from_directions promises (geometry.hpp).
template <class Describe>
void check_geometry(const ShadingGeometry& g, Violations& v, const Describe& describe) {
  const bool cosines_ok = in_unit(g.cos_theta) && in_unit(g.cos_delta) && in_unit(g.cos_alpha) &&
                          in_unit(g.cos_view) && in_unit(g.cos_half_view);
  v.expect(cosines_ok, "a cosine outside [0, 1] or NaN", describe);
  v.expect(g.lit || (g.cos_theta == 0 && g.cos_delta == 0 && g.cos_alpha == 0 && g.cos_half_view == 0 &&
                     !g.has_half_vector),
           "an unlit geometry with light terms", describe);
  v.expect(!g.has_half_vector || g.cos_half_view > 0.0, "a half vector with V·H = 0", describe);
}

// Float storage: |float(x) − x| <= 2^-24 |x| in float's normal range, <= 2^-150 below it.
struct FloatRounding {
  double max_relative = 0.0;
  std::int64_t overflow = 0;   // finite doubles beyond FLT_MAX (stored as Inf)
  std::int64_t violations = 0;
  ImageRGB image{1, 1};
  void store(const RGB& c) {
    image.at(0, 0) = c.cast<float>();
    const Eigen::Array3f stored = image.at(0, 0);
    for (int i = 0; i < 3; ++i) {
      const double x = c[i], f = static_cast<double>(stored[i]);
      if (!std::isfinite(x)) continue;
      const double ax = std::abs(x);
      if (ax > static_cast<double>(FLT_MAX)) {
        // Rounds to FLT_MAX up to FLT_MAX + half an ulp, else Inf.
        if (!std::isfinite(f)) ++overflow;
        continue;
      }
      if (ax >= static_cast<double>(FLT_MIN)) {
        const double rel = std::abs(f - x) / ax;
        max_relative = std::max(max_relative, rel);
        if (rel > 0x1p-24) ++violations;
      } else if (std::abs(f - x) > 0x1p-150) {
        ++violations;
      }
    }
  }
};

struct Scenario {
  Eigen::Vector3d N, L, V, L2;
  PhongParameters phong;
  TranslucencyParameters translucency;
  std::array<std::array<BeckmannLobe, 2>, 2> lobes{};
  std::array<std::array<CosineLobe, 2>, 2> cosine_lobes{};
  double n = 1, k = 0, c = 0;
  std::array<LitTerm<RGB>, 2> lights{};
  RGB ambient, behind, white;

  std::string describe() const {
    std::ostringstream s;
    s << "N=" << fmt(N) << " L=" << fmt(L) << " V=" << fmt(V) << " L2=" << fmt(L2) << " d=" << fmt(phong.d)
      << " W=" << fmt(phong.W) << " n=" << fmt(phong.n) << " t_h=" << fmt(translucency.t_h)
      << " t_p=" << fmt(translucency.t_p) << " lobes=(" << fmt(lobes[0][0].weight) << "," << fmt(lobes[0][0].m)
      << ";" << fmt(lobes[0][1].weight) << "," << fmt(lobes[0][1].m) << ") cos-lobe exps=("
      << fmt(cosine_lobes[0][0].exponent) << "," << fmt(cosine_lobes[0][1].exponent) << ") object="
      << fmt(lights[0].object[0]) << " light=" << fmt(lights[0].light[0]) << " weight=" << fmt(lights[0].weight)
      << " fresnel n=" << fmt(n) << " k=" << fmt(k) << " cos=" << fmt(c);
    return s.str();
  }
};

// Random scenario; huge = intensities 1e300 and raw mirror lobes m = 1e-150 (saturation allowed).
void make_scenario(Inputs& in, Scenario& s, bool huge) {
  in.directions(s.N, s.L, s.V);
  s.L2 = in.chance(0.5) ? in.unit() : -s.V;
  const auto g1 = ShadingGeometry::from_directions(s.N, s.L, s.V);
  const auto g2 = ShadingGeometry::from_directions(s.N, s.L2, s.V);
  s.phong = {in.unit_parameter(), in.unit_parameter(), in.exponent()};
  static constexpr std::array<double, 6> kTp{0.0, 1e-300, 0.5, 1.0, 2.0, 100.0};
  s.translucency = {in.unit_parameter(), in.unit_parameter(), in.exponent(), in.unit_parameter(),
                    in.chance(0.5) ? in.pick(kTp) : in.uniform(0, 2), false};
  for (int e = 0; e < 2; ++e) {
    auto& lobes = s.lobes[static_cast<std::size_t>(e)];
    if (huge) {
      lobes = {BeckmannLobe{1.0, 1e-150}, BeckmannLobe{in.unit_parameter(), in.chance(0.5) ? kDenormal : 1e-150}};
    } else if (in.chance(0.5)) {
      lobes = lobes_from_constraint(s.phong.d, in.constraint_roughness(), in.constraint_roughness(), in.uniform());
    } else {
      lobes = {BeckmannLobe{in.unit_parameter(), in.roughness()}, BeckmannLobe{in.unit_parameter(), in.roughness()}};
    }
    for (auto& lobe : s.cosine_lobes[static_cast<std::size_t>(e)]) lobe = {in.unit_parameter(), in.exponent()};
  }
  const auto colour = [&] { return huge && in.chance(0.7) ? RGB(1e300, in.intensity(), 1e300) : in.colour(); };
  s.lights[0] = {colour(), colour(), in.unit_parameter(), g1};
  s.lights[1] = {colour(), colour(), in.unit_parameter(), g2};
  s.ambient = colour();
  s.behind = colour();
  s.white = in.chance(0.5) ? RGB(1, 1, 1) : colour();
  s.n = in.index_n();
  s.k = in.index_k();
  s.c = in.chance(0.5) ? g1.cos_half_view : in.cosine();
}

struct StressResult {
  Tally tally;
  Violations violations;
  FloatRounding rounding;
  double max_abs = 0.0;
  double max_attenuation = 0.0;
};

// One scenario through every model and every Fresnel / facet variant.
void evaluate(const Scenario& s, StressResult& r, bool store_floats) {
  const auto describe = [&] { return s.describe(); };
  Tally& t = r.tally;
  Violations& v = r.violations;
  const std::span<const LitTerm<RGB>> lights(s.lights);
  const auto& g = s.lights[0].geometry;

  check_geometry(g, v, describe);
  check_geometry(s.lights[1].geometry, v, describe);

  const auto record = [&](const RGB& c, const char* function) {
    t.check(c, function, describe);
    if (c.allFinite()) r.max_abs = std::max(r.max_abs, c.abs().maxCoeff());
    if (store_floats) r.rounding.store(c);
  };
  record(phong<RGB>(s.ambient, lights, s.phong), "phong");
  record(phong_white_highlight<RGB>(s.ambient, lights, s.white, s.phong), "phong_white_highlight");
  record(translucent<RGB>(s.behind, s.ambient, lights, s.white, g.cos_view, s.translucency), "translucent");
  const double t_kay = kay_opacity(s.c, s.translucency.t_h, s.translucency.t_p);
  t.check(t_kay, "kay_opacity", describe);
  v.expect(in_unit(t_kay), "kay_opacity outside [0, 1]", describe);

  const auto distribution_for = [&](std::size_t e) {
    return [&lobes = s.lobes[e]](double c) { return two_lobe_beckmann(lobes, c); };
  };
  record(metal_microfacet<RGB>(s.ambient, lights, distribution_for, kEq11SpecularScale), "metal_microfacet eq11");
  record(metal_microfacet<RGB>(s.ambient, lights, distribution_for, kEq12SpecularScale), "metal_microfacet eq12");
  const auto lobes_for = [&](std::size_t e) { return std::span<const CosineLobe>(s.cosine_lobes[e]); };
  record(metal_cosine_power<RGB>(s.ambient, lights, lobes_for, CosinePowerForm::HalfVector), "metal_cosine_power eq15");
  record(metal_cosine_power<RGB>(s.ambient, lights, lobes_for, CosinePowerForm::MirrorDirection),
         "metal_cosine_power eq16");

  for (const auto& l : s.lights) {
    const double a = attenuation_over_cos_view(l.geometry);
    t.check(a, "attenuation_over_cos_view", describe);
    v.expect(a >= 0.0 && a <= 4.1e12, "G/(N·V) outside [0, 2/(V·H)] <= 4.1e12", describe);
    r.max_attenuation = std::max(r.max_attenuation, a);
    const double G = geometric_attenuation(l.geometry);
    t.check(G, "geometric_attenuation", describe);
    v.expect(in_unit(G), "G outside [0, 1]", describe);
    if (l.geometry.cos_view > 1e-3 && l.geometry.has_half_vector)
      v.expect(std::abs(a - G / l.geometry.cos_view) <= 1e-13 * std::max(1.0, a), "G/(N·V) != G / (N·V)", describe);
  }

  const double ca = in_unit(s.c) ? s.c : g.cos_alpha;
  for (const auto& lobe : s.lobes[0]) {
    const double D = beckmann(lobe.m, s.c);
    t.check(D, "beckmann", describe);
    v.expect(D >= 0.0 && D <= kBeckmannCap, "beckmann outside [0, cap]", describe);
    t.check(beckmann(lobe.m, ca), "beckmann", describe);
  }
  const double D2 = two_lobe_beckmann(s.lobes[0], s.c);
  t.check(D2, "two_lobe_beckmann", describe);
  v.expect(D2 >= 0.0 && D2 <= kBeckmannCap, "two_lobe_beckmann outside [0, cap]", describe);

  for (const FresnelModel model : kFresnelModels) {
    const double F = fresnel(model, s.c, s.n, s.k);
    t.check(F, "fresnel", describe);
    v.expect(in_unit(F), "fresnel outside [0, 1]", describe);
  }
  const auto polarised = fresnel_conductor_polarised(s.c, s.n, s.k);
  t.check(polarised.Rs, "fresnel_conductor Rs", describe);
  t.check(polarised.Rp, "fresnel_conductor Rp", describe);
  v.expect(in_unit(polarised.Rs) && in_unit(polarised.Rp), "conductor Rs/Rp outside [0, 1]", describe);
  const double Fc = fresnel_dielectric_cook_torrance(s.c, s.n);
  t.check(Fc, "fresnel_dielectric_cook_torrance", describe);
  v.expect(in_unit(Fc), "eq. (19) outside [0, 1]", describe);
  const double n_from_R = index_from_normal_reflectance(s.c);  // s.c doubles as a reflectance R in [0, 1]
  t.check(n_from_R, "index_from_normal_reflectance", describe);
  // (the largest value is 2^55, see AnalyticLimits: 1 + √(1 − 2⁻⁵³) rounds to 2)
  v.expect(n_from_R >= 1.0 && n_from_R <= 0x1p55, "index_from_normal_reflectance out of [1, 2^55]",
           describe);
  const double Fr = fresnel_dielectric_cook_torrance(g.cos_half_view, n_from_R);
  t.check(Fr, "eq19(index_from_normal_reflectance)", describe);
  v.expect(in_unit(Fr), "eq. (19) of n(R) outside [0, 1]", describe);
  const double Fs = fresnel_schlick(s.c, s.k / (1.0 + s.k));
  t.check(Fs, "fresnel_schlick", describe);
  v.expect(in_unit(Fs), "schlick outside [0, 1]", describe);

  // Analytic limits that hold for every input.
  const double R0 = normal_incidence_reflectance(s.n, s.k);
  v.expect(fresnel(FresnelModel::NormalIncidence, s.c, s.n, s.k) == R0, "normal-incidence model != R0", describe);
  v.expect(std::abs(fresnel_conductor(1.0, s.n, s.k) - R0) <= 4e-15, "conductor at cos θ = 1 != R0", describe);
  v.expect(std::abs(fresnel_conductor(kHair, s.n, s.k) - R0) <= 4e-15, "conductor at cos θ = 1 + 1e-15 != R0",
           describe);
  v.expect(fresnel_schlick(1.0, R0) == R0 && fresnel(FresnelModel::Schlick, 1.0, s.n, s.k) == R0,
           "schlick at normal incidence != F0", describe);
  if (!(s.n == 1.0 && s.k == 0.0)) {
    v.expect(std::abs(fresnel_conductor(0.0, s.n, s.k) - 1.0) <= 1e-15, "conductor at grazing != 1", describe);
    v.expect(std::abs(fresnel_conductor(-1e-17, s.n, s.k) - 1.0) <= 1e-15, "conductor at cos = -1e-17 != 1",
             describe);
  }
  if (s.n != 1.0) v.expect(fresnel_dielectric_cook_torrance(0.0, s.n) == 1.0, "eq. (19) at grazing != 1", describe);
  v.expect(fresnel_schlick(0.0, R0) == 1.0, "schlick at grazing != 1", describe);
  // n -> 0: a perfect mirror in the limit; ((1 − n)/(1 + n))² >= 1 − 4n at normal incidence, and
  // total reflection (F = 1) wherever n² < sin²θ.
  if (s.n < 1e-8) {
    v.expect(Fc >= 1.0 - 4.0 * s.n - 1e-15, "eq. (19) far from 1 for n -> 0", describe);
    if (s.k == 0.0)
      v.expect(polarised.unpolarised() >= 1.0 - 4.0 * s.n - 1e-15, "conductor far from 1 for n -> 0, k = 0",
               describe);
  }
}

StressResult run_stress(std::uint64_t seed, int scenarios, bool huge) {
  Inputs in(seed);
  StressResult r;
  Scenario s;
  for (int i = 0; i < scenarios; ++i) {
    make_scenario(in, s, huge);
    evaluate(s, r, !huge);
  }
  return r;
}

TEST(Stress, PhysicallyScaledInputsGiveFiniteResults) {
  const auto start = std::chrono::steady_clock::now();
  const StressResult r = run_stress(20240611, 150000, false);
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  std::printf("[ measured ] %lld stress evaluations, %lld non-finite (%.2f s)\n",
              static_cast<long long>(r.tally.evaluations), static_cast<long long>(r.tally.non_finite), seconds);
  std::printf("[ measured ] largest |result| %.3g, largest G/(N·V) %.3g; float storage: max relative rounding %.3g "
              "(2^-24 = %.3g), %lld overflows, %lld violations\n",
              r.max_abs, r.max_attenuation, r.rounding.max_relative, 0x1p-24,
              static_cast<long long>(r.rounding.overflow), static_cast<long long>(r.rounding.violations));
  EXPECT_GE(r.tally.evaluations, 3000000);
  EXPECT_EQ(r.tally.non_finite, 0) << r.tally.first;
  EXPECT_EQ(r.violations.count, 0) << r.violations.report();
  EXPECT_LE(r.rounding.max_relative, 0x1p-24);
  EXPECT_EQ(r.rounding.violations, 0);
  EXPECT_EQ(r.rounding.overflow, 0);
  EXPECT_LT(r.max_abs, static_cast<double>(FLT_MAX));
}

TEST(Stress, HugeInputsSaturateButNeverGiveNaN) {
  const StressResult r = run_stress(777, 40000, true);
  std::printf("[ measured ] %lld stress evaluations with intensities 1e300 and raw m = 1e-150 lobes: %lld non-finite "
              "(%lld NaN; +Inf is saturation)\n",
              static_cast<long long>(r.tally.evaluations), static_cast<long long>(r.tally.non_finite),
              static_cast<long long>(r.tally.nan));
  EXPECT_EQ(r.tally.nan, 0) << r.tally.first_nan;
  EXPECT_EQ(r.violations.count, 0) << r.violations.report();
}

// A hand-built geometry at the edge of the invariants: each field in {−0, 0, denormal, 1, 1 + 1e-15}.
TEST(Stress, HandBuiltEdgeGeometriesStayFinite) {
  static constexpr std::array<double, 5> kValues{-0.0, 0.0, kDenormal, 1.0, 1.0};
  const RGB one(1, 1, 1), colour(0.8, 0.3, 0.1);
  const std::array<BeckmannLobe, 2> lobes = lobes_from_constraint(0.1, 0.1, 0.4, 0.5);
  const auto D = [&](std::size_t) { return [&](double c) { return two_lobe_beckmann(lobes, c); }; };
  const std::array<CosineLobe, 2> cl{CosineLobe{0.2, 20}, CosineLobe{0.8, 0}};
  const auto lobes_for = [&](std::size_t) { return std::span<const CosineLobe>(cl); };
  Tally t;
  int count = 0;
  for (std::size_t i = 0; i < 3125; ++i) {
    ShadingGeometry g;
    std::size_t code = i;
    double* fields[] = {&g.cos_theta, &g.cos_delta, &g.cos_alpha, &g.cos_view, &g.cos_half_view};
    for (double* f : fields) {
      *f = kValues[code % 5];
      code /= 5;
    }
    for (const bool has_half : {false, true}) {
      g.lit = g.cos_theta > 0.0;
      g.has_half_vector = has_half && g.lit && g.cos_half_view > 0.0;
      ++count;
      const LitTerm<RGB> light{colour, one, 1.0, g};
      const std::span<const LitTerm<RGB>> lights(&light, 1);
      const auto describe = [&] {
        return "cos θ=" + fmt(g.cos_theta) + " cos δ=" + fmt(g.cos_delta) + " cos α=" + fmt(g.cos_alpha) +
               " N·V=" + fmt(g.cos_view) + " V·H=" + fmt(g.cos_half_view);
      };
      for (const double n : {0.0, 1.0, 10.0, 1e4}) {
        t.check(phong<RGB>(colour, lights, {0.5, 1.0, n}), "phong", describe);
        t.check(phong_white_highlight<RGB>(colour, lights, one, {0.5, 1.0, n}), "phong_white_highlight", describe);
        t.check(translucent<RGB>(colour, colour, lights, one, g.cos_view, {0.5, 1.0, n, 0.8, 1.0, false}),
                "translucent", describe);
      }
      t.check(metal_microfacet<RGB>(colour, lights, D, 1.0), "metal_microfacet", describe);
      t.check(metal_cosine_power<RGB>(colour, lights, lobes_for, CosinePowerForm::HalfVector), "eq15", describe);
      t.check(metal_cosine_power<RGB>(colour, lights, lobes_for, CosinePowerForm::MirrorDirection), "eq16", describe);
      t.check(geometric_attenuation(g), "geometric_attenuation", describe);
      t.check(attenuation_over_cos_view(g), "attenuation_over_cos_view", describe);
      EXPECT_TRUE(in_unit(geometric_attenuation(g))) << describe();
    }
  }
  std::printf("[ measured ] %lld evaluations on %d hand-built edge geometries, %lld non-finite\n",
              static_cast<long long>(t.evaluations), count, static_cast<long long>(t.non_finite));
  EXPECT_EQ(t.non_finite, 0) << t.first;
}

// Spectral sample: the same models on spectra (80 bands), integrated; equal to the RGB route
// (eq. (1) -> (2), (9) -> (11): the geometry does not depend on λ).
TEST(Stress, SpectralSampleIsFiniteAndMatchesRGB) {
  const SpectralGrid grid;
  Inputs in(99);
  Tally t;
  double max_difference = 0.0;
  const auto describe = [] { return std::string("spectral sample"); };
  const auto rand_spectrum = [&](double scale) {
    Spectrum s(grid.size());
    for (int i = 0; i < grid.size(); ++i) s[i] = scale * in.uniform();
    return s;
  };
  for (int i = 0; i < 4000; ++i) {
    Scenario s;
    make_scenario(in, s, false);
    const double scale = in.pick(std::array<double, 5>{0.0, kDenormal, 1.0, 1e3, 1e6});
    std::array<LitTerm<Spectrum>, 2> spectral;
    std::array<LitTerm<RGB>, 2> rgb;
    for (std::size_t e = 0; e < 2; ++e) {
      const Spectrum I = rand_spectrum(scale), C = rand_spectrum(1.0);
      spectral[e] = {C * I, I, s.lights[e].weight, s.lights[e].geometry};
      rgb[e] = {grid.integrate(spectral[e].object), grid.integrate(I), s.lights[e].weight, s.lights[e].geometry};
    }
    const Spectrum ambient = rand_spectrum(scale), white = grid.constant(1.0);
    const RGB ambient_rgb = grid.integrate(ambient), white_rgb = grid.integrate(white);
    const std::span<const LitTerm<Spectrum>> sl(spectral);
    const std::span<const LitTerm<RGB>> rl(rgb);
    const auto compare = [&](const Spectrum& S, const RGB& c, const char* function) {
      const RGB integrated = grid.integrate(S);
      t.check(integrated, function, describe);
      t.check(c, function, describe);
      const double magnitude = std::max({1.0, integrated.abs().maxCoeff(), c.abs().maxCoeff()});
      max_difference = std::max(max_difference, (integrated - c).abs().maxCoeff() / magnitude);
    };
    compare(phong<Spectrum>(ambient, sl, s.phong), phong<RGB>(ambient_rgb, rl, s.phong), "phong");
    compare(phong_white_highlight<Spectrum>(ambient, sl, white, s.phong),
            phong_white_highlight<RGB>(ambient_rgb, rl, white_rgb, s.phong), "phong_white_highlight");
    compare(translucent<Spectrum>(ambient, ambient, sl, white, s.lights[0].geometry.cos_view, s.translucency),
            translucent<RGB>(ambient_rgb, ambient_rgb, rl, white_rgb, s.lights[0].geometry.cos_view, s.translucency),
            "translucent");
    const auto distribution_for = [&](std::size_t e) {
      return [&lobes = s.lobes[e]](double c) { return two_lobe_beckmann(lobes, c); };
    };
    compare(metal_microfacet<Spectrum>(ambient, sl, distribution_for, kEq11SpecularScale),
            metal_microfacet<RGB>(ambient_rgb, rl, distribution_for, kEq11SpecularScale), "metal_microfacet");
    const auto lobes_for = [&](std::size_t e) { return std::span<const CosineLobe>(s.cosine_lobes[e]); };
    for (const auto form : {CosinePowerForm::HalfVector, CosinePowerForm::MirrorDirection})
      compare(metal_cosine_power<Spectrum>(ambient, sl, lobes_for, form),
              metal_cosine_power<RGB>(ambient_rgb, rl, lobes_for, form), "metal_cosine_power");
  }
  std::printf("[ measured ] %lld spectral evaluations, %lld non-finite; spectral vs RGB route: max relative "
              "difference %.3g\n",
              static_cast<long long>(t.evaluations), static_cast<long long>(t.non_finite), max_difference);
  EXPECT_EQ(t.non_finite, 0) << t.first;
  EXPECT_LT(max_difference, 1e-9);
}

// The analytic limits, each at its exact input.
TEST(Stress, AnalyticLimits) {
  const Eigen::Vector3d N(0, 0, 1);
  const RGB C0(0.7, 0.4, 0.1), white(1, 1, 1), behind(0.2, 0.9, 0.3);
  Inputs in(5);

  // W = 1 at cos δ = 1: exactly white (eq. (3), eq. (4)); far from it (cos δ = 0, n > 0) the diffuse C̄_1.
  for (const Eigen::Vector3d& L : {Eigen::Vector3d(0, 0, 1), Eigen::Vector3d(0.6, 0, 0.8)}) {
    ShadingGeometry g = ShadingGeometry::from_directions(N, L, N);
    g.cos_delta = 1.0;  // the highlight centre itself
    const LitTerm<RGB> light{C0, white, 1.0, g};
    const std::span<const LitTerm<RGB>> lights(&light, 1);
    for (const double n : {0.0, 1.0, 10.0, 1e4}) {
      EXPECT_TRUE((phong_white_highlight<RGB>(C0, lights, white, {0.5, 1.0, n}) == white).all());
      EXPECT_TRUE((translucent<RGB>(behind, C0, lights, white, g.cos_view, {0.5, 1.0, n, 0.8, 1.0, false}) == white).all());
    }
    ShadingGeometry far = g;
    far.cos_delta = 0.0;
    const LitTerm<RGB> far_light{C0, white, 1.0, far};
    const RGB C1 = (0.5 + 0.5 * far.cos_theta) * C0;
    EXPECT_TRUE(phong_white_highlight<RGB>(C0, std::span(&far_light, 1), white, {0.5, 1.0, 10}).isApprox(C1, 1e-15));
    // 0⁰ = 1: exponent 0 gives the full highlight even at cos δ = 0.
    EXPECT_TRUE((phong_white_highlight<RGB>(C0, std::span(&far_light, 1), white, {0.5, 1.0, 0}) == white).all());
    EXPECT_EQ(phong_highlight(far, 0.0), 1.0);
    EXPECT_EQ(phong_highlight(far, 1e4), 0.0);
    EXPECT_EQ(phong_highlight(g, 1e4), 1.0);
  }
  // Behind the surface: nothing, highlight included, whatever the exponent.
  const auto behind_g = ShadingGeometry::from_directions(N, {0, 0.6, -0.8}, N);
  EXPECT_EQ(phong_highlight(behind_g, 0.0), 0.0);
  // Slightly negative N·L from rounding is unlit: N·L = −1e-17.
  const auto rounding = ShadingGeometry::from_directions(N, {1, 0, -1e-17}, N);
  EXPECT_FALSE(rounding.lit);

  // t_p = 0: t = t_h exactly, for every cos β (including 1 and the hair above it).
  for (const double c : {0.0, -0.0, kDenormal, 0.3, 1.0, kHair, -1e-16})
    for (const double t_h : {0.0, 0.2, 0.8, 1.0}) EXPECT_EQ(kay_opacity(c, t_h, 0.0), t_h) << c << " " << t_h;
  // eq. (6) at the silhouette (cos β = 0): t = t_h; facing the viewer (cos β = 1, t_p > 0): t = 0.
  EXPECT_EQ(kay_opacity(0.0, 0.8, 1.0), 0.8);
  EXPECT_EQ(kay_opacity(1.0, 0.8, 1e-300), 0.0);
  EXPECT_EQ(kay_opacity(kHair, 0.8, 2.0), 0.0);

  // Beckmann: D(m, α = 0) = 1/m² (capped at 1e300 below m = 1e-150); D -> 0 as α -> 90° and
  // as m -> 0 away from α = 0.
  for (const double m : {1e-150, 1e-100, 1e-8, 0.1, 0.4, 1.0, 10.0, 1e4, 1e150}) {
    EXPECT_EQ(beckmann(m, 1.0), 1.0 / (m * m)) << m;
    EXPECT_EQ(beckmann(m, kHair), 1.0 / (m * m)) << m;
    for (const double c : {0.0, -0.0, -1e-16, kDenormal, 1e-300}) {
      const double D = beckmann(m, c);
      EXPECT_TRUE(D >= 0.0 && std::isfinite(D)) << m << " " << c;
      if (m < 1e3) {
        EXPECT_EQ(D, 0.0) << m << " " << c;
      }
    }
  }
  for (const double m : {1e-160, 1e-200, kDenormal}) {
    EXPECT_EQ(beckmann(m, 1.0), kBeckmannCap) << m;
    EXPECT_EQ(beckmann(m, 0.999999), 0.0) << m;
  }
  EXPECT_EQ(beckmann(1e-150, 1.0 - 1e-16), 0.0);  // α ≈ 1.5e-8 rad, tan²α/m² = 2e284
  EXPECT_NEAR(beckmann(1e10, 0.5) * 1e20, 16.0, 1e-12);

  // eq. (14): d + D(0) = 1 for the constrained weights, over random (d, m1, m2, share1).
  double max_eq14 = 0.0;
  for (int i = 0; i < 20000; ++i) {
    const double d = in.unit_parameter(), share = in.unit_parameter();
    const auto lobes = lobes_from_constraint(d, in.constraint_roughness(), in.constraint_roughness(), share);
    max_eq14 = std::max(max_eq14, std::abs(highlight_centre_value(d, lobes) - 1.0));
  }
  std::printf("[ measured ] eq. (14): max |d + D(0) - 1| = %.3g over 20000 random constraints\n", max_eq14);
  EXPECT_LE(max_eq14, 4.5e-16);

  // eq. (12) at the highlight centre (α = 0, N·V = N·L = 1): (d + D(0)) C̄_0 = C̄_0.
  {
    const auto lobes = lobes_from_constraint(0.1, 0.1, 0.4, 0.5);
    const auto g = ShadingGeometry::from_directions(N, N, N);
    const LitTerm<RGB> light{C0, white, 1.0, g};
    const auto D = [&](std::size_t) { return [&](double c) { return two_lobe_beckmann(lobes, c); }; };
    EXPECT_TRUE(metal_microfacet<RGB>(0.1 * C0, std::span(&light, 1), D, kEq12SpecularScale).isApprox(C0, 1e-15));
    EXPECT_EQ(geometric_attenuation(g), 1.0);
    EXPECT_EQ(attenuation_over_cos_view(g), 1.0);
  }
  // L = −V: no half vector, no specular; only the ambient remains.
  {
    const auto g = ShadingGeometry::from_directions(N, {0.6, 0, 0.8}, {-0.6, 0, -0.8});
    EXPECT_TRUE(g.lit);
    EXPECT_FALSE(g.has_half_vector);
    const LitTerm<RGB> light{C0, white, 1.0, g};
    const auto D = [](std::size_t) { return [](double c) { return beckmann(1e-8, c); }; };
    const std::array<CosineLobe, 1> cl{CosineLobe{1.0, 0.0}};
    const auto lobes_for = [&](std::size_t) { return std::span<const CosineLobe>(cl); };
    EXPECT_TRUE((metal_microfacet<RGB>(0.1 * C0, std::span(&light, 1), D, 1.0) == 0.1 * C0).all());
    EXPECT_TRUE((metal_cosine_power<RGB>(0.1 * C0, std::span(&light, 1), lobes_for, CosinePowerForm::HalfVector) ==
                 0.1 * C0).all());
    EXPECT_EQ(geometric_attenuation(g), 0.0);
    EXPECT_EQ(attenuation_over_cos_view(g), 0.0);
  }
  // Zero light: the ambient alone.
  {
    const auto g = ShadingGeometry::from_directions(N, {0.6, 0, 0.8}, {-0.6, 0, 0.8});
    const LitTerm<RGB> dark{RGB::Zero(), RGB::Zero(), 1.0, g};
    EXPECT_TRUE((phong<RGB>(C0, std::span(&dark, 1), {0.5, 1.0, 10}) == 0.5 * C0).all());
    const auto D = [](std::size_t) { return [](double c) { return beckmann(1e-8, c); }; };
    EXPECT_TRUE((metal_microfacet<RGB>(C0, std::span(&dark, 1), D, 1.0) == C0).all());
  }

  // Fresnel: normal incidence R0; grazing 1 (except no interface); n = 1, k = 0: 0 everywhere.
  for (const double c : {0.0, -0.0, kDenormal, 0.5, 1.0, kHair}) {
    EXPECT_EQ(fresnel_conductor(c, 1.0, 0.0), 0.0);
    EXPECT_EQ(fresnel_dielectric_cook_torrance(c, 1.0), 0.0);
  }
  for (const double n : {1.0 + 1e-15, 1.0 - 1e-15, 1.5, 0.2, 1e100, 1e-100}) {
    for (const double k : {0.0, kDenormal, 1e-300}) {
      // |c − w|² / |c + w|² against ((n − 1)² + k²) / ((n + 1)² + k²): the same value, rounded in
      // a different order (a few units in the last place: 2 ulp of 0.444 for n = 0.2).
      EXPECT_NEAR(fresnel_conductor(1.0, n, k), normal_incidence_reflectance(n, k), 4e-16) << n << " " << k;
      EXPECT_NEAR(fresnel_conductor(0.0, n, k), 1.0, 1e-15) << n << " " << k;
    }
    const double R0 = std::pow((n - 1) / (n + 1), 2);
    EXPECT_NEAR(fresnel_dielectric_cook_torrance(1.0, n), R0, 1e-15 * std::max(R0, 1e-300)) << n;
  }
  // n -> 1 (k = 0): R -> 0 away from grazing, continuously.
  EXPECT_LT(fresnel_conductor(0.5, 1.0 + 1e-12, 0.0), 1e-23);  // ~10 ((n − 1)/2)²
  EXPECT_LT(fresnel_dielectric_cook_torrance(0.5, 1.0 + 1e-12), 1e-23);
  // k -> 0: the conductor formula tends to the dielectric eq. (19) (the same physics, two codes).
  double max_dielectric = 0.0;
  for (int i = 0; i < 20000; ++i) {
    const double c = in.uniform(), n = in.uniform(1.0001, 5.0);
    const double F19 = fresnel_dielectric_cook_torrance(c, n);
    for (const double k : {0.0, kDenormal, 1e-300, 1e-20})
      max_dielectric = std::max(max_dielectric, std::abs(fresnel_conductor(c, n, k) - F19) / F19);
  }
  std::printf("[ measured ] conductor(k -> 0) vs eq. (19): max relative difference %.3g\n", max_dielectric);
  EXPECT_LT(max_dielectric, 1e-12);
  // R(λ) -> 1 in eq. (19): n = (1 + √R)/(1 − √R) -> the largest finite index, F -> 1.
  EXPECT_EQ(index_from_normal_reflectance(1.0), kMaxIndexFromReflectance);
  EXPECT_EQ(index_from_normal_reflectance(kHair), kMaxIndexFromReflectance);
  EXPECT_EQ(index_from_normal_reflectance(0.0), 1.0);
  EXPECT_EQ(index_from_normal_reflectance(-1e-16), 1.0);
  for (const double R : {1.0 - 1e-16, 1.0 - 1e-12, 1.0 - 1e-6}) {
    const double n = index_from_normal_reflectance(R);
    EXPECT_TRUE(std::isfinite(n));
    EXPECT_NEAR(fresnel_dielectric_cook_torrance(1.0, n), R, 4e-16 + 1e-15 * (1 - R)) << R;
  }
  for (const double c : {0.0, kDenormal, 0.1, 0.5, 1.0, kHair})
    EXPECT_NEAR(fresnel_dielectric_cook_torrance(c, kMaxIndexFromReflectance), 1.0, 1e-15) << c;
  // The eq. (19) model from R0 at normal incidence gives R0 back.
  for (const double n : {0.2, 0.5, 1.5, 3.0})
    for (const double k : {0.0, 0.5, 3.0}) {
      const double R0 = normal_incidence_reflectance(n, k);
      EXPECT_NEAR(fresnel(FresnelModel::CookTorranceFromR, 1.0, n, k), R0, 1e-14) << n << " " << k;
      EXPECT_EQ(fresnel(FresnelModel::Schlick, 1.0, n, k), R0);
      EXPECT_NEAR(fresnel(FresnelModel::ExactConductor, 1.0, n, k), R0, 1e-15);
      for (const auto model : kFresnelModels)
        if (model != FresnelModel::NormalIncidence) {
          EXPECT_NEAR(fresnel(model, 0.0, n, k), 1.0, 1e-15);
        }
    }
  // Huge |n + ik| and η -> 0: perfect mirrors.
  EXPECT_EQ(fresnel_conductor(0.5, 1e101, 0.0), 1.0);
  EXPECT_EQ(fresnel_conductor(0.5, 0.0, 1e300), 1.0);
  EXPECT_EQ(fresnel_conductor(0.5, 1e-101, 1e-101), 1.0);
  EXPECT_EQ(fresnel_conductor(0.5, kDenormal, 0.0), 1.0);
}

// Reproducers of the two degenerate configurations the random runs found.
// 1. Light and viewer grazing in opposite azimuths, L ≈ −V with ‖L + V‖ = 2e-12 (the half
//    vector just exists): exactly V·H = ‖L + V‖/2 = 1e-12 for unit L, V, but V.dot(H) in
//    floating point cancels to the viewer's own elevation, 1e-300, so G/(N·V) becomes 1e300
//    instead of 2/(V·H) = 2e12 and a physically scaled metal overflows to +Inf.
TEST(Stress, OppositeGrazingLightAndViewKeepVdotHConsistent) {
  const Eigen::Vector3d N(0, 0, 1), L(0.6, 0.8, 2e-12), V(-0.6, -0.8, 1e-300);
  const auto g = ShadingGeometry::from_directions(N, L, V);
  ASSERT_TRUE(g.lit);
  ASSERT_TRUE(g.has_half_vector);
  const double half_norm = (L.normalized() + V.normalized()).norm();
  EXPECT_NEAR(g.cos_half_view, 0.5 * half_norm, 1e-3 * half_norm) << "V·H of the half vector";
  EXPECT_LE(attenuation_over_cos_view(g), 4.1e12);
  const auto lobes = lobes_from_constraint(0.1, 1e-4, 0.4, 0.5);  // eq. (14): d + D(0) = 1
  const LitTerm<RGB> light{RGB(1e6, 1e6, 1e6), RGB(1e6, 1e6, 1e6), 1.0, g};
  const auto D = [&](std::size_t) { return [&](double c) { return two_lobe_beckmann(lobes, c); }; };
  EXPECT_TRUE(metal_microfacet<RGB>(RGB::Zero(), std::span(&light, 1), D, 1.0).allFinite());
}

// 2. A raw mirror lobe (w = 1, m = 1e-150: D(0) = kBeckmannCap) at a grazing mirror
//    configuration (N·L = N·V = 1e-9, H = N): D G/(N·V) = 1e300 · 1e9 overflows, and the
//    zero channels of a red object then give Inf · 0 = NaN. Saturation is acceptable, NaN is not.
TEST(Stress, MirrorLobeAtGrazingSaturatesWithoutNaN) {
  const double s = std::sqrt(1.0 - 1e-18);
  const auto g = ShadingGeometry::from_directions({0, 0, 1}, {s, 0, 1e-9}, {-s, 0, 1e-9});
  ASSERT_TRUE(g.has_half_vector);
  const std::array<BeckmannLobe, 1> lobe{BeckmannLobe{1.0, 1e-150}};
  const LitTerm<RGB> light{RGB(1, 0, 0), RGB(1, 1, 1), 1.0, g};
  const auto D = [&](std::size_t) { return [&](double c) { return two_lobe_beckmann(lobe, c); }; };
  const RGB c = metal_microfacet<RGB>(RGB(0.01, 0, 0), std::span(&light, 1), D, kEq11SpecularScale);
  EXPECT_FALSE(c.isNaN().any()) << c.transpose();
  EXPECT_EQ(c[1], 0.0);
}

// Inputs that document NaN handling: NaN cosines count as grazing (0).
TEST(Stress, NaNCosinesCountAsGrazing) {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  EXPECT_EQ(clamp_cosine(nan), 0.0);
  EXPECT_EQ(beckmann(0.1, nan), 0.0);
  EXPECT_EQ(fresnel_conductor(nan, 1.5, 0.0), fresnel_conductor(0.0, 1.5, 0.0));
  EXPECT_EQ(fresnel_dielectric_cook_torrance(nan, 1.5), 1.0);
  EXPECT_EQ(fresnel_schlick(nan, 0.04), 1.0);
  EXPECT_EQ(fresnel_schlick(0.5, nan), fresnel_schlick(0.5, 0.0));
  EXPECT_EQ(index_from_normal_reflectance(nan), 1.0);
  const auto g = ShadingGeometry::from_directions({0, 0, 1}, {nan, 0, 1}, {0, 0, 1});
  EXPECT_FALSE(g.lit);
}

}  // namespace
}  // namespace specshade
