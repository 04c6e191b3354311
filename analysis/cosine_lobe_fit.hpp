#pragma once
// The cheaper metal forms eq. (15) and eq. (16) fitted numerically to eq. (12) (PAPER.md §4,
// "Cheaper forms", and §5: parameters the paper chose by eye can be fitted).
//
// Scene (fig. 10 of analysis/paper_figures.cpp): a unit sphere seen orthographically from
// V = (0, 0, 1), one light from L = (1, 1, 1.2)/‖(1, 1, 1.2)‖ (the main light, a_e = 1). The
// pixels are the centres of a samples × samples grid over the sphere's bounding square
// [−1, 1]² that fall inside the disc, N = (x, y, √(1 − x² − y²)); unlit pixels are kept (both
// models give d C̄_0 there).
//
// Colours: C̄_0 = ∫ c̄ R(λ) I(λ) dλ in CIE 1931 RGB on SpectralGrid 380–780 nm at 5 nm, with
// I normalised to Y = 1 and R(λ) the metal's normal-incidence reflectance (assumption 3).
// - target eq. (12): C̄ = {d + D(α) G/(N·V)} C̄_0 with D the two-lobe Beckmann of eq. (13);
// - model eq. (15): C̄ = {d + a (N·H)ⁿ} C̄_0, eq. (16): C̄ = {d + a (R·V)ⁿ} C̄_0;
// d is the same in target and model; only (a, n) are fitted.
// Both are rendered with the renderer's own formulas (metal_microfacet, metal_cosine_power).
//
// Fit: Levenberg–Marquardt (Marquardt's diagonal scaling) with an analytic Jacobian,
// minimising Σ_pixels ‖Lab(model) − Lab(target)‖², Lab of C̄ taken as XYZ = M_cie-rgb C̄
// relative to the white XYZ (1, 1, 1) (the display white of the normalised colours),
// starting from (a, n) = (1, 10). The exponent is kept >= 0.
//
// Everything returned is finite; invalid arguments throw InvalidArgument.

#include <string>
#include <variant>
#include <vector>

#include "shading/models/metal.hpp"
#include "shading/models/microfacet.hpp"
#include "spectral/spectral_grid.hpp"

namespace specshade {

struct CosineLobeFit {
  std::string form;  // "eq15" or "eq16"
  double a = 0, exponent = 0;
  // RMS over the covered pixels of the CIELAB difference ΔE*ab (the square root of the
  // minimised sum of squares divided by the pixel count); and the CIEDE2000 left over.
  double rms_residual = 0, max_delta_E00 = 0, mean_delta_E00 = 0;

  // Context, for reports.
  std::string target;                // "eq12" or "eq15 (a = 0.7, n = 25)", ...
  std::string metal, illuminant;     // empty when fitted to given colours
  double d = 0;
  double initial_rms_residual = 0;   // rms_residual at the starting point
  int pixels = 0;                    // covered pixels
  int iterations = 0;                // LM iterations taken
  bool converged = false;            // step or decrease below tolerance (not the iteration cap)
};

// "eq15" / "eq16".
std::string form_name(CosinePowerForm form);

// The pixels of the fit and the metal's colour.
struct LobeFitScene {
  double d = 0;                             // ambient coefficient of eq. (12), eq. (15), eq. (16)
  RGB object = RGB::Zero();                 // C̄_0
  std::vector<ShadingGeometry> pixels;      // covered pixels, row by row from the top
  std::string metal, illuminant;
};

// samples in [2, 4096]; d in [0, 1]; unknown metal or illuminant names throw.
LobeFitScene lobe_fit_scene(double d, const std::string& metal, const std::string& illuminant, int samples = 64);
// Any C̄_0 (finite) on the same pixels.
LobeFitScene lobe_fit_scene(double d, const RGB& object, int samples = 64);

// What the fit is fitted to: eq. (12) with Beckmann lobes, or eq. (15), eq. (16) itself (to check
// that known parameters are recovered).
struct MicrofacetTarget {
  std::vector<BeckmannLobe> lobes;
};
struct CosinePowerTarget {
  CosinePowerForm form = CosinePowerForm::HalfVector;
  double a = 1, exponent = 10;
};
using LobeFitTarget = std::variant<MicrofacetTarget, CosinePowerTarget>;

std::string describe(const LobeFitTarget& target);

// The target's colour C̄ at every pixel of scene.
std::vector<RGB> render_lobe_fit_target(const LobeFitScene& scene, const LobeFitTarget& target);

// Fits eq. (15) (HalfVector) or eq. (16) (MirrorDirection) to colours given at scene's pixels
// (target.size() == scene.pixels.size(), finite).
CosineLobeFit fit_cosine_lobe_to(CosinePowerForm form, const LobeFitScene& scene, const std::vector<RGB>& target,
                                 CosineLobe start = {1.0, 10.0});

// The fit of eq. (15), eq. (16) to eq. (12) with lobes (e.g. lobes_from_constraint(0.1, 0.1, 0.4,
// 0.5) of figs. 10/11) for metal under illuminant.
CosineLobeFit fit_cosine_lobe(CosinePowerForm form, double d, const std::vector<BeckmannLobe>& lobes,
                              const std::string& metal, const std::string& illuminant, int samples = 64);
// The same with any target (eq. (12) or eq. (15), eq. (16)).
CosineLobeFit fit_cosine_lobe(CosinePowerForm form, double d, const LobeFitTarget& target, const std::string& metal,
                              const std::string& illuminant, int samples = 64);

// "eq15 fit to eq12, Au under E (d = 0.1, 3208 pixels): a = 0.93, n = 31.2; RMS ΔE*ab 1.2
// (start 5.3); ΔE00 mean 0.41, max 3.1; 9 iterations, converged".
std::string describe(const CosineLobeFit& fit);

}  // namespace specshade
