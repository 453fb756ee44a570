#pragma once
// Greedy neighbourhood clustering of the color references before the weights are solved
// (ch. 5 §2.1 "Discussion"): references whose source colors lie within `radius` DE76 of a
// seed are merged into one whose source is the mean of their sources and whose vector is
// the mean of their vectors. With the default radius 1 (a just noticeable difference)
// the merged references stay perceptually the same, conflicting near-duplicate sources can
// no longer make Φ near-singular, and redundant references are thinned out.
#include <cstddef>
#include <span>
#include <vector>

#include "camctl/color/ColorCorrespondence.h"

namespace camctl {

struct ReferenceClusters {
  // One merged correspondence per cluster, in the order the clusters were seeded.
  std::vector<ColorCorrespondence> references;
  // clusterOf[i]: the cluster (index into `references`) of input correspondence i.
  std::vector<std::size_t> clusterOf;
};

// The thesis seeds each cluster with a randomly chosen unassigned source; this seeds with
// the first unassigned one in input order, so the result is reproducible. A radius of 0
// merges exact duplicates only. Throws camctl::Error for a negative or non-finite radius
// or a bad correspondence set (see validateCorrespondences).
ReferenceClusters clusterReferences(std::span<const ColorCorrespondence> correspondences,
                                    double radius = 1.0);

}  // namespace camctl
