#pragma once

#include <cstdint>

#include "core/big_vector.h"
#include "visibility/projected_scene.h"
#include "visibility/visibility_buffer.h"

namespace sightline::visibility {

// The resolved A-buffer: for every pixel, the triangles seen in it and, for
// each, the mask of the S x S subsamples at which it is the nearest. Bit
// j S + i of a mask is the subsample of column i and row j, centred at
// ((i + 1/2) / S, (j + 1/2) / S) of the pixel. The masks of one pixel are
// disjoint; the subsamples in none of them see the background. Pixel p holds
// fragments [first[p], first[p + 1]), pixels row by row from the top.
struct FragmentBuffer {
  int width = 0, height = 0;  // pixels
  int samples = 1;            // S, subsamples along each side of a pixel
  core::BigVector<std::uint32_t> first;
  core::BigVector<std::int32_t> triangle;
  core::BigVector<std::uint64_t> mask;

  std::size_t index(int x, int y) const { return std::size_t(y) * std::size_t(width) + x; }
};

// The most subsamples along a side of a pixel that a mask holds.
constexpr int kMaxFragmentSamples = 8;

// The mask of all S x S subsamples of a pixel (S = samples, 1 to 8).
std::uint64_t subsample_mask(int samples);

// Carpenter's A-buffer ("The A-buffer, an antialiased hidden surface method",
// 1984), an image-space method. `fine` is the scene projected at S times the
// image's size (S = `samples`, 1 to 8), so that subsample (i, j) of pixel
// (x, y) is the fine pixel (S x + i, S y + j) and is covered by the shared
// fill rule exactly as the z-buffer at S times the size covers it. Each
// triangle leaves in each pixel it touches one fragment: its coverage mask;
// depths come from its plane. A fragment that covers a whole pixel discards
// the fragments wholly behind it, and one wholly behind such a fragment is not
// kept. Resolution takes at each subsample the nearest fragment that covers
// it (of equal depths, the lower triangle index, as the z-buffer keeps the
// first): the z-buffer's answer at every subsample, at a memory that follows
// the fragments rather than the subsamples. The image is done in square tiles
// in parallel, each tile's triangles in increasing order. Work: fragments
// (kept before resolution), max_fragments_per_pixel, fragment_bytes (the
// lists of each thread's largest tile, summed: the most held at once),
// discarded, resolved_fragments. Throws core::InputError when one tile's
// lists would pass the memory budget.
FragmentBuffer solve_a_buffer_fragments(const ProjectedScene& fine, int samples,
                                        SolverStats& stats);

// The face seen at every subsample of the fragments (the fine scene's
// pixels), with its depth there: the z-buffer's buffer at S times the size.
VisibilityBuffer subsample_buffer(const ProjectedScene& fine, const FragmentBuffer& fragments);

// The A-buffer with one subsample a pixel, as a solver of the table.
VisibilityBuffer solve_a_buffer(const ProjectedScene& scene, SolverStats& stats);

}  // namespace sightline::visibility
