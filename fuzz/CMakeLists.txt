# libFuzzer harnesses for the parsers (see fuzz/README.md). Clang only.
#
# Configure a separate build directory so that the libraries are instrumented too:
#   CC=clang CXX=clang++ cmake -S . -B build-fuzz -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo \
#     -DCMAKE_CXX_FLAGS_RELWITHDEBINFO="-O1 -gline-tables-only -DNDEBUG" \
#     -DSPECSHADE_BUILD_FUZZERS=ON -DSPECSHADE_BUILD_TESTS=OFF -DSPECSHADE_BUILD_BENCHMARKS=OFF \
#     -DSPECSHADE_BUILD_CLI=OFF \
#     -DCMAKE_CXX_FLAGS="-fsanitize=fuzzer-no-link,address,undefined -fno-sanitize-recover=undefined -fno-omit-frame-pointer"
# (.ci/fuzz does exactly this.)
if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
  message(FATAL_ERROR
    "SPECSHADE_BUILD_FUZZERS needs Clang with libFuzzer (Debian: clang-14 libclang-rt-14-dev); "
    "the C++ compiler is ${CMAKE_CXX_COMPILER_ID} ${CMAKE_CXX_COMPILER}. "
    "Configure a separate build directory with CC=clang CXX=clang++.")
endif()
if(NOT CMAKE_CXX_FLAGS MATCHES "fuzzer-no-link")
  message(WARNING
    "SPECSHADE_BUILD_FUZZERS: CMAKE_CXX_FLAGS lacks -fsanitize=fuzzer-no-link,address,undefined; "
    "the libraries will not be instrumented (no coverage feedback from the parsers).")
endif()

set(SPECSHADE_FUZZ_SANITIZERS -fsanitize=fuzzer,address,undefined -fno-sanitize-recover=undefined
                              -fno-omit-frame-pointer)

set(SPECSHADE_FUZZERS fuzz_csv fuzz_cgats fuzz_cxf fuzz_spectral_text fuzz_scene_json fuzz_spectral_exr fuzz_exr_rgb
                      fuzz_envi_header)
foreach(harness IN LISTS SPECSHADE_FUZZERS)
  add_executable(${harness} ${harness}.cpp)
  target_compile_options(${harness} PRIVATE ${SPECSHADE_FUZZ_SANITIZERS})
  target_link_options(${harness} PRIVATE ${SPECSHADE_FUZZ_SANITIZERS})
  target_link_libraries(${harness} PRIVATE specshade::spectral specshade_warnings)
endforeach()
foreach(harness fuzz_scene_json fuzz_spectral_exr fuzz_exr_rgb)
  target_link_libraries(${harness} PRIVATE specshade::shading)
endforeach()
find_package(nlohmann_json 3 CONFIG REQUIRED)
target_link_libraries(fuzz_scene_json PRIVATE nlohmann_json::nlohmann_json)  # its path filter
add_custom_target(specshade_fuzzers DEPENDS ${SPECSHADE_FUZZERS})
