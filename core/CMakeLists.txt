# sightline_core: the foundation, knowing nothing of geometry beyond GLM
# vectors: boxes.
add_library(sightline_core INTERFACE)
add_library(sightline::core ALIAS sightline_core)
sightline_public_library(sightline_core core)
target_link_libraries(sightline_core INTERFACE glm::glm)
