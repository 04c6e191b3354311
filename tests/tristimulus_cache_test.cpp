// The cache of tristimulus weights (spectral/tristimulus_cache.hpp) and the packed conversion
// beside it (XYZ_from_packed): results equal to msds_to_XYZ to the last bit, the key's every
// field, the LRU bound, concurrent look-ups, and the errors.
#include <gtest/gtest.h>

#include <random>
#include <thread>

#include "colorchecker.hpp"
#include "spectral/datasets.hpp"
#include "spectral/errors.hpp"
#include "spectral/illuminants.hpp"
#include "spectral/sample_sets.hpp"
#include "spectral/tristimulus.hpp"
#include "spectral/tristimulus_cache.hpp"

namespace specshade {
namespace {

using test_support::colorchecker;
TristimulusWeightsKey colorchecker_key() {
  TristimulusWeightsKey key;  // D65, CIE 1931 2°, ASTM E308, 360-780 nm at 5 nm: `specshade colour`
  key.illuminant_name = "D65";
  key.sample_wavelengths_nm = colorchecker().wavelengths_nm();
  return key;
}

// The spectra of samples one after another (C order: samples x bands).
std::vector<double> packed(const MultiSpectralDistributions& samples) {
  const Eigen::MatrixXd& v = samples.values();  // bands x samples, column-major: already packed
  return {v.data(), v.data() + v.size()};
}

TEST(TristimulusCache, ConversionEqualsMsdsToXYZToTheLastBit) {
  // The ColorChecker is tabulated at 380-730 nm by 10 nm: the weights are moved onto it.
  const auto& cc = colorchecker();
  const auto d65 = illuminant("D65");
  const Eigen::Matrix3Xd expected =
      msds_to_XYZ(cc, tristimulus_weights(Observer::CIE1931_2deg, &d65, TristimulusMethod::ASTME308, {360, 780, 5}));
  TristimulusWeightsCache cache(4);
  const auto weights = cache.get(colorchecker_key());
  EXPECT_EQ(weights->wavelengths_nm, cc.wavelengths_nm());
  const std::vector<double> values = packed(cc);
  std::vector<double> XYZ(3 * cc.channel_count());
  XYZ_from_packed(std::span<const double>(values), *weights, XYZ);
  for (Eigen::Index i = 0; i < expected.cols(); ++i)
    for (int j = 0; j < 3; ++j) EXPECT_EQ(XYZ[static_cast<std::size_t>(3 * i + j)], expected(j, i)) << i << " " << j;
  // The same through the uncached builder and through XYZ_from_sampled.
  EXPECT_EQ(build_tristimulus_weights(colorchecker_key()).matrix, weights->matrix);
  EXPECT_EQ(XYZ_from_sampled(cc.values(), *weights), expected);
}

TEST(TristimulusCache, HitsReturnTheSameEntryAndEveryFieldIsPartOfTheKey) {
  TristimulusWeightsCache cache(16);
  const TristimulusWeightsKey base = colorchecker_key();
  const auto first = cache.get(base);
  EXPECT_EQ(cache.get(base).get(), first.get());
  EXPECT_EQ(cache.statistics().hits, 1u);
  EXPECT_EQ(cache.statistics().misses, 1u);

  std::vector<TristimulusWeightsKey> variants(8, base);
  variants[0].illuminant_name = "A";
  variants[1].observer = Observer::CIE1964_10deg;
  variants[2].method = TristimulusMethod::Integration;
  variants[3].shape = {380, 780, 5};
  variants[4].sample_wavelengths_nm.clear();  // on the shape itself
  variants[5].sample_interpolation = Interpolation::Linear;
  variants[6].illuminant_spd = illuminant("D65");  // the same light given as values
  variants[7].illuminant_name.clear();             // emissive
  for (std::size_t i = 0; i < variants.size(); ++i) {
    EXPECT_FALSE(variants[i] == base) << i;
    const auto w = cache.get(variants[i]);
    EXPECT_NE(w.get(), first.get()) << i;
    // Every variant changes the weights but two: ASTM E308 at 5 nm sums the 1 nm tables
    // sub-sampled, which is the integration (tristimulus.hpp), and the illuminant given by
    // its values is the named one.
    if (i != 2 && i != 6) {
      EXPECT_FALSE(w->wavelengths_nm == first->wavelengths_nm && w->matrix == first->matrix) << i;
    }
  }
  EXPECT_EQ(cache.get(variants[2])->matrix, first->matrix);
  EXPECT_EQ(cache.get(variants[6])->matrix, first->matrix);
  EXPECT_EQ(cache.statistics().misses, 1u + variants.size());
  EXPECT_EQ(cache.statistics().size, 1u + variants.size());
}

TEST(TristimulusCache, DropsTheLeastRecentlyUsedBeyondItsCapacity) {
  TristimulusWeightsCache cache(2);
  TristimulusWeightsKey a = colorchecker_key(), b = a, c = a;
  b.illuminant_name = "A";
  c.illuminant_name = "F11";
  cache.get(a);
  cache.get(b);
  cache.get(a);  // a is now the most recent: c replaces b
  cache.get(c);
  EXPECT_EQ(cache.statistics().size, 2u);
  const auto misses = cache.statistics().misses;
  cache.get(a);
  cache.get(c);
  EXPECT_EQ(cache.statistics().misses, misses);
  cache.get(b);
  EXPECT_EQ(cache.statistics().misses, misses + 1);
  cache.clear();
  EXPECT_EQ(cache.statistics().size, 0u);
}

TEST(TristimulusCache, ConcurrentLookUpsAgree) {
  TristimulusWeightsCache cache(3);
  const char* lights[] = {"D65", "A", "F2", "F11", "D50"};
  std::vector<Eigen::Matrix3Xd> expected;
  for (const char* light : lights) {
    TristimulusWeightsKey key = colorchecker_key();
    key.illuminant_name = light;
    expected.push_back(build_tristimulus_weights(key).matrix);
  }
  std::vector<int> wrong(4, 0);
  std::vector<std::thread> threads;
  for (int t = 0; t < 4; ++t)
    threads.emplace_back([&, t] {
      for (int i = 0; i < 200; ++i) {
        const std::size_t k = static_cast<std::size_t>(i * (t + 1)) % 5;
        TristimulusWeightsKey key = colorchecker_key();
        key.illuminant_name = lights[k];
        if (cache.get(key)->matrix != expected[k]) ++wrong[static_cast<std::size_t>(t)];
      }
    });
  for (auto& thread : threads) thread.join();
  for (int w : wrong) EXPECT_EQ(w, 0);
  EXPECT_LE(cache.statistics().size, 3u);
  EXPECT_EQ(cache.statistics().hits + cache.statistics().misses, 800u);
}

TEST(TristimulusCache, FailuresAreThrownAndNotCached) {
  TristimulusWeightsCache cache;
  TristimulusWeightsKey key = colorchecker_key();
  key.illuminant_name = "D56";
  EXPECT_THROW(cache.get(key), InvalidArgument);
  key = colorchecker_key();
  key.sample_wavelengths_nm = {400, 500, 450};
  try {
    cache.get(key);
    ADD_FAILURE() << "no exception";
  } catch (const InvalidArgument& e) {
    EXPECT_NE(std::string(e.what()).find("strictly increasing"), std::string::npos) << e.what();
  }
  EXPECT_EQ(cache.statistics().size, 0u);
}

// A spectrum's XYZ is the same alone, in a batch, as float or as its float values widened,
// whatever block of the packed loop it falls in.
TEST(XYZFromPacked, FloatIsWidenedAndBlocksDoNotChangeTheResult) {
  const auto d65 = illuminant("D65");
  const auto weights = tristimulus_weights(Observer::CIE1931_2deg, &d65, TristimulusMethod::ASTME308, {380, 780, 5});
  const std::size_t bands = weights.wavelengths_nm.size(), count = 1500;  // crosses several blocks
  std::mt19937 rng(7);
  std::uniform_real_distribution<float> u(0.0f, 1.0f);
  std::vector<float> single(bands * count);
  for (float& v : single) v = u(rng);
  const std::vector<double> widened(single.begin(), single.end());
  std::vector<double> from_float(3 * count), from_double(3 * count);
  XYZ_from_packed(std::span<const float>(single), weights, from_float);
  XYZ_from_packed(std::span<const double>(widened), weights, from_double);
  EXPECT_EQ(from_float, from_double);
  for (std::size_t i : {std::size_t{0}, std::size_t{511}, std::size_t{512}, std::size_t{1499}}) {
    std::vector<double> alone(3);
    XYZ_from_packed(std::span<const double>(widened).subspan(i * bands, bands), weights, alone);
    for (std::size_t j = 0; j < 3; ++j) EXPECT_EQ(alone[j], from_double[3 * i + j]) << i;
  }
  std::vector<double> XYZ(3);
  EXPECT_THROW(XYZ_from_packed(std::span<const double>(widened).first(bands + 1), weights, XYZ), InvalidArgument);
  EXPECT_THROW(XYZ_from_packed(std::span<const double>(widened).first(2 * bands), weights, XYZ), InvalidArgument);
  std::vector<double> bad(widened.begin(), widened.begin() + static_cast<std::ptrdiff_t>(bands));
  bad[3] = std::nan("");
  EXPECT_THROW(XYZ_from_packed(std::span<const double>(bad), weights, XYZ), InvalidArgument);
}

}  // namespace
}  // namespace specshade
