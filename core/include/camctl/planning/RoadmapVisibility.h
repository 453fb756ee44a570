#pragma once
// The roadmap's visibility p_ij (thesis ch. 3 §2.1, read by the planner's edge cost, ch. 3
// eq. 1): either the per-pair table (VisibilityTable, every pair within the distance has its
// own estimate) or the clustered table (ClusteredVisibilityTable, the hierarchical table of
// ch. 3 §5 for large roadmaps). A value type; every reader of a roadmap's visibility goes
// through it, so the planner, the file, the node kit and the tools work with either.
#include <cstddef>
#include <cstdint>
#include <variant>
#include <vector>

#include "camctl/planning/ClusteredVisibilityTable.h"
#include "camctl/planning/VisibilityTable.h"

namespace camctl {

class RoadmapVisibility {
 public:
  enum class Kind : std::uint8_t { PerPair = 1, Clustered = 2 };  // the file's tag

  RoadmapVisibility() = default;  // an empty per-pair table: all visibility reads 0
  // Implicit: a table is a roadmap's visibility.
  RoadmapVisibility(VisibilityTable table) : _table(std::move(table)) {}
  RoadmapVisibility(ClusteredVisibilityTable table) : _table(std::move(table)) {}

  Kind kind() const { return _table.index() == 0 ? Kind::PerPair : Kind::Clustered; }
  // The table of that kind, or null.
  const VisibilityTable* perPair() const { return std::get_if<VisibilityTable>(&_table); }
  const ClusteredVisibilityTable* clustered() const {
    return std::get_if<ClusteredVisibilityTable>(&_table);
  }

  // As VisibilityTable: p_ij in [0, 1], 1 for i == j, 0 for an index out of range.
  float probability(std::uint32_t i, std::uint32_t j) const {
    return std::visit([&](const auto& t) { return t.probability(i, j); }, _table);
  }
  std::uint8_t quantized(std::uint32_t i, std::uint32_t j) const {
    return std::visit([&](const auto& t) { return t.quantized(i, j); }, _table);
  }
  std::vector<float> row(std::uint32_t focus) const {
    return std::visit([&](const auto& t) { return t.row(focus); }, _table);
  }
  std::uint32_t sphereCount() const {
    return std::visit([](const auto& t) { return t.sphereCount(); }, _table);
  }
  float maxDistance() const {
    return std::visit([](const auto& t) { return t.maxDistance(); }, _table);
  }
  // Pairs stored with their own non-zero value (clustered: the near pairs).
  std::size_t nonZeroPairs() const;
  // The object and the table's heap.
  std::size_t memoryBytes() const {
    return std::visit([](const auto& t) { return sizeof(*this) + t.memoryBytes() - sizeof(t); },
                      _table);
  }

  bool operator==(const RoadmapVisibility&) const = default;

 private:
  std::variant<VisibilityTable, ClusteredVisibilityTable> _table;
};

inline std::size_t RoadmapVisibility::nonZeroPairs() const {
  if (const VisibilityTable* t = perPair()) return t->nonZeroPairs();
  return clustered()->nearPairs();
}

}  // namespace camctl
