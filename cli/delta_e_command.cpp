// `specshade delta-e REFERENCE TEST`: colour differences between two sets of measured
// spectra, sample by sample, with their summary; --fail-above for quality control.
#include <fmt/format.h>

#include <algorithm>
#include <map>
#include <memory>
#include <tuple>
#include <nlohmann/json.hpp>

#include "analysis/error_statistics.hpp"
#include "cli/colour_options.hpp"
#include "cli/commands.hpp"
#include "cli/csv_output.hpp"
#include "cli/output_paths.hpp"
#include "cli/spectral_inputs.hpp"
#include "spectral/colour/colour_difference.hpp"
#include "spectral/errors.hpp"

namespace specshade::cli {

namespace {

struct DeltaEOptions {
  ColourOptions colour;
  std::string test_illuminant;  // empty: the test set under --illuminant too
  std::string match = "auto";
  std::string formula = "cie2000";
  std::string cmc = "2:1";
  double k_L = 1, k_C = 1, k_H = 1;
  double fail_above = -1;  // < 0: no limit
  std::string format = "csv";
  std::string output;
  std::string reference, test;
};

struct SampleDifference {
  std::string sample;
  ColourDifferenceTerms terms;
};

// Labels a reader made up ("1", "2", ... for a file without names).
bool unnamed(const MultiSpectralDistributions& d) {
  for (std::size_t i = 0; i < d.labels().size(); ++i)
    if (d.labels()[i] != std::to_string(i + 1)) return false;
  return true;
}

std::pair<double, double> parse_cmc(const std::string& text) {
  const auto colon = text.find(':');
  try {
    if (colon == std::string::npos) throw std::invalid_argument(text);
    std::size_t used_l = 0, used_c = 0;
    const double l = std::stod(text.substr(0, colon), &used_l);
    const double c = std::stod(text.substr(colon + 1), &used_c);
    if (used_l != colon || used_c != text.size() - colon - 1 || !(l > 0) || !(c > 0)) throw std::invalid_argument(text);
    return {l, c};
  } catch (const std::logic_error&) {
    throw InvalidArgument("--cmc: expected l:c with positive numbers (e.g. 2:1 or 1:1), got '" + text + "'");
  }
}

// The formula's parameters from the options (--cmc for cmc, --kl/--kc/--kh for cie2000).
DeltaEParameters difference_parameters(const DeltaEOptions& o, DeltaEMethod method) {
  DeltaEParameters p;
  if (method == DeltaEMethod::CMC) std::tie(p.l, p.c) = parse_cmc(o.cmc);
  p.k_L = o.k_L;
  p.k_C = o.k_C;
  p.k_H = o.k_H;
  return p;
}

// For each test sample (in the test file's order), the index of its reference sample.
std::vector<std::size_t> matched_references(const DeltaEOptions& o, const MultiSpectralDistributions& reference,
                                            const MultiSpectralDistributions& test) {
  const bool by_order = o.match == "order" || (o.match == "auto" && (unnamed(reference) || unnamed(test)));
  std::vector<std::size_t> indices;
  if (by_order) {
    if (reference.channel_count() != test.channel_count())
      throw InvalidArgument(fmt::format("matching by order: {} has {} samples, {} has {}", o.reference,
                                        reference.channel_count(), o.test, test.channel_count()));
    for (std::size_t i = 0; i < test.channel_count(); ++i) indices.push_back(i);
    return indices;
  }
  std::map<std::string, std::size_t, std::less<>> by_name;
  for (std::size_t i = 0; i < reference.channel_count(); ++i)
    if (!by_name.emplace(reference.labels()[i], i).second)
      throw InvalidArgument(o.reference + ": sample '" + reference.labels()[i] +
                            "' appears twice; matching by name needs unique names (or use --match order)");
  std::vector<bool> used(reference.channel_count(), false);
  for (const auto& name : test.labels()) {
    const auto it = by_name.find(name);
    if (it == by_name.end())
      throw InvalidArgument(o.test + ": sample '" + name + "' is not in " + o.reference + " (or use --match order)");
    if (used[it->second])
      throw InvalidArgument(o.test + ": sample '" + name + "' appears twice; matching by name needs unique names");
    used[it->second] = true;
    indices.push_back(it->second);
  }
  for (std::size_t i = 0; i < used.size(); ++i)
    if (!used[i])
      throw InvalidArgument(o.reference + ": sample '" + reference.labels()[i] + "' is not in " + o.test +
                            " (or use --match order)");
  return indices;
}

// The names of the three terms as the formula defines them.
std::array<std::string, 3> term_names(DeltaEMethod method) {
  if (method == DeltaEMethod::CIE2000) return {"dL_prime", "dC_prime", "dH_prime"};
  return {"dL", "dC", "dH"};
}


}  // namespace

Command add_delta_e_command(CLI::App& app) {
  auto o = std::make_shared<DeltaEOptions>();
  auto* sub = app.add_subcommand("delta-e", "Colour differences between two sets of measured spectra");
  add_colour_options(*sub, o->colour, "--tristimulus-method");
  sub->add_option("--test-illuminant", o->test_illuminant,
                  "The test set under this illuminant instead (e.g. the same samples under another light)");
  sub->add_option("--match", o->match, "auto (by name when both sets have names), name or order")
      ->check(CLI::IsMember({"auto", "name", "order"}))
      ->capture_default_str();
  sub->add_option("--method", o->formula, "Colour difference: cie2000, cie1994, cie1976 or cmc (any case)")
      ->transform(CLI::Validator(
          [](std::string& name) {  // to the canonical name, or the library's message naming the nearest
            try {
              name = to_string(parse_delta_E_method(name));
              return std::string();
            } catch (const InvalidArgument& e) {
              return std::string(e.what());
            }
          },
          "METHOD"))
      ->capture_default_str();
  sub->add_option("--cmc", o->cmc, "CMC l:c (2:1 acceptability, 1:1 perceptibility)")->capture_default_str();
  sub->add_option("--kl", o->k_L, "CIEDE2000 k_L")->check(CLI::PositiveNumber)->capture_default_str();
  sub->add_option("--kc", o->k_C, "CIEDE2000 k_C")->check(CLI::PositiveNumber)->capture_default_str();
  sub->add_option("--kh", o->k_H, "CIEDE2000 k_H")->check(CLI::PositiveNumber)->capture_default_str();
  sub->add_option("--fail-above", o->fail_above, "Exit with status 3 when any sample's dE exceeds this")
      ->check(CLI::NonNegativeNumber);
  sub->add_option("--format", o->format, "csv or json")->check(CLI::IsMember({"csv", "json"}))->capture_default_str();
  sub->add_option("-o,--output", o->output, "Write to this file (atomically; '-' or none: standard output)");
  sub->add_option("REFERENCE", o->reference, "Reference spectra (file, '-' or built-in set)")->required();
  sub->add_option("TEST", o->test, "Test spectra (file, '-' or built-in set)")->required();
  return {sub, [o](std::ostream& out, std::ostream& err) {
            check_output_file("-o", o->output.empty() ? "-" : o->output);
            const DeltaEMethod method = parse_delta_E_method(o->formula);
            o->formula = to_string(method);
            if (o->colour.illuminants.size() != 1)
              throw InvalidArgument("delta-e: --illuminant takes one illuminant (use --test-illuminant for the test set's)");
            const DeltaEParameters parameters = difference_parameters(*o, method);
            const ColourSettings settings = colour_settings(o->colour);
            InputDiagnostics diagnostics;
            const auto light = load_illuminants(o->colour, diagnostics).front();
            const SpectralDistribution test_light =
                o->test_illuminant.empty() ? light.sd
                                           : load_illuminant(o->test_illuminant, o->colour.illuminant_column, &diagnostics);
            const SampleReading reading = sample_reading(o->colour);
            const auto reference = load_samples({o->reference}, reading, diagnostics);
            const auto test = load_samples({o->test}, reading, diagnostics);
            note_range_extension(reference, o->reference, settings, diagnostics);
            note_range_extension(test, o->test, settings, diagnostics);
            print_diagnostics(err, diagnostics);
            const auto indices = matched_references(*o, reference, test);

            const auto reference_colours = ColourCalculator(light.sd, settings).colours(reference);
            const auto test_colours = ColourCalculator(test_light, settings).colours(test);
            std::vector<SampleDifference> rows;
            std::vector<double> delta_E;
            for (std::size_t i = 0; i < test_colours.size(); ++i) {
              rows.push_back({test_colours[i].sample,
                              delta_E_terms(method, reference_colours[indices[i]].Lab, test_colours[i].Lab, parameters)});
              delta_E.push_back(rows.back().terms.delta_E);
            }
            const ErrorStatistics summary = error_statistics(delta_E);
            const auto worst = std::max_element(rows.begin(), rows.end(), [](const auto& a, const auto& b) {
              return a.terms.delta_E < b.terms.delta_E;
            });
            const auto names = term_names(method);

            std::string text;
            if (o->format == "json") {
              using nlohmann::json;
              json samples = json::array();
              for (const auto& row : rows)
                samples.push_back({{"sample", row.sample},
                                   {"dE", row.terms.delta_E},
                                   {names[0], row.terms.delta_L},
                                   {names[1], row.terms.delta_C},
                                   {names[2], row.terms.delta_H}});
              json settings_json{{"method", o->formula},
                                 {"illuminant", light.name},
                                 {"test_illuminant", o->test_illuminant.empty() ? light.name : o->test_illuminant},
                                 {"observer", to_string(settings.observer)},
                                 {"tristimulus_method", to_string(settings.method)},
                                 {"interval_nm", settings.shape.interval_nm},
                                 {"range_nm", {settings.shape.start_nm, settings.shape.end_nm}},
                                 {"match", o->match},
                                 {"reference", o->reference},
                                 {"test", o->test}};
              if (method == DeltaEMethod::CMC) settings_json["cmc"] = o->cmc;
              if (method == DeltaEMethod::CIE2000) settings_json["k_L_k_C_k_H"] = {o->k_L, o->k_C, o->k_H};
              text = json{{"settings", settings_json},
                          {"samples", samples},
                          {"summary",
                           {{"count", summary.count},
                            {"mean", summary.mean},
                            {"median", summary.median},
                            {"p95", summary.p95},
                            {"max", summary.max},
                            {"worst", worst->sample}}}}
                         .dump(2) +
                     "\n";
            } else {
              text = fmt::format("# reference: {}\n# test: {}\n# method: {}\n", o->reference, o->test, o->formula) +
                     settings_comment_lines(o->colour, settings);
              if (!o->test_illuminant.empty()) text += "# test_illuminant: " + o->test_illuminant + "\n";
              text += fmt::format("sample,dE,{},{},{}\n", names[0], names[1], names[2]);
              for (const auto& row : rows)
                text += fmt::format("{},{},{},{},{}\n", csv_field(row.sample), csv_number(row.terms.delta_E),
                                    csv_number(row.terms.delta_L), csv_number(row.terms.delta_C),
                                    csv_number(row.terms.delta_H));
            }
            write_text_output(o->output, text, out);
            err << fmt::format("specshade: delta-e ({}): {} samples, mean {:.4f}, median {:.4f}, p95 {:.4f}, max {:.4f} ({})\n",
                               o->formula, summary.count, summary.mean, summary.median, summary.p95, summary.max,
                               worst->sample);
            if (o->fail_above >= 0) {
              const auto above = std::count_if(delta_E.begin(), delta_E.end(), [&](double d) { return d > o->fail_above; });
              if (above > 0)
                throw LimitExceeded(fmt::format("delta-e: {} of {} samples above --fail-above {:g} (max {:.4f}, {})", above,
                                                delta_E.size(), o->fail_above, summary.max, worst->sample));
            }
          }};
}

}  // namespace specshade::cli
