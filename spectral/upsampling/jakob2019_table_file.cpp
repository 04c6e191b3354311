#include "spectral/upsampling/jakob2019_table_file.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <array>
#include <iterator>
#include <map>
#include <optional>
#include <vector>

#include "spectral/datasets.hpp"
#include "spectral/errors.hpp"
#include "spectral/io/delimited_text.hpp"
#include "spectral/io/text_input.hpp"

namespace specshade {

namespace {

constexpr std::string_view kKind = "jakob2019-coefficients";
constexpr std::array<std::string_view, 7> kColumns{"l", "k", "j", "i", "c0", "c1", "c2"};

// The white the space integrates against (upsampling_space.hpp), for the file's licence line.
std::string white_source(const UpsamplingSpace& space) {
  return space.name == "acescg" ? "the CIE daylight components S0, S1, S2 (CIE 015:2018 Table 6)"
                                : "CIE illuminant D65 (ISO/CIE 11664-2)";
}

std::string header_columns() {
  std::string line;
  for (const std::string_view column : kColumns) line.append(line.empty() ? "" : ",").append(column);
  return line;
}

}  // namespace

std::string jakob2019_table_path(std::string_view space) { return fmt::format("upsampling/jakob2019_{}.csv", space); }

std::string jakob2019_table_command(std::string_view space) {
  return fmt::format("specshade upsample --write-jakob-table {} data/{}", space, jakob2019_table_path(space));
}

std::string jakob2019_table_text(const Jakob2019Table& table) {
  const UpsamplingSpace& space = table.space();
  const Jakob2019Options& options = table.options();
  const int res = options.resolution;
  std::string text;
  text.reserve(static_cast<std::size_t>(3 * res * res * res) * 72 + 2048);
  auto out = std::back_inserter(text);
  fmt::format_to(out,
                 "# title: Jakob & Hanika (2019) coefficient table of linear RGB in {}: R(lambda) = S(c0 t^2 + c1 t + "
                 "c2), t = (lambda - 360 nm) / 470 nm, at 3 x {}^3 nodes (block l = the largest component, "
                 "brightness k, other components j and i)\n",
                 space.name, res);
  fmt::format_to(out, "# kind: {}\n", kKind);
  fmt::format_to(out,
                 "# citation: W. Jakob and J. Hanika (2019), A Low-Dimensional Function Space for Efficient Spectral "
                 "Upsampling, Computer Graphics Forum 38(2), 147-155, doi:10.1111/cgf.13626; fitted by specshade "
                 "(spectral/upsampling/jakob2019.hpp: Levenberg-Marquardt in CIELAB by continuation, with the "
                 "infrared regulariser)\n");
  fmt::format_to(out,
                 "# licence: computed by specshade from the CIE 1931 2 degree observer and {} in data/ (CC BY-SA "
                 "4.0, (c) CIE Vienna)\n",
                 white_source(space));
  fmt::format_to(out, "# command: {}\n", jakob2019_table_command(space.name));
  fmt::format_to(out, "# space: {}\n", space.name);
  fmt::format_to(out, "# resolution: {}\n", res);
  fmt::format_to(out, "# infrared_weight: {:.17g}\n", options.infrared_weight);
  fmt::format_to(out, "# max_node_delta_E76: {:.17g}\n", table.max_node_delta_E76());
  fmt::format_to(out, "{}\n", header_columns());
  for (int l = 0; l < 3; ++l)
    for (int k = 0; k < res; ++k)
      for (int j = 0; j < res; ++j)
        for (int i = 0; i < res; ++i) {
          const Eigen::Vector3d c = table.node(l, k, j, i);
          fmt::format_to(out, "{},{},{},{},{:.17g},{:.17g},{:.17g}\n", l, k, j, i, c[0], c[1], c[2]);
        }
  return text;
}

Jakob2019Table read_jakob2019_table(std::string_view text, const std::string& source, const UpsamplingSpace& space,
                                    const Jakob2019Options& options) {
  DelimitedTextReader reader(text, ',');
  // The '# key: value' lines, with the line of each.
  std::map<std::string, std::pair<std::string, std::size_t>, std::less<>> keys;
  for (;;) {
    const std::size_t line = reader.mark().line;
    std::string_view comment;
    if (!reader.skip_blank_or_comment_line(comment)) break;
    const std::size_t colon = comment.find(':');
    if (colon != std::string_view::npos)
      keys.emplace(std::string(trim_blanks(comment.substr(0, colon))),
                   std::pair{std::string(trim_blanks(comment.substr(colon + 1))), line});
  }
  const auto expect_key = [&](std::string_view key, const std::string& expected) {
    const auto it = keys.find(key);
    if (it == keys.end())
      throw ParseError(source, 0,
                       fmt::format("no '# {}:' line; expected '# {}: {}' above the header", key, key, expected));
    if (it->second.first != expected)
      throw ParseError(source, it->second.second,
                       fmt::format("{} is '{}'; expected '{}' (the table of {} with this build's settings; make it "
                                   "again with `{}`)",
                                   key, it->second.first, expected, space.name, jakob2019_table_command(space.name)));
  };
  expect_key("kind", std::string(kKind));
  expect_key("space", space.name);
  expect_key("resolution", std::to_string(options.resolution));
  expect_key("infrared_weight", fmt::format("{:.17g}", options.infrared_weight));
  const auto max_error = keys.find("max_node_delta_E76");
  if (max_error == keys.end())
    throw ParseError(source, 0, "no '# max_node_delta_E76:' line; expected the largest node error of the fit");
  const ParsedNumber max_node_delta_E76 = parse_finite_number(max_error->second.first);
  if (!max_node_delta_E76.ok())
    throw ParseError(
        source, max_error->second.second,
        "max_node_delta_E76: " + number_problem_message(max_error->second.first, max_node_delta_E76.problem));

  std::vector<std::string_view> fields;
  if (!reader.next_record(fields, source) || fields != std::vector<std::string_view>(kColumns.begin(), kColumns.end()))
    throw ParseError(source, reader.record_line(), "expected the header '" + header_columns() + "'");

  const int res = options.resolution;
  const std::size_t nodes = static_cast<std::size_t>(3 * res * res * res);
  std::vector<double> coefficients;
  coefficients.reserve(3 * nodes);
  const std::vector<FieldKind> kinds(kColumns.size(), FieldKind::Number);
  std::vector<double> row;
  for (std::size_t node = 0; node < nodes; ++node) {
    // The node this row must be, in the order of Jakob2019Table::node().
    const std::array<double, 4> expected{double(node / (res * res * res)), double(node / (res * res) % res),
                                         double(node / res % res), double(node % res)};
    row.clear();
    if (!reader.next_number_record(kinds, row)) {
      if (reader.at_end())
        throw ParseError(source, reader.record_line(),
                         fmt::format("the table ends after {} of its {} rows (3 x {}^3 nodes)", node, nodes, res));
      reader.next_record(fields, source);
      if (fields.size() != kinds.size())
        throw ParseError(source, reader.record_line(),
                         fmt::format("expected {} fields {}, found {}", kinds.size(), header_columns(), fields.size()));
      for (std::size_t f = 0; f < fields.size(); ++f) {
        const ParsedNumber parsed = parse_finite_number(fields[f]);
        if (!parsed.ok())
          throw ParseError(
              source, reader.record_line(),
              fmt::format("column {}: {}", kColumns[f], number_problem_message(fields[f], parsed.problem)));
        row.push_back(parsed.value);
      }
    }
    if (!std::equal(expected.begin(), expected.end(), row.begin()))
      throw ParseError(source, reader.record_line(),
                       fmt::format("found node l={},k={},j={},i={}; expected l={},k={},j={},i={} (rows in the order "
                                   "l, k, j, i, i fastest)",
                                   row[0], row[1], row[2], row[3], expected[0], expected[1], expected[2], expected[3]));
    coefficients.insert(coefficients.end(), row.begin() + 4, row.end());
  }
  std::string_view comment;
  while (reader.skip_blank_or_comment_line(comment)) {
  }
  if (!reader.at_end())
    throw ParseError(source, reader.mark().line,
                     fmt::format("more rows than the {} of 3 x {}^3 nodes; expected the end of the file", nodes, res));
  return Jakob2019Table(space, options, std::move(coefficients), max_node_delta_E76.value);
}

std::optional<Jakob2019Table> shipped_jakob2019_table(const UpsamplingSpace& space) {
  const std::string path = jakob2019_table_path(space.name);
  const std::vector<std::string> files = data_file_paths();
  if (std::find(files.begin(), files.end(), path) == files.end()) {
    if (std::find(kShippedJakob2019Tables.begin(), kShippedJakob2019Tables.end(), space.name) ==
        kShippedJakob2019Tables.end())
      return std::nullopt;
    throw InvalidArgument(fmt::format("jakob2019: data/{} (the coefficient table of {}) is not in this build; make it "
                                      "with `{}` in the source tree and rebuild",
                                      path, space.name, jakob2019_table_command(space.name)));
  }
  return read_jakob2019_table(dataset_text(path), "data/" + path, space);
}

}  // namespace specshade
