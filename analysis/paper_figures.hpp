#pragma once
// The paper's figures 5-13 (PAPER.md §2-4) as scenes: one sphere per parameter value, to be
// composed into labelled contact sheets. Parameters are the paper's where it gives them;
// where the OCR lost them (light directions, object colours, the swept values of fig. 8 and
// fig. 10) the choices are stated in each figure's `notes`.

#include <string>
#include <vector>

#include "shading/scene/scene.hpp"

namespace specshade {

struct FigureTile {
  std::string label;  // e.g. "n = 10"
  Scene scene;
};

struct PaperFigure {
  std::string id;     // "fig05"
  std::string title;  // "Fig. 5: eq. (4), highlight exponent n"
  std::string notes;  // parameters, and the choices made where the paper is silent
  int columns = 5;
  std::vector<FigureTile> tiles;
};

// All figures, in order; tile_size is the side of each tile in pixels.
std::vector<PaperFigure> paper_figures(int tile_size = 160);

}  // namespace specshade
