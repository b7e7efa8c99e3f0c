# sightline_core: the foundation, knowing nothing of geometry beyond GLM
# vectors: boxes.
add_library(sightline_core INTERFACE)
add_library(sightline::core ALIAS sightline_core)
target_include_directories(sightline_core INTERFACE ${PROJECT_SOURCE_DIR})
target_link_libraries(sightline_core INTERFACE glm::glm)
