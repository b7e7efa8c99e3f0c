# sightline_core: the foundation, knowing nothing of geometry beyond GLM
# vectors: the input error and number formatting, input files and atomic
# output, big buffers (huge pages), boxes, the memory budget, progress.
add_library(sightline_core STATIC
  input_error.cpp
  input_file.cpp
  atomic_write.cpp
  big_vector.cpp
  progress.cpp
  memory_budget.cpp)
add_library(sightline::core ALIAS sightline_core)
sightline_public_library(sightline_core core)
target_link_libraries(sightline_core PUBLIC glm::glm PRIVATE $<BUILD_INTERFACE:sightline_warnings>)
