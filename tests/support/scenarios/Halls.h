#pragma once
// The analytic halls of the dynamic scenarios (thesis ch. 3 §4, Fig. 12, 16–19):
//  - the divided hall of the planning tests: 24 x 12 x 4, a thin full-height wall at
//    y ≈ 7 from x = 6 to 18, so two ways lead from the north side to the south side
//    (round either end of the wall);
//  - the platform hall: 6 high, with the same wall and two platforms in the southern
//    corners (2 m high in the west, 3 m in the east) for the avatar to dash up onto.
// Both as Bullet collision scenes with coarse roadmaps (Δx = 0.5).
#include "camctl/geometry/TriangleSoup.h"
#include "scenarios/Level.h"

namespace camctl::scenarios {

// The divided hall `height` high; with `platforms`, the two corner platforms of the dash.
TriangleSoup dividedHall(float height = 4.0f, bool platforms = false);

// A hall as a Level: its Bullet scene and a coarse roadmap (ch. 3 §2.1: Δx = 0.5, radii in
// [0.2, 2], 32 visibility rays per sphere pair).
Level hallLevel(TriangleSoup soup);

}  // namespace camctl::scenarios
