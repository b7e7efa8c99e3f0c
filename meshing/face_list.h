#pragma once

#include <cstddef>
#include <initializer_list>
#include <span>
#include <vector>

#include "core/big_vector.h"

namespace sightline::meshing {

// Polygons as one array of vertex indices (the corners, polygon after
// polygon) and the offset of each polygon's first corner: no allocation per
// polygon, so that a file of millions of faces costs 4 bytes a corner and 8 a
// face. A polygon is added whole (add) or corner by corner (add_corner, then
// end_face).
class FaceList {
 public:
  void reserve(std::size_t faces, std::size_t corners) {
    start_.reserve(faces + 1);
    index_.reserve(corners);
  }
  void add(std::span<const int> face) {
    index_.insert(index_.end(), face.begin(), face.end());
    end_face();
  }
  void add(std::initializer_list<int> face) {
    add(std::span<const int>(face.begin(), face.size()));
  }
  void add_corner(int vertex) { index_.push_back(vertex); }
  void end_face() { start_.push_back(index_.size()); }

  std::size_t size() const { return start_.size() - 1; }
  bool empty() const { return size() == 0; }
  std::size_t corners() const { return index_.size(); }
  // The corners of polygon f.
  std::span<int> operator[](std::size_t f) {
    return {index_.data() + start_[f], start_[f + 1] - start_[f]};
  }
  std::span<const int> operator[](std::size_t f) const {
    return {index_.data() + start_[f], start_[f + 1] - start_[f]};
  }
  // The offset of polygon f's first corner (start(size()) == corners()).
  std::size_t start(std::size_t f) const { return start_[f]; }
  // Corner c's vertex, whatever polygon it is in.
  int& corner(std::size_t c) { return index_[c]; }
  int corner(std::size_t c) const { return index_[c]; }
  // Rewrites the polygons in place: keep(f, corners) may rewrite polygon f's
  // corners and returns how many of the first ones stay (0 drops the polygon).
  template <class Keep>
  void filter(Keep keep) {
    const std::size_t faces = size();
    std::size_t from = 0, to = 0, kept = 0;
    for (std::size_t f = 0; f < faces; ++f) {
      const std::size_t next = start_[f + 1];
      const std::size_t k = keep(f, std::span<int>(index_.data() + from, next - from));
      for (std::size_t i = 0; i < k; ++i) index_[to + i] = index_[from + i];  // to <= from
      if (k > 0) start_[++kept] = to += k;
      from = next;
    }
    start_.resize(kept + 1);
    index_.resize(to);
  }

  struct Iterator {
    const FaceList* list;
    std::size_t f;
    std::span<const int> operator*() const { return (*list)[f]; }
    Iterator& operator++() {
      ++f;
      return *this;
    }
    bool operator!=(const Iterator& o) const { return f != o.f; }
  };
  Iterator begin() const { return {this, 0}; }
  Iterator end() const { return {this, size()}; }

 private:
  core::BigVector<int> index_;
  core::BigVector<std::size_t> start_{0};
};

}  // namespace sightline::meshing
