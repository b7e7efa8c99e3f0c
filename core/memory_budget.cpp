#include "core/memory_budget.h"

#include <unistd.h>

#include <algorithm>
#include <cstdio>
#include <string>

#include "core/input_error.h"

namespace sightline::core {

namespace {

std::string format_bytes(double bytes) {
  char text[64];
  if (bytes >= 0x1.0p30)
    std::snprintf(text, sizeof text, "%.1f GiB", bytes / 0x1.0p30);
  else
    std::snprintf(text, sizeof text, "%.0f MiB", bytes / 0x1.0p20);
  return text;
}

}  // namespace

std::uint64_t memory_budget_bytes() {
  const std::uint64_t cap = std::uint64_t{8} << 30;
  const long pages = sysconf(_SC_PHYS_PAGES), page = sysconf(_SC_PAGESIZE);
  if (pages <= 0 || page <= 0) return cap;
  return std::min(cap, std::uint64_t(pages) * std::uint64_t(page) / 2);
}

void check_memory(std::string_view what, double bytes) {
  const double budget = double(memory_budget_bytes());
  if (!(bytes <= budget)) {
    throw core::InputError(std::string(what) + " would take about " + format_bytes(bytes) +
                           "; the limit is " + format_bytes(budget) +
                           " (8 GiB or half of this machine's memory, whichever is less)");
  }
}

}  // namespace sightline::core
