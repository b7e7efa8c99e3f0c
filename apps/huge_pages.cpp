// The program's global operator new and delete, through
// core::huge_page_allocate: every block of 4 MiB or more (OpenMesh's
// arrays, the readers' buffers, the visibility tables) lands in transparent
// huge pages. On this project's virtual machines that removes a third of the
// time of loading a 2M-face mesh, most of it page faults.
#include <cstdlib>
#include <new>

#include "core/big_vector.h"

void* operator new(std::size_t bytes) {
  if (void* p = sightline::core::huge_page_allocate(bytes)) return p;
  throw std::bad_alloc();
}
void* operator new[](std::size_t bytes) {
  return operator new(bytes);
}
void* operator new(std::size_t bytes, const std::nothrow_t&) noexcept {
  return sightline::core::huge_page_allocate(bytes);
}
void* operator new[](std::size_t bytes, const std::nothrow_t&) noexcept {
  return sightline::core::huge_page_allocate(bytes);
}
void operator delete(void* p) noexcept {
  std::free(p);
}
void operator delete[](void* p) noexcept {
  std::free(p);
}
void operator delete(void* p, std::size_t) noexcept {
  std::free(p);
}
void operator delete[](void* p, std::size_t) noexcept {
  std::free(p);
}
