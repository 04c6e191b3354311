#pragma once
// Registry of the datasets shipped in data/ (embedded in the library at build time, so
// nothing depends on the working directory). Each is parsed once, on first use, by the same
// CSV reader that reads users' files.

#include <string>
#include <string_view>
#include <vector>

#include "spectral/spectral_table.hpp"

namespace specshade {

// Paths relative to data/ of the spectral datasets, sorted: "cmfs/cie1931_xyz_2deg.csv",
// "metals/Au.csv", ... (every embedded file but the tables of other kinds: the Jakob & Hanika
// coefficient tables, '# kind: jakob2019-coefficients', upsampling/jakob2019_table_file.hpp).
std::vector<std::string> dataset_paths();

// Paths relative to data/ of every embedded file, sorted: the datasets and the other tables.
std::vector<std::string> data_file_paths();

// The bytes of one embedded file. Throws InvalidArgument for an unknown path.
std::string_view dataset_text(std::string_view path);

// The parsed dataset (cached; thread-safe). Throws InvalidArgument for an unknown path.
const SpectralTable& dataset(std::string_view path);

}  // namespace specshade
