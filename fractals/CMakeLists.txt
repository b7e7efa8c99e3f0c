# sightline_fractals: self-similar, self-affine and self-squaring generators.
# Its sources arrive with the fractals issue; the target exists so that the
# dependency direction (fractals uses meshing) is fixed from the start.
add_library(sightline_fractals INTERFACE)
add_library(sightline::fractals ALIAS sightline_fractals)
target_link_libraries(sightline_fractals INTERFACE sightline::meshing)
