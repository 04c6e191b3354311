# specshade::report — self-contained HTML reports, SVG plots and ΔE heat maps.
specshade_add_library(report PUBLIC specshade::analysis PRIVATE fmt::fmt PRIVATE_HEADERS base64.hpp)
