# The demo's scene files are embedded from examples/scenes/ at configure time
# (every file there; a new or changed file reconfigures).
set(_scenes ${PROJECT_SOURCE_DIR}/examples/scenes)
file(GLOB _scene_files CONFIGURE_DEPENDS ${_scenes}/*)
list(SORT _scene_files)
set(DEMO_SCENE_FILES "")
foreach(_file ${_scene_files})
  get_filename_component(_name ${_file} NAME)
  file(READ ${_file} _text)
  string(APPEND DEMO_SCENE_FILES
         "    {\"${_name}\", R\"sightline_scene(${_text})sightline_scene\"},\n")
endforeach()
configure_file(demo_scenes.h.in ${CMAKE_CURRENT_BINARY_DIR}/generated/apps/demo_scenes.h @ONLY)
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${_scene_files})

# The version and git revision for --version, refreshed at every build.
set(_version_header ${CMAKE_CURRENT_BINARY_DIR}/generated/apps/version.h)
add_custom_target(sightline_version
  COMMAND ${CMAKE_COMMAND} -DSOURCE_DIR=${PROJECT_SOURCE_DIR} -DVERSION=${PROJECT_VERSION}
          -DOUTPUT=${_version_header} -P ${PROJECT_SOURCE_DIR}/cmake/write_version.cmake
  BYPRODUCTS ${_version_header}
  COMMENT "sightline version and revision")

add_executable(sightline
  main.cpp
  program.cpp
  gallery_page.cpp
  help.cpp
  progress_display.cpp
  huge_pages.cpp
  curve_eval.cpp
  plot.cpp
  demo.cpp
  tessellate.cpp
  hlr.cpp
  fractal.cpp
  render.cpp
  hillshade.cpp
  camera_options.cpp
  option_values.cpp)
target_include_directories(sightline PRIVATE ${PROJECT_SOURCE_DIR}
                                             ${CMAKE_CURRENT_BINARY_DIR}/generated)
add_dependencies(sightline sightline_version)
target_link_libraries(sightline PRIVATE
  sightline::scene sightline::visibility sightline::fractals sightline::curves
  CLI11::CLI11 sightline_warnings)
