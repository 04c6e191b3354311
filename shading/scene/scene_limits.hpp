#pragma once
// The largest image a scene may ask the renderer for (shading/SCENES.md: image.width ×
// image.height <= 2²⁶). Each side is bounded by the image layer's kMaxImageSide.

#include <cstddef>

namespace specshade {

// Pixels of one render: a quarter of the image layer's kMaxImagePixels (2²⁸, what one image
// read or written may hold). A render holds several full-size buffers at once — the linear
// RGB image (3 floats a pixel), the coverage mask and, on the spectral path, a spectrum a
// pixel — and a comparison (analysis/comparison.cpp) keeps three renders of the scene; so a
// scene is held to 2²⁶ pixels (768 MiB of RGB in one render alone).
inline constexpr std::size_t kMaxScenePixels = std::size_t{1} << 26;

}  // namespace specshade
