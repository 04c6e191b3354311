// libFuzzer harness: RGB OpenEXR files (image/exr_io.hpp, read_exr_rgb).
#include "fuzz_exr.hpp"
#include "image/exr_io.hpp"

extern "C" int LLVMFuzzerInitialize(int*, char***) {
  (void)specshade_fuzz::scratch_directory();
  return 0;
}

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string& path = specshade_fuzz::write_input_file(data, size);
  specshade_fuzz::run_parser([&] { (void)specshade::read_exr_rgb(path); });
  return 0;
}
