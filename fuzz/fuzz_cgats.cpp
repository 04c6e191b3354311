// libFuzzer harness: CGATS.17 text (spectral/io/cgats_reader.hpp, read_cgats_text).
#include "fuzz_common.hpp"
#include "spectral/io/cgats_reader.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  specshade_fuzz::run_parser([&] {
    specshade_fuzz::touch(specshade::read_cgats_text(specshade_fuzz::as_text(data, size), "fuzz.ti3"));
  });
  return 0;
}
