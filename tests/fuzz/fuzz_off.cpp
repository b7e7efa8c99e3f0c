// fuzz_off: the OFF reader, through the program's own guarded loading.
#include "tests/fuzz/fuzz_mesh.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  return sightline::fuzz::load_mesh(data, size, sightline::meshing::MeshFormat::off);
}
