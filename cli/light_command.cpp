// `specshade light FILE|NAME...`: photometry, chromaticity, CCT/Duv and colour rendering of
// light sources (spectral power distributions).
#include <fmt/format.h>

#include <cmath>
#include <filesystem>
#include <memory>
#include <nlohmann/json.hpp>

#include "cli/commands.hpp"
#include "cli/csv_output.hpp"
#include "cli/output_paths.hpp"
#include "cli/spectral_inputs.hpp"
#include "report/chromaticity_diagram.hpp"
#include "report/html_report.hpp"
#include "report/spectra_plot.hpp"
#include "spectral/cmfs.hpp"
#include "spectral/colour/colour_models.hpp"
#include "spectral/errors.hpp"
#include "spectral/illuminants.hpp"
#include "spectral/quality/colour_fidelity_index.hpp"
#include "spectral/quality/colour_rendering_index.hpp"

namespace specshade::cli {

namespace {

// K_m: the maximum luminous efficacy of photopic vision, 683.002 lm/W at 555 nm (CIE 015:2018,
// photometric quantities; 683 lm/W at 540 THz defines the candela).
constexpr double kMaximumLuminousEfficacy_lm_per_W = 683.002;

struct LightOptions {
  std::string units = "radiance";
  std::string format = "csv";
  std::string output;
  std::string report;
  std::vector<std::string> sources;
};

struct LightSource {
  std::string name;
  SpectralDistribution spd;
  bool relative;  // a named illuminant (relative SPD): XYZ scaled to Y = 100
};

struct LightMetrics {
  std::string sample;
  Eigen::Vector3d XYZ;
  double XYZ_interval_nm;
  Eigen::Vector2d xy, uv_prime;
  ColourRenderingIndex cri;
  ColourFidelityIndex cfi;
};

// The sources: files (every column a source), '-' or illuminant names.
std::vector<LightSource> light_sources(const LightOptions& o, InputDiagnostics& diagnostics) {
  std::vector<LightSource> sources;
  for (const auto& source : o.sources) {
    if (source != "-" && !std::filesystem::exists(source)) {
      sources.push_back({source, illuminant(source), true});
      continue;
    }
    SampleReading reading;
    reading.reflectances = false;
    const auto table = load_samples({source}, reading, diagnostics);
    for (std::size_t i = 0; i < table.channel_count(); ++i)
      sources.push_back({o.sources.size() > 1 ? source + ":" + table.labels()[i] : table.labels()[i], table.channel(i),
                         o.units == "relative"});
  }
  return sources;
}

// XYZ by summation, times K_m (or scaled to Y = 100 for a relative SPD): at the data's own
// wavelengths when they are uniform at 1 or 5 nm (CIE 015's tabulated sums, e.g. its F-series
// chromaticities at 5 nm), otherwise at the CMFs' 1 nm over the data's range after the SPD's
// own interpolation. Nothing outside the data's range: no light is invented beyond it.
struct LightXYZ {
  Eigen::Vector3d XYZ;
  double interval_nm;
};

LightXYZ light_XYZ(const LightSource& source) {
  const auto& cmfs = cmfs_XYZ(Observer::CIE1931_2deg);
  const auto& cmf_nm = cmfs.wavelengths_nm();
  const auto shape = source.spd.shape();
  const bool own_grid = shape && (shape->interval_nm == 1.0 || shape->interval_nm == 5.0) &&
                        shape->start_nm >= cmf_nm.front() && shape->end_nm <= cmf_nm.back() &&
                        shape->start_nm == std::floor(shape->start_nm);
  const double interval_nm = own_grid ? shape->interval_nm : 1.0;
  const double first = source.spd.wavelengths_nm().front(), last = source.spd.wavelengths_nm().back();
  Eigen::Vector3d XYZ = Eigen::Vector3d::Zero();
  for (std::size_t i = 0; i < cmf_nm.size(); ++i) {
    const double nm = cmf_nm[i];
    if (nm < first || nm > last) continue;
    if (own_grid && std::fmod(nm - first, interval_nm) != 0.0) continue;
    XYZ += source.spd(nm) * cmfs.values().row(static_cast<Eigen::Index>(i)).transpose() * interval_nm;
  }
  if (!(XYZ.y() > 0))
    throw InvalidArgument(source.name + ": no luminous power (Y = 0); expected a spectral power distribution");
  XYZ *= source.relative ? 100.0 / XYZ.y() : kMaximumLuminousEfficacy_lm_per_W;
  return {XYZ, interval_nm};
}

LightMetrics metrics(const LightSource& source) {
  const LightXYZ XYZ = light_XYZ(source);
  LightMetrics m{source.name, XYZ.XYZ, XYZ.interval_nm, {}, {}, colour_rendering_index(source.spd),
                 colour_fidelity_index(source.spd)};
  m.xy = XYZ_to_xy(m.XYZ);
  m.uv_prime = XYZ_to_Luv_uv(m.XYZ);
  return m;
}

std::string Y_unit(const LightOptions& o) {
  if (o.units == "irradiance") return "illuminance in lx (W m-2 nm-1 data)";
  if (o.units == "relative") return "relative, Y = 100";
  return "luminance in cd/m2 (W sr-1 m-2 nm-1 data)";
}

std::string light_csv(const std::vector<LightMetrics>& rows, const LightOptions& o) {
  std::string out = fmt::format(
      "# units: {}; named illuminants relative, Y = 100\n# XYZ: CIE 1931 2 deg, K_m = 683.002 lm/W, summed at the "
      "data's own 1 or 5 nm, else at 1 nm (XYZ_interval_nm)\n"
      "# CCT_K, Duv: nearest Planckian point in CIE 1960 uv (CIE 015:2018), Duv signed as ANSI C78.377\n",
      Y_unit(o));
  if (!rows.empty())
    out += "# CRI: " + rows.front().cri.method + "\n# CFI (CIE 224:2017 = TM-30-20 Rf), TM30_Rg: " + rows.front().cfi.method +
           "\n";
  out += "sample,X,Y,Z,x,y,u_prime,v_prime,CCT_K,Duv,CRI_Ra";
  for (int i = 1; i <= 14; ++i) out += fmt::format(",CRI_R{}", i);
  out += ",CFI_Rf,TM30_Rf,TM30_Rg,CRI_reference,CFI_reference,XYZ_interval_nm\n";
  for (const auto& m : rows) {
    out += fmt::format("{},{},{},{},{},{},{},{},{},{},{}", csv_field(m.sample), csv_number(m.XYZ.x()), csv_number(m.XYZ.y()),
                       csv_number(m.XYZ.z()), csv_number(m.xy.x()), csv_number(m.xy.y()), csv_number(m.uv_prime.x()),
                       csv_number(m.uv_prime.y()), csv_number(m.cri.CCT_K), csv_number(m.cri.Duv), csv_number(m.cri.Ra));
    for (const double R : m.cri.R) out += "," + csv_number(R);
    out += fmt::format(",{},{},{},{},{},{:g}\n", csv_number(m.cfi.R_f), csv_number(m.cfi.R_f), csv_number(m.cfi.R_g),
                       csv_field(m.cri.reference), csv_field(m.cfi.reference), m.XYZ_interval_nm);
  }
  return out;
}

std::string light_json(const std::vector<LightMetrics>& rows, const LightOptions& o) {
  using nlohmann::json;
  json samples = json::array();
  for (const auto& m : rows)
    samples.push_back({{"sample", m.sample},
                       {"X", m.XYZ.x()},
                       {"Y", m.XYZ.y()},
                       {"Z", m.XYZ.z()},
                       {"XYZ_interval_nm", m.XYZ_interval_nm},
                       {"x", m.xy.x()},
                       {"y", m.xy.y()},
                       {"u_prime", m.uv_prime.x()},
                       {"v_prime", m.uv_prime.y()},
                       {"CCT_K", m.cri.CCT_K},
                       {"Duv", m.cri.Duv},
                       {"CRI_Ra", m.cri.Ra},
                       {"CRI_R", m.cri.R},
                       {"CRI_reference", m.cri.reference},
                       {"CRI_DC", m.cri.DC},
                       {"CRI_DC_within_tolerance", m.cri.DC_within_tolerance},
                       {"CFI_Rf", m.cfi.R_f},
                       {"TM30_Rf", m.cfi.R_f},
                       {"TM30_Rg", m.cfi.R_g},
                       {"CFI_reference", m.cfi.reference}});
  json settings{{"units", o.units},
                {"Y", Y_unit(o)},
                {"K_m_lm_per_W", kMaximumLuminousEfficacy_lm_per_W},
                {"observer", "cie1931-2"},
                {"CRI_method", rows.empty() ? "" : rows.front().cri.method},
                {"CFI_method", rows.empty() ? "" : rows.front().cfi.method}};
  return json{{"settings", settings}, {"samples", samples}}.dump(2) + "\n";
}

// DIR/index.html: the SPDs, their chromaticities with the Planckian locus, and the indices.
void write_light_report(const std::string& directory, const std::vector<LightSource>& sources,
                        const std::vector<LightMetrics>& rows) {
  HtmlReport report("specshade light");
  std::vector<double> wavelengths;
  for (double nm = 360.0; nm <= 830.0; nm += 1.0) wavelengths.push_back(nm);
  Eigen::MatrixXd values(static_cast<Eigen::Index>(wavelengths.size()), static_cast<Eigen::Index>(sources.size()));
  std::vector<std::string> labels;
  for (std::size_t k = 0; k < sources.size(); ++k) {
    labels.push_back(sources[k].name);
    const auto& spd = sources[k].spd;
    for (std::size_t i = 0; i < wavelengths.size(); ++i) {
      const bool inside = wavelengths[i] >= spd.wavelengths_nm().front() && wavelengths[i] <= spd.wavelengths_nm().back();
      values(static_cast<Eigen::Index>(i), static_cast<Eigen::Index>(k)) = inside ? spd(wavelengths[i]) : 0.0;
    }
  }
  const MultiSpectralDistributions spds(wavelengths, values, labels, "light sources");
  report.add_paragraph("Relative spectral power (each source scaled to its peak; 360-830 nm at 1 nm, zero outside the data).");
  report.add_svg(spectra_svg_plot(spds, labels, true));
  std::vector<ChromaticitySample> points;
  for (std::size_t k = 0; k < rows.size(); ++k) points.push_back({rows[k].sample, rows[k].xy, spectra_plot_colour(k)});
  report.add_svg(svg_chromaticity_diagram(points, ChromaticityDiagram::CIE1931_xy));
  report.add_svg(svg_chromaticity_diagram(points, ChromaticityDiagram::CIE1976_uv));
  const auto f = [](double v, int digits) { return fmt::format("{:.{}f}", v, digits); };
  std::vector<std::vector<std::string>> table;
  for (const auto& m : rows)
    table.push_back({m.sample, f(m.xy.x(), 4), f(m.xy.y(), 4), f(m.cri.CCT_K, 1), f(m.cri.Duv, 5), f(m.cri.Ra, 1),
                     f(m.cri.R[8], 1), f(m.cfi.R_f, 1), f(m.cfi.R_g, 1), m.cri.reference, m.cfi.reference});
  report.add_heading("Colour rendering");
  report.add_table({"source", "x", "y", "CCT (K)", "Duv", "Ra", "R9", "Rf", "Rg", "CIE 13.3 reference", "CIE 224 reference"},
                   std::move(table));
  if (!rows.empty()) {
    report.add_paragraph("Ra, R9: " + rows.front().cri.method + ".");
    report.add_paragraph("Rf, Rg: " + rows.front().cfi.method + ".");
  }
  report.write((std::filesystem::path(directory) / "index.html").string());
}

}  // namespace

Command add_light_command(CLI::App& app) {
  auto o = std::make_shared<LightOptions>();
  auto* sub = app.add_subcommand("light", "Light sources: luminance, xy, u'v', CCT, Duv, CIE 13.3 Ra, CIE 224 Rf, TM-30 Rg");
  sub->add_option("--units", o->units,
                  "What the files' values are: radiance (W sr-1 m-2 nm-1: Y in cd/m2), irradiance (W m-2 nm-1: Y in "
                  "lx) or relative (Y = 100)")
      ->check(CLI::IsMember({"radiance", "irradiance", "relative"}))
      ->capture_default_str();
  sub->add_flag_callback("--irradiance", [o] { o->units = "irradiance"; }, "Same as --units irradiance");
  sub->add_option("--format", o->format, "csv or json")->check(CLI::IsMember({"csv", "json"}))->capture_default_str();
  sub->add_option("-o,--output", o->output, "Write to this file (atomically; '-' or none: standard output)");
  sub->add_option("--report", o->report,
                  "Also write DIR/index.html: the SPDs, xy and u'v' diagrams and the indices (self-contained HTML)");
  sub->add_option("SOURCE", o->sources,
                  "SPD files (every column a source; CSV, CGATS or CxF), '-' for standard input, or illuminant names "
                  "(F2, LED-B3, D65, ...)")
      ->required();
  return {sub, [o](std::ostream& out, std::ostream& err) {
            check_output_file("-o", o->output.empty() ? "-" : o->output);
            if (!o->report.empty()) check_output_directory("--report", o->report);
            InputDiagnostics diagnostics;
            const auto sources = light_sources(*o, diagnostics);
            print_diagnostics(err, diagnostics);
            std::vector<LightMetrics> rows;
            for (const auto& source : sources) {
              try {
                rows.push_back(metrics(source));
              } catch (const InvalidArgument& e) {
                throw InvalidArgument(source.name + ": " + e.what());
              }
              if (!rows.back().cri.DC_within_tolerance)
                err << fmt::format("specshade: note: {}: DC = {:.4f} from the Planckian/daylight locus, above CIE 13.3's "
                                   "{:.4f}: Ra is not meaningful for a source this far from white\n",
                                   source.name, rows.back().cri.DC, kCRIMaximumDC);
            }
            write_text_output(o->output, o->format == "json" ? light_json(rows, *o) : light_csv(rows, *o), out);
            if (!o->report.empty()) {
              create_output_directory(o->report, "report");
              write_light_report(o->report, sources, rows);
            }
          }};
}

}  // namespace specshade::cli
