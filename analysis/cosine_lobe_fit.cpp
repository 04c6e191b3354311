#include "analysis/cosine_lobe_fit.hpp"

#include <Eigen/Dense>
#include <algorithm>
#include <array>
#include <cmath>
#include <fmt/format.h>
#include <span>

#include "shading/models/metal_ior.hpp"
#include "spectral/colour/colour_difference.hpp"
#include "spectral/colour/colour_models.hpp"
#include "spectral/colour/colour_space.hpp"
#include "spectral/errors.hpp"
#include "spectral/illuminants.hpp"

namespace specshade {

namespace {

constexpr int kMaxIterations = 200;

const Eigen::Matrix3d& cie_rgb_to_XYZ() {
  static const Eigen::Matrix3d m = rgb_colour_space("cie-rgb").RGB_to_XYZ;
  return m;
}

const Eigen::Vector3d kWhite(1.0, 1.0, 1.0);  // XYZ of C̄ = (1, 1, 1), the display white

Eigen::Vector3d lab_of(const RGB& rgb) { return XYZ_to_Lab(cie_rgb_to_XYZ() * rgb.matrix(), kWhite); }

// f of CIELAB (colour_models.hpp) and its derivative, for the Jacobian.
double lab_f_derivative(double t) {
  if (t > kCIE_epsilon) {
    const double c = std::cbrt(t);
    return 1.0 / (3.0 * c * c);
  }
  return kCIE_kappa / 116.0;
}

// d Lab / ds of Lab(s X0) (X0 the XYZ of C̄_0, white (1, 1, 1)).
Eigen::Vector3d lab_derivative(double s, const Eigen::Vector3d& X0) {
  const double fx = lab_f_derivative(s * X0.x()) * X0.x();
  const double fy = lab_f_derivative(s * X0.y()) * X0.y();
  const double fz = lab_f_derivative(s * X0.z()) * X0.z();
  return {116.0 * fy, 500.0 * (fx - fy), 200.0 * (fy - fz)};
}

// The cosine of eq. (15) (N·H) or eq. (16) (R·V) at a pixel; negative where the lobe is absent
// (light behind the surface, or no half vector for eq. (15)), as in metal_cosine_power.
double lobe_cosine(const ShadingGeometry& g, CosinePowerForm form) {
  if (!g.lit) return -1.0;
  if (form == CosinePowerForm::HalfVector) return g.has_half_vector ? g.cos_alpha : -1.0;
  return g.cos_delta;
}

LitTerm<RGB> main_light(const LobeFitScene& scene, const ShadingGeometry& g) {
  return {scene.object, RGB::Ones(), 1.0, g};
}

struct Evaluation {
  double cost = 0;  // Σ ‖ΔLab‖²
  Eigen::Matrix2d JtJ = Eigen::Matrix2d::Zero();
  Eigen::Vector2d Jtr = Eigen::Vector2d::Zero();
};

// The cost at (a, n) and, with jacobian, the normal equations of Gauss–Newton.
Evaluation evaluate(const LobeFitScene& scene, const std::vector<double>& cosines,
                    const std::vector<Eigen::Vector3d>& target_Lab, double a, double n, bool jacobian) {
  const Eigen::Vector3d X0 = cie_rgb_to_XYZ() * scene.object.matrix();
  Evaluation e;
  for (std::size_t p = 0; p < cosines.size(); ++p) {
    const double c = cosines[p];
    // pow(c, n) = 0 at c = 0 for n > 0; its n-derivative a cⁿ ln c -> 0 there.
    const double power = c > 0.0 ? std::pow(c, n) : (c == 0.0 && n == 0.0 ? 1.0 : 0.0);
    const double s = scene.d + (c >= 0.0 ? a * power : 0.0);
    const Eigen::Vector3d r = XYZ_to_Lab(s * X0, kWhite) - target_Lab[p];
    e.cost += r.squaredNorm();
    if (!jacobian || c < 0.0) continue;
    const Eigen::Vector3d dLab = lab_derivative(s, X0);
    Eigen::Matrix<double, 3, 2> J;
    J.col(0) = dLab * power;                                   // ∂/∂a
    J.col(1) = dLab * (c > 0.0 ? a * power * std::log(c) : 0.0);  // ∂/∂n
    e.JtJ += J.transpose() * J;
    e.Jtr += J.transpose() * r;
  }
  return e;
}

}  // namespace

std::string form_name(CosinePowerForm form) { return form == CosinePowerForm::HalfVector ? "eq15" : "eq16"; }

LobeFitScene lobe_fit_scene(double d, const RGB& object, int samples) {
  if (!(d >= 0.0 && d <= 1.0)) throw InvalidArgument("lobe fit: d = " + fmt::format("{:g}", d) + " must be in [0, 1]");
  if (samples < 2 || samples > 4096)
    throw InvalidArgument("lobe fit: samples = " + std::to_string(samples) + " must be in [2, 4096]");
  if (!object.allFinite()) throw InvalidArgument("lobe fit: the object colour is not finite");
  LobeFitScene scene;
  scene.d = d;
  scene.object = object;
  const Eigen::Vector3d L(1.0, 1.0, 1.2);  // fig. 10's main light (normalised by from_directions)
  const Eigen::Vector3d V(0.0, 0.0, 1.0);
  const double pixel = 2.0 / samples;
  for (int row = 0; row < samples; ++row) {
    const double y = 1.0 - (row + 0.5) * pixel;
    for (int column = 0; column < samples; ++column) {
      const double x = -1.0 + (column + 0.5) * pixel;
      const double rho2 = x * x + y * y;
      if (!(rho2 < 1.0)) continue;
      scene.pixels.push_back(ShadingGeometry::from_directions({x, y, std::sqrt(1.0 - rho2)}, L, V));
    }
  }
  return scene;
}

LobeFitScene lobe_fit_scene(double d, const std::string& metal, const std::string& illuminant_name, int samples) {
  const SpectralGrid grid({380.0, 780.0, 5.0});
  Spectrum I = grid.sample(illuminant(illuminant_name));
  const double Y = grid.luminance(I);
  if (!(Y > 0.0)) throw InvalidArgument("lobe fit: illuminant " + illuminant_name + " has no luminance");
  I /= Y;  // Y = 1, as scenes normalise their lights
  const Spectrum R = grid.sample(normal_incidence_reflectance(metal_ior(metal), grid.wavelengths_nm()));
  LobeFitScene scene = lobe_fit_scene(d, grid.integrate(R * I), samples);
  scene.metal = metal;
  scene.illuminant = illuminant_name;
  return scene;
}

std::string describe(const LobeFitTarget& target) {
  if (const auto* m = std::get_if<MicrofacetTarget>(&target)) {
    std::string s = "eq12 (";
    for (std::size_t j = 0; j < m->lobes.size(); ++j)
      s += (j ? ", " : "") + std::string("w") + std::to_string(j + 1) + " = " + fmt::format("{:.4g}", m->lobes[j].weight) +
           " m" + std::to_string(j + 1) + " = " + fmt::format("{:.4g}", m->lobes[j].m);
    return s + ")";
  }
  const auto& c = std::get<CosinePowerTarget>(target);
  return form_name(c.form) + " (a = " + fmt::format("{:.4g}", c.a) + ", n = " + fmt::format("{:.4g}", c.exponent) + ")";
}

std::vector<RGB> render_lobe_fit_target(const LobeFitScene& scene, const LobeFitTarget& target) {
  std::vector<RGB> colours;
  colours.reserve(scene.pixels.size());
  const RGB ambient = scene.d * scene.object;  // assumptions 1 and 4: d C̄_0
  if (const auto* m = std::get_if<MicrofacetTarget>(&target)) {
    const auto D = [&](double cos_alpha) { return two_lobe_beckmann(m->lobes, cos_alpha); };
    for (const auto& g : scene.pixels) {
      const std::array<LitTerm<RGB>, 1> lights{main_light(scene, g)};
      colours.push_back(metal_microfacet<RGB>(ambient, std::span<const LitTerm<RGB>>(lights),
                                              [&](std::size_t) { return D; }, kEq12SpecularScale));
    }
  } else {
    const auto& c = std::get<CosinePowerTarget>(target);
    if (!std::isfinite(c.a) || !std::isfinite(c.exponent) || c.exponent < 0.0)
      throw InvalidArgument("lobe fit: target a and n must be finite, n >= 0");
    const std::array<CosineLobe, 1> lobes{CosineLobe{c.a, c.exponent}};
    for (const auto& g : scene.pixels) {
      const std::array<LitTerm<RGB>, 1> lights{main_light(scene, g)};
      colours.push_back(metal_cosine_power<RGB>(ambient, std::span<const LitTerm<RGB>>(lights),
                                                [&](std::size_t) { return std::span<const CosineLobe>(lobes); },
                                                c.form));
    }
  }
  return colours;
}

CosineLobeFit fit_cosine_lobe_to(CosinePowerForm form, const LobeFitScene& scene, const std::vector<RGB>& target,
                                 CosineLobe start) {
  if (target.size() != scene.pixels.size())
    throw InvalidArgument("lobe fit: " + std::to_string(target.size()) + " target colours for " +
                          std::to_string(scene.pixels.size()) + " pixels");
  if (scene.pixels.empty()) throw InvalidArgument("lobe fit: no pixels");
  if (!std::isfinite(start.a) || !std::isfinite(start.exponent) || start.exponent < 0.0)
    throw InvalidArgument("lobe fit: the starting point must be finite with n >= 0");
  std::vector<Eigen::Vector3d> target_Lab;
  target_Lab.reserve(target.size());
  for (const RGB& c : target) {
    if (!c.allFinite()) throw InvalidArgument("lobe fit: a target colour is not finite");
    target_Lab.push_back(lab_of(c));
  }
  std::vector<double> cosines;
  cosines.reserve(scene.pixels.size());
  for (const auto& g : scene.pixels) cosines.push_back(lobe_cosine(g, form));

  const double pixels = static_cast<double>(scene.pixels.size());
  CosineLobeFit fit;
  fit.form = form_name(form);
  fit.metal = scene.metal;
  fit.illuminant = scene.illuminant;
  fit.d = scene.d;
  fit.pixels = static_cast<int>(scene.pixels.size());

  // Levenberg–Marquardt: (JᵀJ + λ diag(JᵀJ)) δ = −Jᵀr; λ shrinks after a successful step and
  // grows after a failed one.
  Eigen::Vector2d p(start.a, start.exponent);
  Evaluation current = evaluate(scene, cosines, target_Lab, p(0), p(1), true);
  fit.initial_rms_residual = std::sqrt(current.cost / pixels);
  double lambda = 1e-3;
  for (int iteration = 0; iteration < kMaxIterations && !fit.converged; ++iteration) {
    fit.iterations = iteration + 1;
    if (current.cost == 0.0) {
      fit.converged = true;
      break;
    }
    bool stepped = false;
    while (!stepped && lambda < 1e16) {
      Eigen::Matrix2d A = current.JtJ;
      for (int i = 0; i < 2; ++i) A(i, i) += lambda * std::max(current.JtJ(i, i), 1e-30);
      const Eigen::Vector2d delta = A.ldlt().solve(-current.Jtr);
      if (!delta.allFinite()) {
        lambda *= 10.0;
        continue;
      }
      Eigen::Vector2d trial = p + delta;
      trial(1) = std::max(trial(1), 0.0);  // the exponent stays >= 0
      const Evaluation next = evaluate(scene, cosines, target_Lab, trial(0), trial(1), false);
      if (std::isfinite(next.cost) && next.cost <= current.cost) {
        const double decrease = current.cost - next.cost;
        const Eigen::Vector2d step = trial - p;
        p = trial;
        current = evaluate(scene, cosines, target_Lab, p(0), p(1), true);
        lambda = std::max(lambda / 10.0, 1e-15);
        stepped = true;
        const bool small_step = std::abs(step(0)) <= 1e-12 * (std::abs(p(0)) + 1e-12) &&
                                std::abs(step(1)) <= 1e-12 * (std::abs(p(1)) + 1e-12);
        if (small_step || decrease <= 1e-15 * next.cost) fit.converged = true;
      } else {
        lambda *= 10.0;
      }
    }
    if (!stepped) {  // no descent direction left: at the minimum to rounding
      fit.converged = true;
      break;
    }
  }
  fit.a = p(0);
  fit.exponent = p(1);
  fit.rms_residual = std::sqrt(current.cost / pixels);

  const std::array<CosineLobe, 1> lobes{CosineLobe{fit.a, fit.exponent}};
  const RGB ambient = scene.d * scene.object;
  double sum = 0.0;
  for (std::size_t i = 0; i < scene.pixels.size(); ++i) {
    const std::array<LitTerm<RGB>, 1> lights{main_light(scene, scene.pixels[i])};
    const RGB model = metal_cosine_power<RGB>(ambient, std::span<const LitTerm<RGB>>(lights),
                                              [&](std::size_t) { return std::span<const CosineLobe>(lobes); }, form);
    const double dE = delta_E_CIE2000(lab_of(model), target_Lab[i]);
    sum += dE;
    fit.max_delta_E00 = std::max(fit.max_delta_E00, dE);
  }
  fit.mean_delta_E00 = sum / pixels;
  return fit;
}

CosineLobeFit fit_cosine_lobe(CosinePowerForm form, double d, const LobeFitTarget& target, const std::string& metal,
                              const std::string& illuminant_name, int samples) {
  const LobeFitScene scene = lobe_fit_scene(d, metal, illuminant_name, samples);
  CosineLobeFit fit = fit_cosine_lobe_to(form, scene, render_lobe_fit_target(scene, target));
  fit.target = describe(target);
  return fit;
}

CosineLobeFit fit_cosine_lobe(CosinePowerForm form, double d, const std::vector<BeckmannLobe>& lobes,
                              const std::string& metal, const std::string& illuminant_name, int samples) {
  return fit_cosine_lobe(form, d, LobeFitTarget{MicrofacetTarget{lobes}}, metal, illuminant_name, samples);
}

std::string describe(const CosineLobeFit& fit) {
  std::string s = fit.form + " fit to " + (fit.target.empty() ? std::string("given colours") : fit.target);
  if (!fit.metal.empty()) s += ", " + fit.metal + " under " + fit.illuminant;
  s += " (d = " + fmt::format("{:g}", fit.d) + ", " + std::to_string(fit.pixels) + " pixels): a = " +
       fmt::format("{:.5g}", fit.a) + ", n = " + fmt::format("{:.5g}", fit.exponent) + "; RMS ΔE*ab " +
       fmt::format("{:.3g}", fit.rms_residual) + " (start " + fmt::format("{:.3g}", fit.initial_rms_residual) + "); ΔE00 mean " +
       fmt::format("{:.3g}", fit.mean_delta_E00) + ", max " + fmt::format("{:.3g}", fit.max_delta_E00) + "; " +
       std::to_string(fit.iterations) + " iterations, " + (fit.converged ? "converged" : "not converged");
  return s;
}

}  // namespace specshade
