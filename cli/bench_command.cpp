// `specshade bench [--scene SCENE]... [--json OUT.json] [--report DIR] [--tolerance DE00]...`:
// run time against error. Sections, each timed in this process:
//   batch        tristimulus conversion of 20,000 spectra (81 and 471 bands) against the plain
//                Eigen matrix product over the same data;
//   colorchecker every integration method on the 24 ColorChecker patches under D65, A, F2, F11;
//   figures      the exact path against the RGB shortcut on every paper figure;
//   scenes       every path and sampling method on each --scene;
// then, per tolerance, the fastest method whose max ΔE00 meets it.
#include <fmt/format.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <filesystem>
#include <map>
#include <memory>
#include <nlohmann/json.hpp>
#include <random>

#include "cli/commands.hpp"
#include "cli/output_paths.hpp"
#include "image/atomic_write.hpp"
#include "analysis/colorchecker_methods.hpp"
#include "report/html_report.hpp"
#include "analysis/paper_figures.hpp"
#include "shading/render/parallel_rows.hpp"
#include "shading/scene/scene_json.hpp"
#include "analysis/scene_methods.hpp"
#include "report/svg_plot.hpp"
#include "spectral/errors.hpp"
#include "spectral/illuminants.hpp"
#include "spectral/tristimulus.hpp"

namespace specshade::cli {

namespace {

struct BenchOptions {
  std::vector<std::string> scenes;
  std::string json;
  std::string report;
  std::vector<double> tolerances{1e-3, 1e-2, 0.1, 0.5, 1.0, 2.0};
  std::vector<std::string> sections{"batch", "colorchecker", "figures", "scenes"};
  int width = 0, height = 0, figure_tile = 160;
  std::size_t repeats = 5;
  double min_round_seconds = SceneMethodSettings{}.min_round_seconds;
  int threads = 0;
  bool quick = false;
};

// The share of the wall time the shading threads were on a core — their CPU time ÷ (wall
// time × threads), the median over the rows that have both: near 1 on a quiet machine, lower
// when other processes held the cores or a render is so short that starting its threads is a
// good part of it. Either stretches the wall times unevenly, the CPU times much less. 0 when no
// row has both.
double cores_share(const std::vector<MethodRow>& rows, int threads) {
  std::vector<double> shares;
  for (const MethodRow& r : rows)
    if (r.cpu_ns_per_item > 0 && r.ns_per_spectrum > 0) shares.push_back(r.cpu_ns_per_item / (r.ns_per_spectrum * threads));
  if (shares.empty()) return 0;
  std::nth_element(shares.begin(), shares.begin() + static_cast<std::ptrdiff_t>(shares.size() / 2), shares.end());
  return shares[shares.size() / 2];
}

// Below this share the wall times are too disturbed to rank the methods by.
constexpr double kQuietCoresShare = 0.9;

// The rows with their CPU times (median and spread) in place of the wall times, to rank them
// when other processes held the cores.
std::vector<MethodRow> ranked_by_cpu_time(std::vector<MethodRow> rows) {
  for (MethodRow& r : rows) {
    r.ns_per_spectrum = r.cpu_ns_per_item;
    r.ns_min = r.cpu_ns_min;
    r.ns_max = r.cpu_ns_max;
  }
  return rows;
}

// --quick: a first look in seconds — one timed run per method, small renders.
void apply_quick(BenchOptions& o, bool width_given, bool height_given, bool tile_given, bool repeats_given,
                 bool round_time_given) {
  if (!o.quick) return;
  if (!repeats_given) o.repeats = 1;
  if (!round_time_given) o.min_round_seconds = 0;
  if (!tile_given) o.figure_tile = 48;
  if (!width_given) o.width = 96;
  if (!height_given) o.height = 60;
}

// Batch conversion against the plain product in the same run.
struct BatchRow {
  std::string method;
  int bands = 0;
  std::size_t spectra = 0;
  double seconds = 0, plain_seconds = 0;
  double spectra_per_second() const { return static_cast<double>(spectra) / seconds; }
  double ratio() const { return seconds / plain_seconds; }
};

template <class F>
double median_seconds(int runs, const F& f) {
  std::vector<double> s;
  for (int i = 0; i < runs; ++i) {
    const auto t0 = std::chrono::steady_clock::now();
    f();
    s.push_back(std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count());
  }
  std::nth_element(s.begin(), s.begin() + runs / 2, s.end());
  return s[static_cast<std::size_t>(runs / 2)];
}

// repeats (odd) timed runs of each, interleaved; the median is reported.
std::vector<BatchRow> run_batch(int repeats) {
  constexpr Eigen::Index kSpectra = 20000;  // the size of colour-science's published timing of this conversion
  std::vector<BatchRow> rows;
  const auto d65 = illuminant("D65");
  for (int bands : {81, 471}) {
    const SpectralShape shape = bands == 81 ? SpectralShape{380, 780, 5} : SpectralShape{360, 830, 1};
    std::mt19937_64 rng(42);
    std::uniform_real_distribution<double> u(0.0, 1.0);
    Eigen::MatrixXd r(bands, kSpectra);
    for (Eigen::Index j = 0; j < r.cols(); ++j)
      for (Eigen::Index i = 0; i < r.rows(); ++i) r(i, j) = u(rng);
    for (TristimulusMethod method : {TristimulusMethod::Integration, TristimulusMethod::ASTME308}) {
      const TristimulusWeights w = tristimulus_weights(Observer::CIE1931_2deg, &d65, method, shape);
      Eigen::Matrix3Xd plain(3, kSpectra), xyz;
      // Interleaved so that both see the same machine state.
      std::vector<double> ours, theirs;
      for (int i = 0; i < repeats; ++i) {
        ours.push_back(median_seconds(1, [&] { xyz = XYZ_from_sampled(r, w); }));
        theirs.push_back(median_seconds(1, [&] { plain.noalias() = w.matrix * r; }));
      }
      const auto middle = static_cast<std::ptrdiff_t>(repeats / 2);
      std::nth_element(ours.begin(), ours.begin() + middle, ours.end());
      std::nth_element(theirs.begin(), theirs.begin() + middle, theirs.end());
      if (!xyz.isApprox(plain, 1e-12)) throw Error("bench: the batch conversion and the plain product disagree");
      rows.push_back({to_string(method), bands, static_cast<std::size_t>(kSpectra), ours[static_cast<std::size_t>(middle)],
                      theirs[static_cast<std::size_t>(middle)]});
    }
  }
  return rows;
}

std::string table_number(double v) { return fmt::format("{:.3g}", v); }

std::string spread_text(const MethodRow& r) { return table_number(r.ns_min) + "–" + table_number(r.ns_max); }

std::vector<std::string> method_cells(const MethodRow& r) {
  return {r.name, table_number(r.ns_per_spectrum), spread_text(r), table_number(r.setup_ns * 1e-3),
          table_number(r.delta_E00_mean), table_number(r.delta_E00_p95), table_number(r.delta_E00_max)};
}

nlohmann::json method_json(const MethodRow& r) {
  return {{"method", r.name},        {"family", to_string(r.family)},   {"parameter", r.parameter},
          {"ns_per_item", r.ns_per_spectrum}, {"ns_per_item_min", r.ns_min}, {"ns_per_item_max", r.ns_max},
          {"setup_ns", r.setup_ns},
          {"cpu_ns_per_item", std::isfinite(r.cpu_ns_per_item) ? nlohmann::json(r.cpu_ns_per_item) : nlohmann::json()},
          {"cpu_ns_per_item_min", std::isfinite(r.cpu_ns_min) ? nlohmann::json(r.cpu_ns_min) : nlohmann::json()},
          {"cpu_ns_per_item_max", std::isfinite(r.cpu_ns_max) ? nlohmann::json(r.cpu_ns_max) : nlohmann::json()},
          {"dE00_mean", r.delta_E00_mean}, {"dE00_p95", r.delta_E00_p95},
          {"dE00_max", r.delta_E00_max}};
}

// One colour per method family (matplotlib's tab10).
std::string family_colour(MethodFamily family) {
  switch (family) {
    case MethodFamily::BruteForce: return "#1f77b4";
    case MethodFamily::ASTME2022: return "#ff7f0e";
    case MethodFamily::ASTME308: return "#2ca02c";
    case MethodFamily::GaussianQuadrature: return "#d62728";
    case MethodFamily::HeroWavelength: return "#9467bd";
    case MethodFamily::LinearBasis: return "#8c564b";
    case MethodFamily::RGBShortcut: return "#e377c2";
    case MethodFamily::ExactPath: return "#17becf";
  }
  return "#7f7f7f";
}

// Time against max ΔE00 on log axes, the Pareto front drawn.
std::string pareto_plot(const std::vector<MethodRow>& rows, const std::string& title, const std::string& x_label) {
  std::vector<SvgPoint> points;
  for (const MethodRow& r : rows)
    if (std::isfinite(r.ns_per_spectrum) && r.ns_per_spectrum > 0)
      points.push_back({r.ns_per_spectrum, std::max(r.delta_E00_max, 1e-7), r.name, family_colour(r.family)});
  SvgAxes axes;
  axes.title = title;
  axes.x_label = x_label;
  axes.y_label = "max ΔE00 vs 1 nm (floored at 1e-7)";
  axes.log_x = true;
  axes.log_y = true;
  axes.width = 760;
  axes.height = 460;
  return svg_scatter_plot(points, axes, true);
}

struct Table {
  std::string title;
  std::string unit;  // "ns/spectrum" or "shading ns/pixel" (the set-up in its own column)
  std::vector<MethodRow> rows;
};

void print_table(std::ostream& out, const Table& t) {
  out << "\n## " << t.title << "\n";
  out << fmt::format("{:<28} {:>12} {:>21} {:>12} {:>10} {:>10} {:>10}\n", "method", t.unit, "min-max", "setup us",
                     "dE00 mean", "p95", "max");
  for (const MethodRow& r : t.rows)
    out << fmt::format("{:<28} {:>12.4g} {:>10.4g}-{:<10.4g} {:>12.4g} {:>10.3g} {:>10.3g} {:>10.3g}\n", r.name,
                       r.ns_per_spectrum, r.ns_min, r.ns_max, r.setup_ns * 1e-3, r.delta_E00_mean, r.delta_E00_p95,
                       r.delta_E00_max);
}

// The fastest row per tolerance, and the rows tied with it (their medians closer than the
// spread of the runs: the pick is then not a measured fact); the check that no faster row
// meets the tolerance is by construction (fastest_within_tolerance), repeated here so the
// printed claim is verified.
struct Pick {
  double tolerance = 0;
  std::optional<MethodRow> best;
  std::vector<MethodRow> tied;
  std::string text() const {
    if (!best) return "none";
    std::string t = best->name;
    for (std::size_t i = 0; i < tied.size(); ++i) t += (i == 0 ? " (tied with " : ", ") + tied[i].name;
    return tied.empty() ? t : t + ")";
  }
};

std::vector<Pick> picks(const std::vector<MethodRow>& rows, const std::vector<double>& tolerances) {
  std::vector<Pick> out;
  for (double tol : tolerances) {
    Pick pick{tol, fastest_within_tolerance(rows, tol), {}};
    if (pick.best) {
      for (const MethodRow& r : rows)
        if (r.delta_E00_max <= tol && r.ns_per_spectrum < pick.best->ns_per_spectrum)
          throw Error("bench: " + r.name + " meets the tolerance faster than the pick");
      pick.tied = tied_within_tolerance(rows, *pick.best, tol);
    }
    out.push_back(std::move(pick));
  }
  return out;
}

}  // namespace

Command add_bench_command(CLI::App& app) {
  auto o = std::make_shared<BenchOptions>();
  auto* sub = app.add_subcommand("bench", "Run time against error of every evaluation path and integration method");
  sub->add_option("--scene", o->scenes, "Scene file to benchmark (repeatable)");
  sub->add_option("--json", o->json, "Write every table as JSON");
  sub->add_option("--report", o->report, "Directory for an HTML report with the Pareto plots (created if missing)");
  sub->add_option("--tolerance", o->tolerances, "ΔE00 tolerances (on the max) to pick the fastest method for")
      ->check(CLI::PositiveNumber)
      ->capture_default_str();
  sub->add_option("--sections", o->sections,
                  "Which to run: batch, colorchecker, figures, scenes, and scaling (how each path's cost grows with "
                  "lights and image size; not run by default)")
      ->check(CLI::IsMember({"batch", "colorchecker", "figures", "scenes", "scaling"}))
      ->delimiter(',')
      ->capture_default_str();
  auto* width = sub->add_option("--width", o->width, "Scene renders: width in pixels (0: the scene's)")
                    ->check(CLI::Range(0, 4096))
                    ->capture_default_str();
  auto* height = sub->add_option("--height", o->height, "Scene renders: height in pixels (0: the scene's)")
                     ->check(CLI::Range(0, 4096))
                     ->capture_default_str();
  auto* tile = sub->add_option("--figure-tile", o->figure_tile, "Figures: tile size in pixels")
                   ->check(CLI::Range(8, 1024))
                   ->capture_default_str();
  auto* repeats = sub->add_option("--repeats", o->repeats, "Timed rounds per method (the median is reported)")
                      ->check(CLI::Range(1, 1000))
                      ->capture_default_str();
  auto* round_time =
      sub->add_option("--min-round-time", o->min_round_seconds,
                      "Scenes, figures, scaling: seconds of renders per method in a round (at least one render; the "
                      "fastest is that round's time)")
          ->check(CLI::Range(0.0, 60.0))
          ->capture_default_str();
  sub->add_option("--threads", o->threads, "Render threads (0: all cores)")->check(CLI::Range(0, 256))->capture_default_str();
  sub->add_flag("--quick", o->quick,
                "A first look: 1 repeat (batch: median of 3), one render a round, scenes at 96 x 60, figure tiles of 48 "
                "px (options given explicitly still apply)");
  return {sub, [o, width, height, tile, repeats, round_time](std::ostream& out, std::ostream& err) {
            apply_quick(*o, width->count() > 0, height->count() > 0, tile->count() > 0, repeats->count() > 0,
                        round_time->count() > 0);
            if ((o->width > 0 && o->width < 8) || (o->height > 0 && o->height < 8))
              throw InvalidArgument("--width/--height: at least 8 pixels (or 0 for the scene's own size)");
            const auto bench_start = std::chrono::steady_clock::now();
            const auto elapsed = [&] {
              return fmt::format("{:.1f} s", std::chrono::duration<double>(std::chrono::steady_clock::now() - bench_start).count());
            };
            auto has = [&](const char* s) { return std::find(o->sections.begin(), o->sections.end(), s) != o->sections.end(); };
            if (!o->json.empty()) check_output_file("--json", o->json);
            if (!o->report.empty()) check_output_directory("--report", o->report);
            std::vector<Scene> scenes;  // read first: a bad file fails before anything is timed
            for (const std::string& path : o->scenes) scenes.push_back(read_scene_file(path));
            SceneMethodSettings settings;
            settings.width = o->width;
            settings.height = o->height;
            settings.timing_runs = o->repeats;
            settings.min_round_seconds = o->min_round_seconds;
            settings.threads = o->threads;

            nlohmann::json j;
            j["settings"] = {{"repeats", o->repeats},
                             {"min_round_seconds", o->min_round_seconds},
                             {"threads", thread_count(o->threads)}};
            HtmlReport report("specshade bench: run time against error");
            report.add_paragraph("Every method's time (median of repeated runs in this process, with the fastest and "
                                 "slowest run beside it; scene methods measured interleaved, one render of each in turn "
                                 "per round, their shading time per pixel with the set-up — once per scene, whatever "
                                 "its size — in its own column) against its ΔE00 to the 1 nm brute force. Points on the drawn front are "
                                 "Pareto-optimal: no other method is both faster and more accurate. A pick whose time "
                                 "is within the spread of another method meeting the tolerance is reported as tied.");
            if (has("batch")) {
              err << "specshade bench: batch conversion (at " << elapsed() << ")\n";
              const int batch_repeats = o->quick ? 3 : 15;
              const auto rows = run_batch(batch_repeats);
              out << "\n## Batch tristimulus conversion, 20000 spectra (median of " << batch_repeats
                  << ", same run as the plain product)\n";
              out << fmt::format("{:<14} {:>6} {:>14} {:>14} {:>10}\n", "method", "bands", "spectra/s", "plain /s", "time ratio");
              std::vector<std::vector<std::string>> cells;
              for (const BatchRow& r : rows) {
                out << fmt::format("{:<14} {:>6} {:>14.4g} {:>14.4g} {:>10.3f}\n", r.method, r.bands, r.spectra_per_second(),
                                   static_cast<double>(r.spectra) / r.plain_seconds, r.ratio());
                j["batch"].push_back({{"method", r.method}, {"bands", r.bands}, {"spectra", r.spectra}, {"seconds", r.seconds},
                                      {"plain_product_seconds", r.plain_seconds}, {"ratio_to_plain_product", r.ratio()}});
                cells.push_back({r.method, std::to_string(r.bands), table_number(r.spectra_per_second()), table_number(r.ratio())});
              }
              report.add_heading("Batch tristimulus conversion (20,000 spectra)");
              report.add_table({"method", "bands", "spectra/s", "time ÷ plain Eigen product"}, cells);
            }
            std::vector<Table> tables;
            if (has("colorchecker"))
              for (const char* light : {"D65", "A", "F2", "F11"}) {
                err << "specshade bench: ColorChecker under " << light << " (at " << elapsed() << ")\n";
                tables.push_back({std::string("ColorChecker (24 patches) under ") + light, "ns/spectrum",
                                  evaluate_colorchecker_methods(illuminant(light))});
              }
            if (has("scenes"))
              for (std::size_t s = 0; s < scenes.size(); ++s) {
                err << "specshade bench: scene " << o->scenes[s] << " (" << s + 1 << " of " << scenes.size() << ", at "
                    << elapsed() << ")\n";
                tables.push_back({"scene " + std::filesystem::path(o->scenes[s]).filename().string() +
                                      fmt::format(" ({} x {})", o->width > 0 ? o->width : scenes[s].width,
                                                  o->height > 0 ? o->height : scenes[s].height),
                                  "shading ns/pixel", evaluate_scene_methods(scenes[s], settings)});
              }
            for (const Table& t : tables) {
              print_table(out, t);
              const auto row_named = [&](const std::string& name) -> const MethodRow* {
                for (const MethodRow& r : t.rows)
                  if (r.name == name) return &r;
                return nullptr;
              };
              if (const MethodRow *exact = row_named("exact path"), *rgb = row_named("RGB shortcut (actual lights)"); exact && rgb)
                out << fmt::format("exact path ÷ RGB shortcut (actual lights), shading: {:.3f} wall, {:.3f} CPU (set-up {:.3g} "
                                   "ms against {:.3g} ms)\n",
                                   exact->ns_per_spectrum / rgb->ns_per_spectrum, exact->cpu_ns_per_item / rgb->cpu_ns_per_item,
                                   exact->setup_ns * 1e-6, rgb->setup_ns * 1e-6);
              const double share = cores_share(t.rows, thread_count(o->threads));
              const bool by_cpu_time = share > 0 && share < kQuietCoresShare;
              if (share > 0) {
                out << fmt::format("shading threads on a core {:.0f} % of the wall time", 100 * share);
                if (by_cpu_time)
                  out << ": the threads waited for part of it (other processes on the cores, or renders too short for "
                         "the threads' start), which stretches the wall times unevenly; the picks below are made on the "
                         "CPU times";
                out << "\n";
              }
              const std::vector<Pick> table_picks = picks(by_cpu_time ? ranked_by_cpu_time(t.rows) : t.rows, o->tolerances);
              nlohmann::json rows = nlohmann::json::array();
              for (const MethodRow& r : t.rows) rows.push_back(method_json(r));
              nlohmann::json chosen = nlohmann::json::array();
              out << (by_cpu_time ? "fastest by CPU time meeting max ΔE00 <=" : "fastest meeting max ΔE00 <=");
              for (const Pick& pick : table_picks) {
                out << fmt::format(" {}: {};", pick.tolerance, pick.text());
                nlohmann::json tied_names = nlohmann::json::array();
                for (const MethodRow& r : pick.tied) tied_names.push_back(r.name);
                chosen.push_back({{"tolerance", pick.tolerance},
                                  {"method", pick.best ? nlohmann::json(pick.best->name) : nlohmann::json()},
                                  {"tied_with", tied_names}});
              }
              out << "\n";
              j["tables"].push_back({{"title", t.title}, {"unit", t.unit}, {"rows", rows}, {"picks", chosen},
                                     {"picks_by", by_cpu_time ? "cpu_time" : "wall_time"}});
              if (share > 0) j["tables"].back()["cores_share"] = share;
              report.add_heading(t.title);
              report.add_svg(pareto_plot(t.rows, t.title, t.unit + " (log)"));
              std::vector<std::vector<std::string>> cells;
              for (const MethodRow& r : t.rows) cells.push_back(method_cells(r));
              report.add_table({"method", t.unit, "min–max of the runs", "set-up µs", "ΔE00 mean", "p95", "max"}, cells);
              std::vector<std::vector<std::string>> pick_cells;
              for (const Pick& pick : table_picks)
                pick_cells.push_back({table_number(pick.tolerance), pick.text(),
                                      pick.best ? table_number(pick.best->ns_per_spectrum) : "",
                                      pick.best ? table_number(pick.best->delta_E00_max) : ""});
              report.add_table({"max ΔE00 tolerance", "fastest method meeting it",
                                by_cpu_time ? "CPU " + t.unit : t.unit, "its max ΔE00"},
                               pick_cells);
            }
            if (has("figures")) {
              err << "specshade bench: paper figures (at " << elapsed() << ")\n";
              out << "\n## Paper figures: exact path against the RGB shortcut (all tiles, " << o->figure_tile << " px)\n";
              out << "(shading time per pixel; the set-up of each path, once per tile whatever its size, apart)\n";
              out << fmt::format("{:<8} {:>8} {:>12} {:>12} {:>12} {:>10} {:>15} {:>13} {:>13} {:>12} {:>12}\n", "figure",
                                 "pixels", "rgb ns/px", "exact ns/px", "1 nm ns/px", "exact/rgb", "per round",
                                 "rgb setup ms", "exact setup", "exact dE max", "rgb dE max")
                  << "  (per round: wall; CPU per round in the JSON)\n";
              std::vector<std::vector<std::string>> cells;
              const std::vector<PaperFigure> figures = paper_figures(o->figure_tile);
              for (std::size_t index = 0; index < figures.size(); ++index) {
                const PaperFigure& f = figures[index];
                err << "specshade bench: " << f.id << " (" << index + 1 << " of " << figures.size() << ", at " << elapsed()
                    << ")\n";
                const FigurePathRow r = evaluate_figure_paths(f, settings);
                out << fmt::format(
                    "{:<8} {:>8} {:>12.4g} {:>12.4g} {:>12.4g} {:>10.3f} {:>7.3f}-{:<7.3f} {:>13.3g} {:>13.3g} {:>12.3g} {:>12.3g}\n",
                    r.figure, r.pixels, r.rgb_ns_per_pixel, r.exact_ns_per_pixel, r.brute_force_1nm_ns_per_pixel,
                    r.exact_over_rgb, r.exact_over_rgb_per_round.min, r.exact_over_rgb_per_round.max, r.rgb_setup_ms,
                    r.exact_setup_ms, r.exact_delta_E00_max, r.rgb_delta_E00_max);
                j["figures"].push_back({{"figure", r.figure}, {"pixels", r.pixels}, {"rgb_ns_per_pixel", r.rgb_ns_per_pixel},
                                        {"exact_ns_per_pixel", r.exact_ns_per_pixel},
                                        {"brute_force_1nm_ns_per_pixel", r.brute_force_1nm_ns_per_pixel},
                                        {"rgb_setup_ms", r.rgb_setup_ms},
                                        {"exact_setup_ms", r.exact_setup_ms},
                                        {"exact_over_rgb", r.exact_over_rgb},
                                        {"exact_over_rgb_per_round", {{"median", r.exact_over_rgb_per_round.median},
                                                                      {"min", r.exact_over_rgb_per_round.min},
                                                                      {"max", r.exact_over_rgb_per_round.max}}},
                                        {"exact_over_rgb_cpu_per_round", {{"median", r.exact_over_rgb_cpu_per_round.median},
                                                                          {"min", r.exact_over_rgb_cpu_per_round.min},
                                                                          {"max", r.exact_over_rgb_cpu_per_round.max}}},
                                        {"exact_dE00_max", r.exact_delta_E00_max},
                                        {"rgb_dE00_max", r.rgb_delta_E00_max}});
                cells.push_back({r.figure, std::to_string(r.pixels), table_number(r.rgb_ns_per_pixel), table_number(r.exact_ns_per_pixel),
                                 table_number(r.brute_force_1nm_ns_per_pixel), table_number(r.exact_over_rgb),
                                 table_number(r.exact_over_rgb_per_round.min) + "–" + table_number(r.exact_over_rgb_per_round.max),
                                 table_number(r.rgb_setup_ms), table_number(r.exact_setup_ms), table_number(r.exact_delta_E00_max)});
              }
              report.add_heading("Paper figures: exact path against the RGB shortcut");
              report.add_paragraph("Shading time per pixel; each path's set-up (once per tile, whatever its size) apart.");
              report.add_table({"figure", "pixels", "RGB ns/px", "exact ns/px", "1 nm ns/px", "exact ÷ RGB", "per round",
                                "RGB set-up ms", "exact set-up ms", "exact max ΔE00"},
                               cells);
            }
            if (has("scaling")) {
              const int w = o->width > 0 ? o->width : 256, h = o->height > 0 ? o->height : 160;
              err << "specshade bench: scaling with lights and image size (at " << elapsed() << ")\n";
              const Scaling scaling = evaluate_scaling(settings, w, h);
              out << "\n## Scaling: Au + Cu spheres, eq. (12), conductor Fresnel (shading ns per pixel, median and min-max "
                     "of "
                  << settings.timing_runs << " interleaved rounds of at least " << settings.min_round_seconds
                  << " s; set-up apart; exact/rgb: the ratio within each round)\n";
              out << fmt::format("{:<22} {:>7} {:>7} {:>11} {:>10} {:>21} {:>10} {:>10} {:>21} {:>21}\n", "path", "threads",
                                 "lights", "size", "ns/px", "min-max", "CPU ns/px", "setup ms", "exact/rgb wall",
                                 "exact/rgb CPU");
              std::map<std::string, SvgSeries> by_lights, by_size;
              const auto add_rows = [&](const std::vector<ScalingRow>& rows, std::map<std::string, SvgSeries>& by,
                                        bool x_is_pixels) {
                for (const ScalingRow& r : rows) {
                  out << fmt::format("{:<22} {:>7} {:>7} {:>5} x {:<4} {:>10.4g} {:>10.4g}-{:<10.4g} {:>10.4g} {:>10.3g} "
                                     "{:>7.3f} ({:.3f}-{:.3f}) {:>7.3f} ({:.3f}-{:.3f})\n",
                                     r.path, r.threads, r.lights, r.width, r.height, r.ns_per_pixel.median, r.ns_per_pixel.min,
                                     r.ns_per_pixel.max, r.cpu_ns_per_pixel.median, r.setup_ns.median * 1e-6,
                                     r.exact_over_rgb.median, r.exact_over_rgb.min, r.exact_over_rgb.max,
                                     r.cpu_exact_over_rgb.median, r.cpu_exact_over_rgb.min, r.cpu_exact_over_rgb.max);
                  j["scaling"].push_back({{"path", r.path}, {"threads", r.threads}, {"lights", r.lights}, {"width", r.width},
                                          {"height", r.height}, {"ns_per_pixel", r.ns_per_pixel.median},
                                          {"ns_per_pixel_min", r.ns_per_pixel.min}, {"ns_per_pixel_max", r.ns_per_pixel.max},
                                          {"setup_ms", r.setup_ns.median * 1e-6}, {"setup_ms_min", r.setup_ns.min * 1e-6},
                                          {"setup_ms_max", r.setup_ns.max * 1e-6},
                                          {"cpu_ns_per_pixel", r.cpu_ns_per_pixel.median},
                                          {"exact_over_rgb", {{"median", r.exact_over_rgb.median},
                                                              {"min", r.exact_over_rgb.min},
                                                              {"max", r.exact_over_rgb.max}}},
                                          {"exact_over_rgb_cpu", {{"median", r.cpu_exact_over_rgb.median},
                                                                  {"min", r.cpu_exact_over_rgb.min},
                                                                  {"max", r.cpu_exact_over_rgb.max}}}});
                  const std::string name = r.path + (x_is_pixels ? "" : fmt::format(", {} thread{}", r.threads, r.threads == 1 ? "" : "s"));
                  SvgSeries& series = by[name];
                  series.name = name;
                  series.x.push_back(x_is_pixels ? static_cast<double>(r.width) * r.height : static_cast<double>(r.lights));
                  series.y.push_back(r.ns_per_pixel.median);
                }
              };
              add_rows(scaling.light_rows, by_lights, false);
              add_rows(scaling.size_rows, by_size, true);
              const auto plot = [&](std::map<std::string, SvgSeries>& by, const std::string& title, const std::string& x_label,
                                    bool log_x) {
                std::vector<SvgSeries> series;
                for (auto& [name, s] : by) series.push_back(std::move(s));
                SvgAxes axes;
                axes.title = title;
                axes.x_label = x_label;
                axes.y_label = "ns per pixel (log)";
                axes.log_x = log_x;
                axes.log_y = true;
                report.add_svg(svg_line_plot(series, axes));
              };
              report.add_heading("Scaling: how each path's cost grows with the work");
              report.add_paragraph(fmt::format("Gold and copper spheres, eq. (12), conductor Fresnel, lights of different "
                                               "spectra; {} × {} px for the lights (on 1 thread and on all), 2 lights "
                                               "for the sizes. Shading time per pixel; the set-up (planning, spectra, "
                                               "integrals, Fresnel tables) is in the JSON and the text output.", w, h));
              plot(by_lights, "ns per pixel against the number of lights", "lights", false);
              plot(by_size, "ns per pixel against the image size (2 lights)", "pixels (log)", true);
            }
            if (!o->json.empty()) {
              write_file_atomically(o->json, j.dump(2) + "\n");
              err << "specshade bench: wrote " << o->json << "\n";
            }
            if (!o->report.empty()) {
              std::error_code ec;
              std::filesystem::create_directories(o->report, ec);
              if (!std::filesystem::is_directory(o->report))
                throw Error("--report: " + o->report + ": cannot create the directory: " + ec.message());
              const std::string path = (std::filesystem::path(o->report) / "index.html").string();
              report.write(path);
              err << "specshade bench: wrote " << path << "\n";
            }
          }};
}

}  // namespace specshade::cli
