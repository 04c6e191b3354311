#include "spectral/tristimulus_cache.hpp"

#include <algorithm>
#include <bit>

#include "spectral/illuminants.hpp"

namespace specshade {

namespace {

// FNV-1a over the key's 64-bit words (one multiplication a word: the look-up of an 81-band
// key costs ~0.1 µs): wavelengths and values by their bit patterns, so that equal keys
// (operator== compares doubles exactly) hash equally. -0.0 == 0.0 but hashes apart; a
// wavelength or value of -0.0 then only costs a second entry.
class Hasher {
 public:
  void add(std::uint64_t v) {
    h_ ^= v;
    h_ *= 0x100000001b3ull;
    h_ ^= h_ >> 29;  // the high bits of v reach the low bits the entries compare first
  }
  void add(double v) { add(std::bit_cast<std::uint64_t>(v)); }
  void add(const std::vector<double>& v) {
    add(static_cast<std::uint64_t>(v.size()));
    for (double x : v) add(x);
  }
  void add(const std::string& s) {
    add(static_cast<std::uint64_t>(s.size()));
    for (unsigned char c : s) {
      h_ ^= c;
      h_ *= 0x100000001b3ull;
    }
  }
  std::size_t value() const { return static_cast<std::size_t>(h_); }

 private:
  std::uint64_t h_ = 0xcbf29ce484222325ull;
};

std::size_t hash_of(const TristimulusWeightsKey& key) {
  Hasher h;
  h.add(static_cast<std::uint64_t>(key.observer));
  h.add(static_cast<std::uint64_t>(key.method));
  h.add(key.shape.start_nm);
  h.add(key.shape.end_nm);
  h.add(key.shape.interval_nm);
  if (key.illuminant_spd) {
    h.add(std::uint64_t{1});
    h.add(key.illuminant_spd->wavelengths_nm());
    h.add(key.illuminant_spd->values());
    h.add(static_cast<std::uint64_t>(key.illuminant_spd->interpolation()));
    h.add(static_cast<std::uint64_t>(key.illuminant_spd->extrapolation()));
  } else {
    h.add(key.illuminant_name);
  }
  h.add(key.sample_wavelengths_nm);
  h.add(static_cast<std::uint64_t>(key.sample_interpolation));
  h.add(static_cast<std::uint64_t>(key.sample_extrapolation));
  return h.value();
}

bool same_spd(const SpectralDistribution& a, const SpectralDistribution& b) {
  return a.wavelengths_nm() == b.wavelengths_nm() && a.values() == b.values() && a.interpolation() == b.interpolation() &&
         a.extrapolation() == b.extrapolation();
}

}  // namespace

bool operator==(const TristimulusWeightsKey& a, const TristimulusWeightsKey& b) {
  if (a.observer != b.observer || a.method != b.method || a.shape.start_nm != b.shape.start_nm ||
      a.shape.end_nm != b.shape.end_nm || a.shape.interval_nm != b.shape.interval_nm ||
      a.sample_interpolation != b.sample_interpolation || a.sample_extrapolation != b.sample_extrapolation ||
      a.illuminant_spd.has_value() != b.illuminant_spd.has_value() || a.sample_wavelengths_nm != b.sample_wavelengths_nm)
    return false;
  if (a.illuminant_spd) return same_spd(*a.illuminant_spd, *b.illuminant_spd);
  return a.illuminant_name == b.illuminant_name;
}

TristimulusWeights build_tristimulus_weights(const TristimulusWeightsKey& key) {
  std::optional<SpectralDistribution> named;
  const SpectralDistribution* light = nullptr;
  if (key.illuminant_spd) {
    light = &*key.illuminant_spd;
  } else if (!key.illuminant_name.empty()) {
    named = illuminant(key.illuminant_name);
    light = &*named;
  }
  TristimulusWeights weights = tristimulus_weights(key.observer, light, key.method, key.shape);
  if (key.sample_wavelengths_nm.empty()) return weights;
  return tristimulus_weights_on(weights, key.sample_wavelengths_nm, key.sample_interpolation, key.sample_extrapolation);
}

TristimulusWeightsCache::TristimulusWeightsCache(std::size_t capacity) : capacity_(std::max<std::size_t>(capacity, 1)) {}

std::shared_ptr<const TristimulusWeights> TristimulusWeightsCache::get(const TristimulusWeightsKey& key) {
  const std::size_t hash = hash_of(key);
  {
    const std::lock_guard lock(mutex_);
    for (Entry& e : entries_)
      if (e.hash == hash && e.key == key) {
        e.last_used = ++clock_;
        ++hits_;
        return e.weights;
      }
    ++misses_;
  }
  auto built = std::make_shared<const TristimulusWeights>(build_tristimulus_weights(key));
  const std::lock_guard lock(mutex_);
  for (Entry& e : entries_)  // another thread built the same meanwhile
    if (e.hash == hash && e.key == key) {
      e.last_used = ++clock_;
      return e.weights;
    }
  if (entries_.size() >= capacity_) {
    const auto oldest = std::min_element(entries_.begin(), entries_.end(),
                                         [](const Entry& a, const Entry& b) { return a.last_used < b.last_used; });
    entries_.erase(oldest);
  }
  entries_.push_back({hash, key, built, ++clock_});
  return built;
}

TristimulusWeightsCache::Statistics TristimulusWeightsCache::statistics() const {
  const std::lock_guard lock(mutex_);
  return {hits_, misses_, entries_.size(), capacity_};
}

void TristimulusWeightsCache::clear() {
  const std::lock_guard lock(mutex_);
  entries_.clear();
}

TristimulusWeightsCache& tristimulus_weights_cache() {
  static TristimulusWeightsCache cache;
  return cache;
}

}  // namespace specshade
