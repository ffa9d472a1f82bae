#pragma once
#include <cstddef>
#include <cstdint>
#include <utility>
#include <vector>

#include "citygen/city/Random.h"

// Position deduplication for the mesher: each distinct packed point gets the next index on its
// first use. Header-only because the mesher looks up every corner of every face.

namespace td::city {

// Open addressing with linear probing in flat arrays (12 bytes a slot, at most half full): at
// scale 1, 3.3 M points in 8 M slots, 100 MB, with no allocation per point.
class PointIndex {
 public:
  explicit PointIndex(size_t expected) {
    size_t capacity = 1024;
    while (capacity < expected * 2) capacity *= 2;
    slots_.assign(capacity, 0);
    values_.assign(capacity, 0);
    points_.reserve(expected);
  }
  uint32_t indexOf(uint64_t point) {
    if ((points_.size() + 1) * 2 > slots_.size()) grow();
    const uint64_t key = point + 1;  // 0 marks an empty slot
    for (size_t i = mix64(point) & (slots_.size() - 1);; i = (i + 1) & (slots_.size() - 1)) {
      if (slots_[i] == key) return values_[i];
      if (slots_[i] == 0) {
        slots_[i] = key;
        values_[i] = uint32_t(points_.size());
        points_.push_back(point);
        return values_[i];
      }
    }
  }
  // The points in index order (the order of first use).
  std::vector<uint64_t> takePoints() { return std::move(points_); }

 private:
  void grow() {
    std::vector<uint64_t> old = std::move(slots_);
    slots_.assign(old.size() * 2, 0);
    values_.assign(old.size() * 2, 0);
    const size_t mask = slots_.size() - 1;
    for (uint32_t v = 0; v < points_.size(); ++v) {
      size_t i = mix64(points_[v]) & mask;
      while (slots_[i]) i = (i + 1) & mask;
      slots_[i] = points_[v] + 1;
      values_[i] = v;
    }
  }
  std::vector<uint64_t> slots_;
  std::vector<uint32_t> values_;
  std::vector<uint64_t> points_;
};

}  // namespace td::city
