// fuzz_exr: EXR heightfields, through the program's own guarded reading.
#include "tests/fuzz/fuzz_image.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  return sightline::fuzz::load_heightfield(data, size, ".exr");
}
