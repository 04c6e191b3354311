#pragma once
// Tristimulus weights kept between calls: a bounded, thread-safe cache for callers that
// convert a few spectra at a time with settings chosen per call (the Python module's
// spectra_to_XYZ, a service answering requests), where building the weights (about 0.1 ms
// at 5 nm, several ms for ASTM E2022 at 10 and 20 nm) would cost far more than the
// conversion itself (under a microsecond for one 81-band spectrum).
//
// An entry holds the weights of tristimulus_weights() for (observer, illuminant, method,
// shape) moved onto the samples' wavelengths by tristimulus_weights_on(): the matrix
// msds_to_XYZ multiplies by, so a conversion with a cached entry equals msds_to_XYZ (and
// `specshade colour`) to the last bit. Beyond the capacity the least recently used entry is
// dropped; entries are immutable and shared, so a caller holding one is not disturbed.

#include <cstddef>
#include <cstdint>
#include <memory>
#include <mutex>
#include <optional>
#include <string>
#include <vector>

#include "spectral/cmfs.hpp"
#include "spectral/spectral_distribution.hpp"
#include "spectral/spectral_shape.hpp"
#include "spectral/tristimulus.hpp"

namespace specshade {

// Everything the weights depend on.
struct TristimulusWeightsKey {
  Observer observer = Observer::CIE1931_2deg;
  // The illuminant: illuminant_spd when set (compared by wavelengths, values, interpolation
  // and extrapolation; its name is not part of the key), else the named illuminant
  // (illuminant(illuminant_name); compared as spelt, so "d65" and "D65" are two entries with
  // equal weights). Neither (an empty name): emissive samples, no illuminant.
  std::string illuminant_name;
  std::optional<SpectralDistribution> illuminant_spd;
  TristimulusMethod method = TristimulusMethod::ASTME308;
  SpectralShape shape{360.0, 780.0, 5.0};
  // The samples' grid; empty: the shape's own wavelengths.
  std::vector<double> sample_wavelengths_nm;
  Interpolation sample_interpolation = Interpolation::Auto;
  Extrapolation sample_extrapolation = Extrapolation::Constant;
};

bool operator==(const TristimulusWeightsKey& a, const TristimulusWeightsKey& b);

// What the cache builds on a miss, without caching. Throws what illuminant(),
// tristimulus_weights() and tristimulus_weights_on() throw.
TristimulusWeights build_tristimulus_weights(const TristimulusWeightsKey& key);

class TristimulusWeightsCache {
 public:
  static constexpr std::size_t kDefaultCapacity = 32;

  // capacity >= 1 (0 is taken as 1).
  explicit TristimulusWeightsCache(std::size_t capacity = kDefaultCapacity);

  // The weights of key: cached, or built (outside the lock, so that other threads' look-ups
  // go on meanwhile; two threads missing the same key at once both build it and one result
  // is kept). A failed build throws and caches nothing.
  std::shared_ptr<const TristimulusWeights> get(const TristimulusWeightsKey& key);

  struct Statistics {
    std::uint64_t hits = 0, misses = 0;
    std::size_t size = 0, capacity = 0;
  };
  Statistics statistics() const;
  void clear();

 private:
  struct Entry {
    std::size_t hash;
    TristimulusWeightsKey key;
    std::shared_ptr<const TristimulusWeights> weights;
    std::uint64_t last_used;
  };

  mutable std::mutex mutex_;
  std::vector<Entry> entries_;  // a few dozen: a linear scan by hash is faster than a map
  std::size_t capacity_;
  std::uint64_t clock_ = 0;
  std::uint64_t hits_ = 0, misses_ = 0;
};

// The process's cache (kDefaultCapacity entries), shared by every caller that has no reason
// to keep its own.
TristimulusWeightsCache& tristimulus_weights_cache();

}  // namespace specshade
