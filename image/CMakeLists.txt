# specshade::image — images (linear float RGB, 8-bit), OpenEXR and PNG files, display
# transforms through OpenColorIO, atomic writes, contact sheets with labels in a TrueType
# font through FreeType.
find_package(PkgConfig REQUIRED)
pkg_check_modules(OpenColorIO REQUIRED IMPORTED_TARGET OpenColorIO)  # Debian's CMake config is broken
find_package(OpenEXR CONFIG REQUIRED)
pkg_check_modules(spng REQUIRED IMPORTED_TARGET spng)
find_package(Freetype REQUIRED)

# The font of every label (image/text_renderer.hpp), found at configure time: by default
# DejaVu Sans from Debian's fonts-dejavu-core. The path is compiled in; a missing file is
# reported when the first label is drawn.
find_file(SPECSHADE_FONT DejaVuSans.ttf
  PATHS /usr/share/fonts/truetype/dejavu /usr/share/fonts/dejavu /usr/share/fonts/TTF /usr/local/share/fonts
  DOC "TrueType font file for labels on contact sheets and heat maps")
if(NOT SPECSHADE_FONT)
  message(FATAL_ERROR "DejaVuSans.ttf not found: install Debian's fonts-dejavu-core or set -DSPECSHADE_FONT=/path/to/font.ttf")
endif()

# OpenColorIO, OpenEXR, libspng and FreeType stay behind .cpp files: consumers see Eigen only.
specshade_add_library(image
  PUBLIC specshade::spectral
  PRIVATE PkgConfig::OpenColorIO OpenEXR::OpenEXR PkgConfig::spng Freetype::Freetype
  PRIVATE_HEADERS exr_header_check.hpp)
set_property(SOURCE text_renderer.cpp APPEND PROPERTY COMPILE_DEFINITIONS "SPECSHADE_FONT=\"${SPECSHADE_FONT}\"")
