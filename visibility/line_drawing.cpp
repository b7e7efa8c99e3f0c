#include "visibility/line_drawing.h"

#include <chrono>

#include <tbb/enumerable_thread_specific.h>
#include <tbb/parallel_for.h>

#include "core/progress.h"
#include "visibility/clip.h"

namespace sightline::visibility {

void append_polyline_segments(std::span<const glm::dvec3> polyline, EdgeKind kind,
                              std::vector<WorldSegment>& out) {
  for (std::size_t i = 1; i < polyline.size(); ++i)
    out.push_back({polyline[i - 1], polyline[i], kind, -1, -1});
}

LineDrawing trace_segments(const View& view, std::span<const WorldSegment> segments,
                           bool keep_hidden,
                           const std::function<SegmentVisibility()>& make_visibility) {
  const auto start = std::chrono::steady_clock::now();
  LineDrawing drawing;
  drawing.width = view.camera.width;
  drawing.height = view.camera.height;
  drawing.stats.edges_considered = segments.size();

  // Fixed chunks, each with its own output, joined in order at the end.
  constexpr std::size_t kChunk = 512;
  const std::size_t chunks = (segments.size() + kChunk - 1) / kChunk;
  struct ChunkOutput {
    std::vector<LinePiece> visible, hidden;
    double visible_length = 0.0, hidden_length = 0.0;
  };
  std::vector<ChunkOutput> outputs(chunks);
  tbb::enumerable_thread_specific<SegmentVisibility> workers(make_visibility);
  core::ProgressTask progress("hidden lines", static_cast<double>(chunks));
  tbb::parallel_for(std::size_t{0}, chunks, [&](std::size_t c) {
    SegmentVisibility& visibility = workers.local();
    ChunkOutput& out = outputs[c];
    std::vector<VisibilityRun> runs;
    const std::size_t end = std::min(segments.size(), (c + 1) * kChunk);
    bool previous_whole_end = false;  // the segment before ended uncut, just handed over
    for (std::size_t i = c * kChunk; i < end; ++i) {
      const WorldSegment& s = segments[i];
      const glm::dvec3 va = view.to_view(s.a), vb = view.to_view(s.b);
      const auto kept = clip_segment_near(va, vb, view.near);
      const bool carried = s.continues && previous_whole_end;
      previous_whole_end = kept && kept->second == 1.0;
      if (!kept) continue;
      const glm::dvec3 a = view.to_image(va + kept->first * (vb - va));
      const glm::dvec3 b = view.to_image(va + kept->second * (vb - va));
      runs.clear();
      visibility({a, b, s.face0, s.face1, kept->first == 0.0 ? s.vertex_a : -1,
                  kept->second == 1.0 ? s.vertex_b : -1, carried && kept->first == 0.0},
                 runs);
      const glm::dvec2 a2(a), b2(b);
      for (const VisibilityRun& r : runs) {
        if (!(r.t1 > r.t0)) continue;
        const LinePiece piece{a2 + r.t0 * (b2 - a2),    a2 + r.t1 * (b2 - a2),    s.kind,
                              a.z + r.t0 * (b.z - a.z), a.z + r.t1 * (b.z - a.z), s.layer};
        const double length = glm::length(piece.b - piece.a);
        if (r.hidden) {
          out.hidden_length += length;
          if (keep_hidden) out.hidden.push_back(piece);
        } else {
          out.visible_length += length;
          out.visible.push_back(piece);
        }
      }
    }
    progress.advance();
  });
  for (auto& out : outputs) {
    drawing.visible.insert(drawing.visible.end(), out.visible.begin(), out.visible.end());
    drawing.hidden.insert(drawing.hidden.end(), out.hidden.begin(), out.hidden.end());
    drawing.stats.visible_length += out.visible_length;
    drawing.stats.hidden_length += out.hidden_length;
  }
  drawing.stats.milliseconds =
      std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
  return drawing;
}

}  // namespace sightline::visibility
