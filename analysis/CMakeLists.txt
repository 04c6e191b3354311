# specshade::analysis — what the shortcut costs: image comparisons and their statistics,
# the validation atlas, the ColorChecker and scene method studies, the lobe fit, the paper's
# figures as contact sheets.
# nlohmann_json: the comparison metrics' JSON (comparison_json.cpp), behind a std::string.
find_package(nlohmann_json 3 CONFIG REQUIRED)
specshade_add_library(analysis PUBLIC specshade::shading PRIVATE fmt::fmt nlohmann_json::nlohmann_json)
