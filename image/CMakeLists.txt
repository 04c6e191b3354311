# specshade::image — images (linear float RGB, 8-bit), OpenEXR and PNG files, display
# transforms through OpenColorIO, atomic writes, contact sheets with labels.
find_package(PkgConfig REQUIRED)
pkg_check_modules(OpenColorIO REQUIRED IMPORTED_TARGET OpenColorIO)  # Debian's CMake config is broken
find_package(OpenEXR CONFIG REQUIRED)
find_package(PNG REQUIRED)

# OpenColorIO, OpenEXR and libpng stay behind .cpp files: consumers see Eigen only.
specshade_add_library(image
  PUBLIC specshade::spectral
  PRIVATE PkgConfig::OpenColorIO OpenEXR::OpenEXR PNG::PNG
  PRIVATE_HEADERS exr_header_check.hpp)
