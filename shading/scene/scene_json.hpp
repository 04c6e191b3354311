#pragma once
// Reading a Scene (scene.hpp) from a JSON scene file — the format is documented, with every
// key, type, default and range, in shading/SCENES.md.
//
// The reader is strict: the text must be RFC 8259 JSON (no comments, no trailing commas, no
// duplicate keys); every key must be one the format knows at that level; every value must
// have its type and lie in its range; names of illuminants, datasets, columns and metals must
// exist; files must exist. Anything else throws ParseError whose what() reads
//   "FILE:LINE: PATH: MESSAGE"   e.g.  scene.json:12: objects[1].model.n: expected a number >= 0, found "ten"
// LINE is where the offending value (or key) starts; for a missing key, where the object
// that lacks it starts; 0 when no line applies. PATH is the JSON path of the value.
//
// Spectra keep the grid of their source (a CIE table, a file, the metal's data); constants
// are sampled on the scene's wavelengths. Directions and normals are normalised to unit length.

#include <string>
#include <string_view>

#include "shading/scene/scene.hpp"

namespace specshade {

// The scene in the file at path; relative file names inside it resolve against the file's
// folder. An unreadable file throws ParseError(path, 0, "cannot open file for reading").
Scene read_scene_file(const std::string& path);

// The scene in text, reported as source_name in errors; relative file names inside it resolve
// against base_directory (the scene file's folder; empty: the working directory).
Scene read_scene_json(std::string_view text, const std::string& source_name, const std::string& base_directory);

}  // namespace specshade
