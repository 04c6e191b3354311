// libFuzzer harness: the format dispatcher (spectral/io/spectral_file.hpp, read_spectral_text).
// The source name has the extension .txt, so the format is detected from the content (CSV
// or CGATS); detect_spectral_file_format is also run with the names whose extension decides.
#include "fuzz_common.hpp"
#include "spectral/io/spectral_file.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string_view text = specshade_fuzz::as_text(data, size);
  specshade_fuzz::run_parser([&] {
    for (const char* name : {"a.csv", "a.SP", "a.ti3", "a", "dir.cgats/a"})
      (void)specshade::detect_spectral_file_format(name, text);
  });
  specshade_fuzz::run_parser([&] { specshade_fuzz::touch(specshade::read_spectral_text(text, "fuzz.txt")); });
  return 0;
}
