// libFuzzer harness: ENVI header text (spectral/io/envi_reader.hpp, parse_envi_header). An
// accepted header is checked for consistency: as many wavelengths and band names as bands (or
// none), positive wavelengths, a positive scale factor, a value count that does not overflow.
#include <cmath>

#include "fuzz_common.hpp"
#include "spectral/io/envi_reader.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  specshade_fuzz::run_parser([&] {
    const specshade::EnviHeader h = specshade::parse_envi_header(specshade_fuzz::as_text(data, size), "fuzz.hdr");
    const bool consistent =
        h.samples >= 1 && h.lines >= 1 && h.bands >= 1 && (h.wavelength_nm.empty() || h.wavelength_nm.size() == h.bands) &&
        (h.band_names.empty() || h.band_names.size() == h.bands) &&
        (!h.reflectance_scale_factor || *h.reflectance_scale_factor > 0) &&
        h.value_count() / h.bands / h.lines == h.samples && specshade::envi_value_size(h.data_type) > 0;
    bool wavelengths_ok = true;
    for (double w : h.wavelength_nm) wavelengths_ok = wavelengths_ok && std::isfinite(w) && w > 0;
    if (!consistent || !wavelengths_ok) {
      std::fputs("fuzz harness: accepted an inconsistent ENVI header\n", stderr);
      std::abort();
    }
  });
  return 0;
}
