// The datasets embedded in the library are byte-for-byte the files in data/, and each parses
// to the numbers its source publishes.
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "file_contents.hpp"
#include "spectral/cmfs.hpp"
#include "spectral/datasets.hpp"
#include "spectral/errors.hpp"

namespace specshade {
namespace {

using test_support::file_contents;
TEST(Datasets, EmbeddedEqualsFilesInData) {
  const std::filesystem::path data = std::filesystem::path(SPECSHADE_SOURCE_DIR) / "data";
  std::size_t on_disk = 0;
  for (const auto& entry : std::filesystem::recursive_directory_iterator(data)) {
    if (entry.path().extension() != ".csv") continue;
    ++on_disk;
    const std::string relative = std::filesystem::relative(entry.path(), data).generic_string();
    EXPECT_EQ(dataset_text(relative), file_contents(entry.path())) << relative;
  }
  EXPECT_EQ(data_file_paths().size(), on_disk);
  EXPECT_GT(on_disk, 40u);
}

// The datasets are the embedded files but the Jakob & Hanika coefficient tables, which the
// upsampling reads (spectral/upsampling/jakob2019_table_file.hpp).
TEST(Datasets, CoefficientTablesAreNotSpectralDatasets) {
  const std::vector<std::string> datasets = dataset_paths();
  std::size_t tables = 0;
  for (const std::string& path : data_file_paths()) {
    const bool table = dataset_text(path).find("\n# kind: jakob2019-coefficients\n") != std::string_view::npos;
    tables += table ? 1 : 0;
    EXPECT_EQ(std::find(datasets.begin(), datasets.end(), path) == datasets.end(), table) << path;
  }
  EXPECT_GE(tables, 1u);  // the sRGB table at least
  EXPECT_EQ(datasets.size() + tables, data_file_paths().size());
}

TEST(Datasets, EveryDatasetParsesAndCitesItsSource) {
  for (const auto& path : dataset_paths()) {
    const SpectralTable& table = dataset(path);
    EXPECT_GE(table.distributions.size(), 10u) << path;  // Smits (1999) has 10 bins
    EXPECT_TRUE(table.metadata_value("citation").has_value()) << path;
    EXPECT_TRUE(table.metadata_value("licence").has_value()) << path;
    EXPECT_TRUE(table.metadata_value("kind").has_value()) << path;
  }
}

TEST(Datasets, UnknownPathIsAnError) { EXPECT_THROW(dataset("cmfs/nope.csv"), InvalidArgument); }

// Column sums against the CIE's published validation sums ("sumOfColumns" in the metadata of
// CIE datasets 10.25039/CIE.DS.xvudnb9b and .sqksu2n5, as listed in the data provenance).
TEST(Datasets, ObserverColumnSumsEqualCIEValidationSums) {
  const auto& cie1931 = cmfs_XYZ(Observer::CIE1931_2deg).values();
  EXPECT_NEAR(cie1931.col(0).sum(), 106.865469489595, 1e-9);
  EXPECT_NEAR(cie1931.col(1).sum(), 106.8569171011719, 1e-9);
  EXPECT_NEAR(cie1931.col(2).sum(), 106.892251278636, 1e-9);
  const auto& cie1964 = cmfs_XYZ(Observer::CIE1964_10deg).values();
  EXPECT_NEAR(cie1964.col(0).sum(), 116.648519508908, 1e-9);
  EXPECT_NEAR(cie1964.col(1).sum(), 116.661877102312, 1e-9);
  EXPECT_NEAR(cie1964.col(2).sum(), 116.673980514647, 1e-9);
  // CIE 1931 RGB: equal areas (equal-energy white has R = G = B), to the 5 decimals printed.
  const auto& rgb = cmfs_CIE1931_RGB().values();
  EXPECT_NEAR(rgb.col(0).sum(), 3.78276, 1e-9);
  EXPECT_NEAR(rgb.col(1).sum(), 3.78202, 1e-9);
  EXPECT_NEAR(rgb.col(2).sum(), 3.78200, 1e-9);
}

TEST(Datasets, DaylightBasisSumsEqualCIEValidationSums) {
  // CIE 015:2018 Table 6 validation sums 8715.51, 890.13, 374.95 (CIE.DS.w7zunnny).
  const auto& basis = dataset("illuminants/cie_daylight_components.csv").distributions.values();
  EXPECT_NEAR(basis.col(0).sum(), 8715.51, 1e-6);
  EXPECT_NEAR(basis.col(1).sum(), 890.13, 1e-6);
  EXPECT_NEAR(basis.col(2).sum(), 374.95, 1e-6);
}

}  // namespace
}  // namespace specshade
