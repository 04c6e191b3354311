# cmake -DROOT=<repository> [-DSTAMP=<file>] -P check_layers.cmake
#
# The layer rule: each folder is one layer and includes only its own headers and those of
# the layers below it,
#
#   spectral  <  image  <  shading  <  analysis  <  report  <  cli
#
# and inside shading/, models/ (the paper's terms) < scene/ < render/. A quoted include
# "folder/..." of a higher layer is an error naming the file and line. Angle-bracket
# includes (libraries) are not checked. On success, touches STAMP (the build's proof).
set(layers spectral image shading analysis report cli)
set(shading_parts models scene render)

if(NOT ROOT)
  message(FATAL_ERROR "check_layers.cmake: pass -DROOT=<repository>")
endif()

set(violations "")
foreach(layer IN LISTS layers)
  list(FIND layers ${layer} layer_rank)
  file(GLOB_RECURSE files ${ROOT}/${layer}/*.hpp ${ROOT}/${layer}/*.cpp)
  foreach(file IN LISTS files)
    file(RELATIVE_PATH relative ${ROOT} ${file})
    file(STRINGS ${file} lines)
    set(line_number 0)
    foreach(line IN LISTS lines)
      math(EXPR line_number "${line_number} + 1")
      if(NOT line MATCHES "^[ \t]*#[ \t]*include[ \t]*\"([a-z_]+)/([^\"]*)\"")
        continue()
      endif()
      set(included_layer ${CMAKE_MATCH_1})
      set(included_path ${CMAKE_MATCH_2})
      list(FIND layers ${included_layer} included_rank)
      if(included_rank GREATER layer_rank)
        string(APPEND violations "${relative}:${line_number}: ${layer}/ includes ${included_layer}/${included_path}, "
                                 "a higher layer (order: spectral < image < shading < analysis < report < cli)\n")
      elseif(layer STREQUAL "shading" AND included_layer STREQUAL "shading")
        string(REGEX MATCH "^shading/([a-z_]+)/" _ ${relative})
        set(part ${CMAKE_MATCH_1})
        string(REGEX MATCH "^([a-z_]+)/" _ ${included_path})
        set(included_part ${CMAKE_MATCH_1})
        list(FIND shading_parts "${part}" part_rank)
        list(FIND shading_parts "${included_part}" included_part_rank)
        if(included_part_rank GREATER part_rank)
          string(APPEND violations "${relative}:${line_number}: shading/${part}/ includes shading/${included_path}, "
                                   "a higher part of shading (order: models < scene < render)\n")
        endif()
      endif()
    endforeach()
  endforeach()
endforeach()

if(violations)
  message(NOTICE "${violations}")  # unwrapped, one FILE:LINE a violation
  message(FATAL_ERROR "the layer rule is broken (cmake/check_layers.cmake): "
                      "move the shared declaration down to the lower layer, or the code up.")
endif()
if(STAMP)
  file(TOUCH ${STAMP})
endif()
