#pragma once

#include <cstdint>
#include <string_view>

namespace sightline::core {

// The most memory one generator may claim: the smaller of 8 GiB and half of
// the machine's physical memory.
std::uint64_t memory_budget_bytes();

// Refuses a request up front: throws core::InputError when `bytes` (an
// estimate of what generating `what` would take, e.g. "sierpinski --depth 20:
// 3486784401 triangles") exceeds memory_budget_bytes(), saying how much it
// would take and what the limit is.
void check_memory(std::string_view what, double bytes);

}  // namespace sightline::core
