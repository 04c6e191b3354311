#pragma once
// The built-in sample sets: short names for the reflectance datasets of data/reflectances/,
// usable wherever a file of samples is (the command line's --samples, a scene's materials).

#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace specshade {

// The names, sorted: cie224-ces (CIE 224:2017 colour evaluation samples, 1 nm), colorchecker
// (BabelColor average), colorchecker-ohta, cri-tcs.
std::vector<std::string> builtin_sample_set_names();

// The dataset path (datasets.hpp) of a built-in set, or nullopt for another name.
std::optional<std::string> builtin_sample_set_path(std::string_view name);

}  // namespace specshade
