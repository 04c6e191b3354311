# specshade_add_library(<folder> [PUBLIC targets...] [PRIVATE targets...]
#                       [SOURCES generated.cpp...] [PRIVATE_HEADERS relative/path.hpp...])
#
# One library per layer folder: specshade_<folder>, aliased specshade::<folder>, built from
# every .cpp below the folder, with the repository root as its include root ("folder/x.hpp").
# Its headers are installed below include/specshade/<folder>/ except the PRIVATE_HEADERS,
# which only the library's own sources (and the tests) include. Every library waits for the
# layer check (cmake/check_layers.cmake), so an #include across the layer order fails the
# build of any target, the main job's included.
function(specshade_add_library folder)
  cmake_parse_arguments(ARG "" "" "PUBLIC;PRIVATE;SOURCES;PRIVATE_HEADERS" ${ARGN})
  set(target specshade_${folder})
  file(GLOB_RECURSE sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
  file(GLOB_RECURSE headers CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.hpp)
  add_library(${target} ${sources} ${headers} ${ARG_SOURCES})
  add_library(specshade::${folder} ALIAS ${target})
  set_target_properties(${target} PROPERTIES EXPORT_NAME ${folder} OUTPUT_NAME ${target}
                        POSITION_INDEPENDENT_CODE ON)
  target_include_directories(${target} PUBLIC
    $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}>
    $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}/specshade>)
  target_compile_features(${target} PUBLIC cxx_std_20)
  target_link_libraries(${target} PUBLIC ${ARG_PUBLIC} PRIVATE ${ARG_PRIVATE} $<BUILD_INTERFACE:specshade_warnings>)
  add_dependencies(${target} specshade_layer_check)

  foreach(header IN LISTS headers)
    file(RELATIVE_PATH relative ${CMAKE_CURRENT_SOURCE_DIR} ${header})
    if(NOT relative IN_LIST ARG_PRIVATE_HEADERS)
      get_filename_component(subdirectory ${relative} DIRECTORY)
      install(FILES ${header} DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/specshade/${folder}/${subdirectory})
    endif()
  endforeach()
  foreach(private IN LISTS ARG_PRIVATE_HEADERS)
    if(NOT EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${private})
      message(FATAL_ERROR "${folder}/CMakeLists.txt: PRIVATE_HEADERS names ${private}, which does not exist")
    endif()
  endforeach()
  set_property(GLOBAL APPEND PROPERTY SPECSHADE_LIBRARIES ${target})
endfunction()
