# specshade::spectral — spectral distributions, colour-matching functions, illuminants,
# integration rules (integration/), colour spaces and differences (colour/), spectral file
# readers (io/) and the embedded datasets of data/.
file(GLOB_RECURSE SPECTRAL_DATASETS CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/data/*.csv)

set(EMBEDDED_DATASETS_CPP ${CMAKE_CURRENT_BINARY_DIR}/embedded_datasets.cpp)
add_custom_command(
  OUTPUT ${EMBEDDED_DATASETS_CPP}
  COMMAND ${CMAKE_COMMAND} -DDATA_DIR=${PROJECT_SOURCE_DIR}/data -DOUTPUT=${EMBEDDED_DATASETS_CPP}
          -P ${PROJECT_SOURCE_DIR}/cmake/embed_datasets.cmake
  DEPENDS ${SPECTRAL_DATASETS} ${PROJECT_SOURCE_DIR}/cmake/embed_datasets.cmake
  COMMENT "Embedding data/*.csv"
  VERBATIM)

specshade_add_library(spectral
  SOURCES ${EMBEDDED_DATASETS_CPP}
  PUBLIC Eigen3::Eigen
  PRIVATE fmt::fmt
  PRIVATE_HEADERS embedded_datasets.hpp)

# fast_float (Debian libfast-float-dev): header-only, correctly rounded number parsing for
# io/text_input.cpp; nothing to link.
find_path(FAST_FLOAT_INCLUDE_DIR fast_float/fast_float.h REQUIRED)
target_include_directories(specshade_spectral PRIVATE ${FAST_FLOAT_INCLUDE_DIR})

# pugixml (Debian libpugixml-dev): the XML parser of io/cxf_reader.cpp. PRIVATE, but the
# static library's export still names pugixml::pugixml for the link step, hence the
# find_dependency(pugixml) in cmake/specshadeConfig.cmake.in.
find_package(pugixml CONFIG REQUIRED)
target_link_libraries(specshade_spectral PRIVATE pugixml::pugixml)
