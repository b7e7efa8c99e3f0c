# One libFuzzer target per reader (the fuzz preset): fuzz_<reader> drives the
# project's own guarded loading code. Seeds in corpus/<reader>/, dictionaries
# in dict/.
foreach(reader obj off ply stl bpt curve_json surface_json scene_json gltf png exr tiff)
  add_executable(fuzz_${reader} fuzz_${reader}.cpp)
  target_include_directories(fuzz_${reader} PRIVATE ${PROJECT_SOURCE_DIR})
  target_link_options(fuzz_${reader} PRIVATE -fsanitize=fuzzer,address,undefined)
  target_link_libraries(fuzz_${reader} PRIVATE sightline::scene sightline::meshing)
endforeach()
