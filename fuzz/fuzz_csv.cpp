// libFuzzer harness: spectral CSV text (spectral/io/csv_reader.hpp, read_spectral_csv_text).
#include "fuzz_common.hpp"
#include "spectral/io/csv_reader.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  specshade_fuzz::run_parser([&] {
    specshade_fuzz::touch(specshade::read_spectral_csv_text(specshade_fuzz::as_text(data, size), "fuzz.csv"));
  });
  return 0;
}
