#pragma once
// The Jakob & Hanika (2019) coefficient tables of jakob2019.hpp as data files, fitted once and
// shipped in data/ (embedded in the library like every data/ file: spectral/datasets.hpp),
// as pbrt-v4 ships its rgbspectrum tables, instead of fitted in every process that upsamples
// (about 1 s per space in Release, minutes under the sanitizers).
//
//   data/upsampling/jakob2019_<space>.csv, made (then embedded by a rebuild) with
//   specshade upsample --write-jakob-table <space> data/upsampling/jakob2019_<space>.csv
//
// The file is a CSV in the format of data/ (data/README.md): '# key: value' lines — title,
// kind (jakob2019-coefficients), citation, licence, command (the one above), and the fit's
// settings space, resolution, infrared_weight and max_node_delta_E76 — then the header
// l,k,j,i,c0,c1,c2 and one row per node in the order of Jakob2019Table::node() (l, k, j, i,
// i fastest): block l (the largest component: 0 R, 1 G, 2 B), brightness node k, the nodes j
// and i of the third and second components, and the coefficients c0, c1, c2 of R(λ) written
// with 17 significant digits, so that the table read is the table fitted, bit for bit.

#include <array>
#include <optional>
#include <string>
#include <string_view>

#include "spectral/upsampling/jakob2019.hpp"
#include "spectral/upsampling/upsampling_space.hpp"

namespace specshade {

// The file of space's table, relative to data/: "upsampling/jakob2019_srgb.csv".
std::string jakob2019_table_path(std::string_view space);

// The command that makes that file, run in the source tree.
std::string jakob2019_table_command(std::string_view space);

// The text of the file of table.
std::string jakob2019_table_text(const Jakob2019Table& table);

// The table in text (a file written by jakob2019_table_text), which must have been fitted for
// space with options. Throws ParseError(source, line, what was expected).
Jakob2019Table read_jakob2019_table(std::string_view text, const std::string& source, const UpsamplingSpace& space,
                                    const Jakob2019Options& options = {});

// The spaces whose tables ship in data/upsampling/. Each file is about 830 KB of text, so only
// sRGB's, the space of scene materials and assets, ships; another space's table is fitted on
// first use (1-2 s) unless its file is made with the command above and the library rebuilt.
inline constexpr std::array<std::string_view, 1> kShippedJakob2019Tables{"srgb"};

// The table of space with the default options, from its file in this build's data/; nullopt
// when there is none for a space not in kShippedJakob2019Tables. Throws InvalidArgument naming
// the file and the command that makes it when a shipped table's file is missing, and
// ParseError when the file is malformed or was fitted with other settings.
std::optional<Jakob2019Table> shipped_jakob2019_table(const UpsamplingSpace& space);

}  // namespace specshade
