// `specshade atlas --out OUT_DIR [--json METRICS.json]`: the validation atlas of the paper's
// approximations — metal Fresnel terms against the exact conductor term by incidence angle,
// the white-light error of the ColorChecker, and eq. (15), eq. (16) fitted to eq. (12).
#include <fmt/format.h>
#include <unistd.h>

#include <chrono>
#include <filesystem>
#include <map>
#include <memory>
#include <nlohmann/json.hpp>

#include "image/atomic_write.hpp"
#include "cli/commands.hpp"
#include "cli/output_paths.hpp"
#include "analysis/atlas.hpp"
#include "analysis/cosine_lobe_fit.hpp"
#include "analysis/upsampling_cost.hpp"
#include "report/html_report.hpp"
#include "spectral/illuminants.hpp"
#include "spectral/quality/colour_fidelity_index.hpp"
#include "spectral/quality/colour_rendering_index.hpp"
#include "shading/models/microfacet.hpp"
#include "report/svg_plot.hpp"
#include "spectral/errors.hpp"

namespace specshade::cli {

namespace {

struct AtlasOptions {
  std::string out = "atlas";
  std::string json;
  double step_deg = 1.0;
};

// Progress lines on stderr, only when it is a terminal.
class Progress {
 public:
  Progress(std::ostream& err, int steps) : err_(err), steps_(steps), terminal_(::isatty(STDERR_FILENO) == 1) {}
  void step(const std::string& what) {
    ++done_;
    if (terminal_) err_ << fmt::format("\r[{}/{}] {:<60}", done_, steps_, what) << std::flush;
  }
  void finish() {
    if (terminal_) err_ << "\r" << std::string(72, ' ') << "\r";
  }

 private:
  std::ostream& err_;
  int steps_, done_ = 0;
  bool terminal_;
};

std::string n3(double v) { return fmt::format("{:.3g}", v); }

}  // namespace

Command add_atlas_command(CLI::App& app) {
  auto o = std::make_shared<AtlasOptions>();
  auto* sub = app.add_subcommand("atlas", "The validation atlas: every metal x illuminant x Fresnel approximation, "
                                          "the ColorChecker white-light error, fitted eq. (15), eq. (16)");
  sub->add_option("--out", o->out, "Output directory (created if missing)")->capture_default_str();
  sub->add_option("--json", o->json, "Also write the metrics as JSON");
  sub->add_option("--step", o->step_deg, "Angle step in degrees")->check(CLI::Range(0.1, 30.0))->capture_default_str();
  return {sub, [o](std::ostream& out, std::ostream& err) {
            const auto start = std::chrono::steady_clock::now();
            check_output_directory("--out", o->out);
            if (!o->json.empty()) check_output_file("--json", o->json);
            create_output_directory(o->out, "output");
            const auto metals = default_atlas_metals();
            const auto illuminants = default_atlas_illuminants();
            Progress progress(err, 5);

            progress.step("metal Fresnel terms by incidence angle");
            const auto curves = metal_fresnel_atlas(metals, illuminants, o->step_deg);
            progress.step("ColorChecker white-light error");
            const auto white_light = colorchecker_white_light_errors(illuminants);
            const auto summaries = summarise(white_light);
            progress.step("fitting eq. (15) and (16) to eq. (12)");
            const auto lobes = lobes_from_constraint(0.1, 0.1, 0.4, 0.5);
            const std::vector<BeckmannLobe> lobe_list(lobes.begin(), lobes.end());
            const std::vector<CosineLobeFit> fits{fit_cosine_lobe(CosinePowerForm::HalfVector, 0.1, lobe_list, "Au", "E"),
                                                  fit_cosine_lobe(CosinePowerForm::MirrorDirection, 0.1, lobe_list, "Au", "E")};
            progress.step("upsampled RGB against measured spectra under other lights");
            const auto upsampling = upsampling_cost();
            progress.step("writing the report");

            HtmlReport report("specshade atlas: the paper's approximations, measured");
            report.add_paragraph("ΔE00 against the exact spectral result (CIE 1931 2°, integration on 360–780 nm at 5 nm; "
                                 "CIELAB relative to the perfect reflector under each light).");
            report.add_heading("Metals: Fresnel approximations against the exact conductor term");
            report.add_paragraph("F(λ, θ) ≈ F(λ, 0) is the paper's assumption 3; eq19 is eq. (19) with n from R(λ); "
                                 "schlick is Schlick's form per wavelength, schlick-rgb the same on the RGB colours. "
                                 "θ is the angle of V·H in eq. (10). Curves under D65:");
            std::map<std::string, std::vector<SvgSeries>> by_metal;
            for (const auto& c : curves)
              if (c.illuminant == "D65") by_metal[c.metal].push_back({c.approximation, "", c.angle_deg, c.delta_E00});
            report.add_html("<div style=\"display:flex;flex-wrap:wrap;gap:8px\">");
            for (const auto& metal : metals) {
              SvgAxes axes;
              axes.title = metal + " under D65";
              axes.x_label = "incidence angle θ (degrees)";
              axes.y_label = "ΔE00 vs exact";
              axes.width = 420;
              axes.height = 280;
              report.add_svg(svg_line_plot(by_metal[metal], axes));
            }
            report.add_html("</div>");
            std::vector<std::vector<std::string>> rows;
            const auto approximations = fresnel_atlas_approximations();
            std::map<std::tuple<std::string, std::string>, std::vector<std::string>> table;
            for (const auto& c : curves) {
              auto& r = table[{c.metal, c.illuminant}];
              if (r.empty()) r = {c.metal, c.illuminant};
              r.push_back(n3(c.delta_E00_at_80deg) + " / " + n3(c.max_delta_E00));
            }
            for (const auto& metal : metals)
              for (const auto& illuminant : illuminants) rows.push_back(table[{metal, illuminant}]);
            std::vector<std::string> header{"metal", "illuminant"};
            for (const auto& a : approximations) header.push_back(a + ": ΔE00 at 80° / max");
            report.add_table(header, rows);

            report.add_heading("ColorChecker: the white-light assumption");
            report.add_paragraph("The object's colour C_0 taken under white light E while the real light is another: "
                                 "unadapted (what the RGB shortcut shows against the truth) and adapted with CAT02 from "
                                 "the light's white to E (what remains after white balancing).");
            report.add_paragraph("The adapted error is what a colour rendering index measures against the light's own "
                                 "reference illuminant: CIE 13.3 Ra (8 samples, U*V*W*) and CIE 224 Rf (99 samples, "
                                 "CAM02-UCS) of each light beside it.");
            std::vector<std::vector<std::string>> summary_rows;
            std::map<std::string, std::pair<double, double>> rendering;  // illuminant: Ra, Rf
            for (const auto& s : summaries) {
              const SpectralDistribution light = illuminant(s.illuminant);
              rendering[s.illuminant] = {colour_rendering_index(light).Ra, colour_fidelity_index(light).R_f};
              summary_rows.push_back({s.illuminant, n3(s.mean_unadapted), n3(s.max_unadapted), n3(s.mean_adapted),
                                      n3(s.max_adapted), fmt::format("{:.1f}", rendering[s.illuminant].first),
                                      fmt::format("{:.1f}", rendering[s.illuminant].second)});
            }
            report.add_table({"illuminant", "mean unadapted", "max unadapted", "mean adapted", "max adapted", "Ra (CIE 13.3)",
                              "Rf (CIE 224)"},
                             summary_rows);
            std::map<std::string, SvgSeries> per_light;
            for (const auto& e : white_light) {
              auto& s = per_light[e.illuminant];
              s.name = e.illuminant;
              s.x.push_back(static_cast<double>(s.x.size() + 1));
              s.y.push_back(e.delta_E00_adapted);
            }
            std::vector<SvgSeries> series;
            for (auto& [name, s] : per_light) series.push_back(s);
            SvgAxes axes;
            axes.title = "adapted white-light error by ColorChecker patch (1 = dark skin … 24 = black)";
            axes.x_label = "patch";
            axes.y_label = "ΔE00 (CAT02)";
            report.add_svg(svg_line_plot(series, axes));
            std::vector<std::vector<std::string>> patch_rows;
            for (const auto& e : white_light)
              if (e.illuminant == "A" || e.illuminant == "F11")
                patch_rows.push_back({e.patch, e.illuminant, n3(e.delta_E00_unadapted), n3(e.delta_E00_adapted)});
            report.add_table({"patch", "illuminant", "unadapted", "adapted"}, patch_rows);

            report.add_heading("RGB assets under other lights: what spectral upsampling costs");
            report.add_paragraph(
                "Each measured reflectance reduced to its linear sRGB under D65 (what a texture holds), upsampled back "
                "to a spectrum (Jakob & Hanika 2019, Mallett & Yuksel 2019, Smits 1999), and compared with the measured "
                "spectrum under each light: ΔE00, CIE 1931 2°, 360–830 nm at 1 nm. Colours outside the sRGB cube are "
                "clipped first (the 'clipped' column), so D65 is the round-trip floor.");
            {
              std::map<std::string, SvgSeries> mean_by_method;
              const auto lights = upsampling_cost_illuminant_names();
              std::vector<std::vector<std::string>> cost_rows;
              for (const auto& r : upsampling)
                if (r.set == "colorchecker") {
                  auto& method_series = mean_by_method[r.method];
                  method_series.name = r.method;
                  method_series.x.push_back(static_cast<double>(method_series.x.size()));
                  method_series.y.push_back(r.dE00_mean);
                }
              for (const auto& r : upsampling)
                cost_rows.push_back({r.set, r.method, r.illuminant, std::to_string(r.clipped) + " / " + std::to_string(r.samples),
                                     n3(r.dE00_mean), n3(r.dE00_p95), n3(r.dE00_max)});
              std::vector<SvgSeries> cost_series;
              for (auto& [name, s] : mean_by_method) cost_series.push_back(s);
              SvgAxes cost_axes;
              std::string order;
              for (std::size_t i = 0; i < lights.size(); ++i) order += (i ? ", " : "") + std::to_string(i) + " " + lights[i];
              cost_axes.title = "ColorChecker: mean ΔE00 of the upsampled sRGB by light";
              cost_axes.x_label = "light (" + order + ")";
              cost_axes.y_label = "mean ΔE00";
              cost_axes.width = 900;
              report.add_svg(svg_line_plot(cost_series, cost_axes));
              report.add_table({"set", "method", "light", "clipped / samples", "ΔE00 mean", "p95", "max"}, cost_rows);
            }

            report.add_heading("Eq. (15) and (16) fitted to eq. (12)");
            report.add_paragraph("Levenberg–Marquardt in CIELAB over a gold sphere lit by the main light of fig. 10, "
                                 "target eq. (12) with m1 = 0.1, m2 = 0.4, d = 0.1 and eq. (14) weights.");
            std::vector<std::vector<std::string>> fit_rows;
            for (const auto& f : fits)
              fit_rows.push_back({f.form, n3(f.a), n3(f.exponent), n3(f.initial_rms_residual), n3(f.rms_residual),
                                  n3(f.mean_delta_E00), n3(f.max_delta_E00)});
            report.add_table({"form", "a", "exponent", "rms ΔE*ab at (1, 10)", "rms ΔE*ab fitted", "mean ΔE00", "max ΔE00"}, fit_rows);
            report.write((std::filesystem::path(o->out) / "index.html").string());
            write_file_atomically((std::filesystem::path(o->out) / "fresnel_curves.csv").string(), to_csv(curves));
            write_file_atomically((std::filesystem::path(o->out) / "white_light.csv").string(), to_csv(white_light));
            write_file_atomically((std::filesystem::path(o->out) / "upsampling_cost.csv").string(), to_csv(upsampling));

            if (!o->json.empty()) {
              nlohmann::json j;
              for (const auto& c : curves)
                j["fresnel"][c.metal][c.illuminant][c.approximation] = {{"dE00_at_80deg", c.delta_E00_at_80deg},
                                                                        {"max", c.max_delta_E00}};
              for (const auto& s : summaries)
                j["white_light"][s.illuminant] = {{"mean_unadapted", s.mean_unadapted}, {"max_unadapted", s.max_unadapted},
                                                  {"mean_adapted", s.mean_adapted}, {"max_adapted", s.max_adapted},
                                                  {"CRI_Ra", rendering[s.illuminant].first},
                                                  {"CFI_Rf", rendering[s.illuminant].second}};
              j["upsampling_cost"] = nlohmann::json::array();
              for (const auto& r : upsampling)
                j["upsampling_cost"].push_back({{"set", r.set},
                                                {"method", r.method},
                                                {"illuminant", r.illuminant},
                                                {"samples", r.samples},
                                                {"clipped", r.clipped},
                                                {"dE00_mean", r.dE00_mean},
                                                {"dE00_p95", r.dE00_p95},
                                                {"dE00_max", r.dE00_max}});
              for (const auto& f : fits)
                j["cosine_fit"][f.form] = {{"a", f.a}, {"exponent", f.exponent}, {"rms_residual", f.rms_residual},
                                           {"mean_dE00", f.mean_delta_E00}, {"max_dE00", f.max_delta_E00}};
              write_file_atomically(o->json, j.dump(2) + "\n");
            }
            progress.finish();
            out << (std::filesystem::path(o->out) / "index.html").string() << "\n";
            const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
            err << fmt::format("specshade atlas: {} Fresnel curves, {} ColorChecker errors, 2 fits in {:.2f} s\n",
                               curves.size(), white_light.size(), seconds);
          }};
}

}  // namespace specshade::cli
