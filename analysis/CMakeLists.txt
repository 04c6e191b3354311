# specshade::analysis — what the shortcut costs: image comparisons and their statistics,
# the validation atlas, the ColorChecker and scene method studies, the lobe fit, the paper's
# figures as contact sheets.
specshade_add_library(analysis PUBLIC specshade::shading PRIVATE fmt::fmt)
