// libFuzzer harness: CxF3 XML (spectral/io/cxf_reader.hpp, read_cxf_text), and the
// dispatcher's test for a CxF root element on the same bytes.
#include "fuzz_common.hpp"
#include "spectral/io/cxf_reader.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string_view text = specshade_fuzz::as_text(data, size);
  (void)specshade::has_cxf_root_element(text);
  specshade_fuzz::run_parser([&] { specshade_fuzz::touch(specshade::read_cxf_text(text, "fuzz.cxf")); });
  return 0;
}
