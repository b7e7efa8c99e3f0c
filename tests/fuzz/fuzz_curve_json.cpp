// fuzz_curve_json: the curve-file reader, then what `curve eval` and `plot`
// do with a curve: evaluation with derivatives across the domain and
// adaptive sampling.
#include <cstddef>
#include <cstdint>
#include <string_view>

#include "core/input_error.h"
#include "curves/sampling.h"
#include "scene/curve_file.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace sightline;
  try {
    const auto entries = scene::parse_curve_file(
        std::string_view(reinterpret_cast<const char*>(data), size), "fuzz.json");
    for (const auto& entry : entries) {
      std::visit(
          [](const auto& c) {
            if (c.points().size() > 64) return;  // keep each run short
            for (double t : {0.0, 0.37, 1.0}) (void)c.derivatives(t, 2);
            (void)curves::sample_adaptive(c, 1e-3);
          },
          entry.curve);
    }
  } catch (const core::InputError&) {
  }
  return 0;
}
