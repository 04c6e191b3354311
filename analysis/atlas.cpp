#include "analysis/atlas.hpp"

#include <Eigen/Core>
#include <algorithm>
#include <cmath>
#include <fmt/format.h>
#include <numbers>
#include <sstream>

#include "shading/models/fresnel.hpp"
#include "shading/models/metal_ior.hpp"
#include "spectral/colour/chromatic_adaptation.hpp"
#include "spectral/cmfs.hpp"
#include "spectral/colour/colour_difference.hpp"
#include "spectral/colour/colour_models.hpp"
#include "spectral/colour/colour_space.hpp"
#include "spectral/datasets.hpp"
#include "spectral/errors.hpp"
#include "spectral/illuminants.hpp"
#include "spectral/sample_colours.hpp"
#include "spectral/tristimulus.hpp"

namespace specshade {

namespace {

constexpr SpectralShape kMetalAtlasShape{360.0, 780.0, 5.0};
constexpr SpectralShape kColorCheckerShape{380.0, 780.0, 5.0};
constexpr double kMaxAngleDeg = 89.0;
constexpr double kReportAngleDeg = 80.0;

// The weights of one illuminant, computed once for every metal.
struct IlluminantWeights {
  std::string name;
  Eigen::Matrix<double, 3, Eigen::Dynamic> XYZ;      // x̄ȳz̄, perfect reflector Y = 100
  Eigen::Matrix<double, 3, Eigen::Dynamic> CIE_RGB;  // r̄ḡb̄, perfect reflector l · RGB = 100
  Eigen::Vector3d white_XYZ;                         // the perfect reflector
  Eigen::Vector3d light_RGB;                         // C_s = ∫ r̄ I dλ on that scale
};

IlluminantWeights illuminant_weights(const std::string& name) {
  const SpectralDistribution I = illuminant(name);
  IlluminantWeights w;
  w.name = name;
  w.XYZ = tristimulus_weights(Observer::CIE1931_2deg, &I, TristimulusMethod::Integration, kMetalAtlasShape).matrix;
  // CIE1931_RGB_luminance() is the middle row of the cie-rgb matrix, so M C_s has Y = 100 too.
  w.CIE_RGB = tristimulus_weights(cmfs_CIE1931_RGB(), CIE1931_RGB_luminance(), &I, TristimulusMethod::Integration,
                                  kMetalAtlasShape)
                  .matrix;
  w.white_XYZ = w.XYZ.rowwise().sum();
  w.light_RGB = w.CIE_RGB.rowwise().sum();
  return w;
}

// Angles of the curve: 0, step, ... <= 89° (to 1e-9° so that 89 itself is reached).
std::vector<double> angle_grid(double step_deg) {
  if (!std::isfinite(step_deg) || !(step_deg > 0.0) || step_deg > kMaxAngleDeg)
    throw InvalidArgument("atlas angle step " + fmt::format("{:g}", step_deg) + "° must be in (0, 89]");
  std::vector<double> angles;
  for (int i = 0;; ++i) {
    const double a = static_cast<double>(i) * step_deg;
    if (a > kMaxAngleDeg + 1e-9) break;
    angles.push_back(std::min(a, kMaxAngleDeg));
  }
  return angles;
}

double delta_E00(const Eigen::Vector3d& XYZ_1, const Eigen::Vector3d& XYZ_2, const Eigen::Vector3d& white) {
  return delta_E_CIE2000(XYZ_to_Lab(XYZ_1, white), XYZ_to_Lab(XYZ_2, white));
}

}  // namespace

std::vector<std::string> fresnel_atlas_approximations() { return {"normal-incidence", "eq19", "schlick", "schlick-rgb"}; }

std::vector<std::string> default_atlas_metals() {
  return {"Au", "Cu", "Ag", "Al", "Pt", "Cr", "Ni", "Ti", "Fe", "W", "mcpeak2015/Cu"};
}

std::vector<std::string> default_atlas_illuminants() { return {"E", "D65", "D50", "A", "F2", "F11", "LED-B3"}; }

std::vector<FresnelAngleCurve> metal_fresnel_atlas(const std::vector<std::string>& metals,
                                                   const std::vector<std::string>& illuminants, double step_deg) {
  const std::vector<double> grid = angle_grid(step_deg);
  // Column j < grid.size() is grid[j]; the last column is 80°, for delta_E00_at_80deg.
  std::vector<double> angles = grid;
  angles.push_back(kReportAngleDeg);
  const auto angle_count = static_cast<Eigen::Index>(angles.size());

  std::vector<IlluminantWeights> lights;
  lights.reserve(illuminants.size());
  for (const auto& name : illuminants) lights.push_back(illuminant_weights(name));
  const Eigen::Matrix3d cie_rgb_to_XYZ = rgb_colour_space("cie-rgb").RGB_to_XYZ;
  const std::vector<double> wavelengths = kMetalAtlasShape.wavelengths_nm();
  const auto bands = static_cast<Eigen::Index>(wavelengths.size());

  std::vector<FresnelAngleCurve> curves;
  curves.reserve(metals.size() * illuminants.size() * 4);
  for (const auto& metal : metals) {
    const MultiSpectralDistributions nk = metal_ior(metal);
    const std::vector<double> n_samples = nk.channel("n").sample(wavelengths);
    const std::vector<double> k_samples = nk.channel("k").sample(wavelengths);
    const Eigen::VectorXd n = Eigen::Map<const Eigen::VectorXd>(n_samples.data(), bands);
    const Eigen::VectorXd k = Eigen::Map<const Eigen::VectorXd>(k_samples.data(), bands);
    Eigen::VectorXd R(bands);
    for (Eigen::Index b = 0; b < bands; ++b) R(b) = normal_incidence_reflectance(n(b), k(b));
    // F(λ, θ) of the angle-dependent spectral forms, one column per angle, once per metal.
    Eigen::MatrixXd exact(bands, angle_count), eq19(bands, angle_count), schlick(bands, angle_count);
    std::vector<double> cos_theta(angles.size());
    for (Eigen::Index a = 0; a < angle_count; ++a) {
      const double c = std::cos(angles[static_cast<std::size_t>(a)] * std::numbers::pi / 180.0);
      cos_theta[static_cast<std::size_t>(a)] = c;
      exact.col(a) = fresnel(FresnelModel::ExactConductor, c, R, n, k);
      eq19.col(a) = fresnel(FresnelModel::CookTorranceFromR, c, R, n, k);
      schlick.col(a) = fresnel(FresnelModel::Schlick, c, R, n, k);
    }
    for (const auto& light : lights) {
      const Eigen::Matrix3Xd exact_XYZ = light.XYZ * exact;
      const Eigen::Matrix3Xd eq19_XYZ = light.XYZ * eq19;
      const Eigen::Matrix3Xd schlick_XYZ = light.XYZ * schlick;
      const Eigen::Vector3d normal_XYZ = light.XYZ * R;  // assumption 3: the same at every θ
      const Eigen::Vector3d C0 = light.CIE_RGB * R;       // ∫ r̄ R I dλ
      const Eigen::Vector3d Cs = light.light_RGB;         // ∫ r̄ I dλ
      const Eigen::Vector3d& white = light.white_XYZ;

      for (const auto& approximation : fresnel_atlas_approximations()) {
        FresnelAngleCurve curve{metal, light.name, approximation, grid, {}, 0.0, 0.0};
        curve.delta_E00.reserve(grid.size());
        for (Eigen::Index a = 0; a < angle_count; ++a) {
          Eigen::Vector3d approx;
          if (approximation == "normal-incidence")
            approx = normal_XYZ;
          else if (approximation == "eq19")
            approx = eq19_XYZ.col(a);
          else if (approximation == "schlick")
            approx = schlick_XYZ.col(a);
          else  // schlick-rgb: C_0 + (C_s − C_0)(1 − cos θ)⁵ in CIE RGB, then the cie-rgb matrix
            approx = cie_rgb_to_XYZ * fresnel_schlick_colour(cos_theta[static_cast<std::size_t>(a)], C0, Cs);
          const double dE = delta_E00(exact_XYZ.col(a), approx, white);
          if (a + 1 == angle_count) {
            curve.delta_E00_at_80deg = dE;
          } else {
            curve.delta_E00.push_back(dE);
            curve.max_delta_E00 = std::max(curve.max_delta_E00, dE);
          }
        }
        curves.push_back(std::move(curve));
      }
    }
  }
  return curves;
}

std::string describe(const FresnelAngleCurve& curve) {
  std::size_t worst = 0;
  for (std::size_t i = 1; i < curve.delta_E00.size(); ++i)
    if (curve.delta_E00[i] > curve.delta_E00[worst]) worst = i;
  std::string s = curve.metal + " under " + curve.illuminant + ", " + curve.approximation + ": max ΔE00 = " +
                  fmt::format("{:.3g}", curve.max_delta_E00);
  if (!curve.angle_deg.empty()) s += " at " + fmt::format("{:g}", curve.angle_deg[worst]) + "°";
  s += ", ΔE00 at 80° = " + fmt::format("{:.3g}", curve.delta_E00_at_80deg) + " (" +
       std::to_string(curve.angle_deg.size()) + " angles)";
  return s;
}

std::string to_csv(const std::vector<FresnelAngleCurve>& curves) {
  std::ostringstream out;
  out << "metal,illuminant,approximation,angle_deg,delta_E00\n";
  out.precision(10);
  for (const auto& c : curves)
    for (std::size_t i = 0; i < c.angle_deg.size() && i < c.delta_E00.size(); ++i)
      out << c.metal << ',' << c.illuminant << ',' << c.approximation << ',' << c.angle_deg[i] << ','
          << c.delta_E00[i] << '\n';
  return out.str();
}

// ---- 2. ColorChecker white-light error --------------------------------------------------

std::vector<WhiteLightError> colorchecker_white_light_errors(const std::vector<std::string>& illuminants) {
  const auto& chart = dataset("reflectances/colorchecker_babelcolor_avg.csv").distributions;
  const auto weights_of = [](const SpectralDistribution& I) {
    return tristimulus_weights(Observer::CIE1931_2deg, &I, TristimulusMethod::Integration, kColorCheckerShape);
  };
  const SpectralDistribution E = illuminant("E");
  const TristimulusWeights weights_E = weights_of(E);
  const Eigen::Matrix3Xd XYZ_E = msds_to_XYZ(chart, weights_E);  // what the white-light renderer shows
  const Eigen::Vector3d white_E = weights_E.matrix.rowwise().sum();
  const auto patches = static_cast<Eigen::Index>(chart.channel_count());
  std::vector<Eigen::Vector3d> Lab_E(chart.channel_count());
  for (Eigen::Index p = 0; p < patches; ++p) Lab_E[static_cast<std::size_t>(p)] = XYZ_to_Lab(XYZ_E.col(p), white_E);

  std::vector<WhiteLightError> errors;
  errors.reserve(illuminants.size() * chart.channel_count());
  for (const auto& name : illuminants) {
    const TristimulusWeights weights_I = weights_of(illuminant(name));
    const Eigen::Matrix3Xd XYZ_I = msds_to_XYZ(chart, weights_I);  // the truth under I
    const Eigen::Vector3d white_I = weights_I.matrix.rowwise().sum();
    const Eigen::Matrix3d cat02 = chromatic_adaptation_matrix(white_I, white_E, ChromaticAdaptation::CAT02);
    for (Eigen::Index p = 0; p < patches; ++p) {
      const auto i = static_cast<std::size_t>(p);
      const Eigen::Vector3d XYZ = XYZ_I.col(p);
      errors.push_back({chart.labels()[i], name, delta_E_CIE2000(XYZ_to_Lab(XYZ, white_E), Lab_E[i]),
                        delta_E_CIE2000(XYZ_to_Lab(cat02 * XYZ, white_E), Lab_E[i])});
    }
  }
  return errors;
}

std::string describe(const WhiteLightError& error) {
  return error.patch + " under " + error.illuminant + ": ΔE00 = " + fmt::format("{:.3g}", error.delta_E00_unadapted) +
         " unadapted, " + fmt::format("{:.3g}", error.delta_E00_adapted) + " adapted (CAT02)";
}

std::vector<WhiteLightSummary> summarise(const std::vector<WhiteLightError>& errors) {
  std::vector<WhiteLightSummary> summaries;
  for (const auto& e : errors) {
    auto it = std::find_if(summaries.begin(), summaries.end(),
                           [&](const WhiteLightSummary& s) { return s.illuminant == e.illuminant; });
    if (it == summaries.end()) it = summaries.insert(summaries.end(), WhiteLightSummary{e.illuminant, 0, 0, 0, 0, 0});
    ++it->patches;
    it->mean_unadapted += e.delta_E00_unadapted;
    it->mean_adapted += e.delta_E00_adapted;
    it->max_unadapted = std::max(it->max_unadapted, e.delta_E00_unadapted);
    it->max_adapted = std::max(it->max_adapted, e.delta_E00_adapted);
  }
  for (auto& s : summaries) {
    s.mean_unadapted /= s.patches;
    s.mean_adapted /= s.patches;
  }
  return summaries;
}

std::string describe(const WhiteLightSummary& s) {
  return "ColorChecker under " + s.illuminant + " (" + std::to_string(s.patches) +
         " patches), white-light assumption: ΔE00 mean " + fmt::format("{:.3g}", s.mean_unadapted) + ", max " +
         fmt::format("{:.3g}", s.max_unadapted) + " unadapted; mean " + fmt::format("{:.3g}", s.mean_adapted) + ", max " +
         fmt::format("{:.3g}", s.max_adapted) + " adapted (CAT02)";
}

std::string to_csv(const std::vector<WhiteLightError>& errors) {
  std::ostringstream out;
  out << "patch,illuminant,delta_E00_unadapted,delta_E00_adapted\n";
  out.precision(10);
  for (const auto& e : errors)
    out << e.patch << ',' << e.illuminant << ',' << e.delta_E00_unadapted << ',' << e.delta_E00_adapted << '\n';
  return out.str();
}

}  // namespace specshade
