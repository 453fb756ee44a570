#pragma once
// The published layout of the sample scenes (media/scenes): camctl-make-scenes places
// geometry from these numbers and the scene tests (and later planning tests) aim their
// rays with them, so the two cannot drift apart. All lengths in metres, z up.
#include <cmath>
#include <cstdint>

namespace camctl::scenes {

// ---- town: 5×5 blocks separated by streets; the centre block is the square ------------
inline constexpr int kTownBlocks = 5;
inline constexpr float kTownBlock = 16.0f;     // block edge
inline constexpr float kTownStreet = 5.0f;     // street between blocks
inline constexpr float kTownAlley = 2.5f;      // alley through the middle of each block
inline constexpr float kTownPavement = 0.15f;  // blocks are raised pavement slabs
inline constexpr float kTownGround = 56.0f;    // the street slab spans ±kTownGround
inline constexpr float kTownTowerMax = 29.0f;  // highest facade top (of the towers)
// Nothing is higher: the tallest tower, its 0.3 m roof slab and a roof structure ≤ 2 m.
inline constexpr float kTownRoofMax = kTownTowerMax + 2.3f;
inline constexpr float kWellInnerRadius = 1.0f, kWellOuterRadius = 1.3f, kWellHeight = 0.9f;
inline constexpr std::uint32_t kTownSeed = 20100301u;

// Lower edge of block i (x for columns, y for rows); blocks span [-50, 50].
constexpr float townBlockMin(int i) {
  return -50.0f + i * (kTownBlock + kTownStreet);
}
constexpr float townBlockCenter(int i) {
  return townBlockMin(i) + 0.5f * kTownBlock;
}
// The alley of block (i, j) runs along x when i + j is even, along y otherwise, through
// the block centre; the square (2, 2) has none.
constexpr bool townAlleyAlongX(int i, int j) {
  return (i + j) % 2 == 0;
}
constexpr bool townIsSquare(int i, int j) {
  return i == 2 && j == 2;
}

// ---- arena: walled floor with platforms, an arcade of arches and ledges ----------------
inline constexpr float kArenaHalf = 30.0f;       // floor spans ±kArenaHalf
inline constexpr float kArenaWallHeight = 7.0f;  // enclosing wall, 1 m thick, inside ±29
inline constexpr float kArenaWallInner = 29.0f;
inline constexpr float kArcadeY = 8.0f;  // the arcade runs along x at this y
inline constexpr int kArcadeArches = 4;
inline constexpr float kArchSpan = 4.0f;     // clear width of one arch opening
inline constexpr float kArchSpring = 3.0f;   // height where the round vault starts
inline constexpr float kArchPier = 1.2f;     // pier width along the arcade
inline constexpr float kArcadeDepth = 1.5f;  // thickness across the arcade
// Centre x of arch opening a (0 .. kArcadeArches-1); the arcade is centred on x = 0.
constexpr float arenaArchCenter(int a) {
  return (a - 0.5f * (kArcadeArches - 1)) * (kArchSpan + kArchPier);
}
struct Platform {
  float x0, y0, x1, y1, top;
};
inline constexpr Platform kArenaPlatforms[] = {
    {16.0f, 16.0f, 28.0f, 28.0f, 1.5f},      // north-east corner, low
    {-28.0f, -28.0f, -18.0f, -14.0f, 3.0f},  // south-west corner, middle
    {-3.0f, -9.0f, 3.0f, -3.0f, 4.5f},       // central tower, high
    {18.0f, -20.0f, 26.0f, -6.0f, 2.25f},    // east, low-middle
};

// ---- house: closed tea house on a lawn, door in the front (y = -4.5) wall --------------
inline constexpr float kHouseHalfX = 6.0f, kHouseHalfY = 4.5f;             // outer wall faces
inline constexpr float kHouseWall = 0.25f;                                 // wall thickness
inline constexpr float kHouseFloor = 0.1f;                                 // top of the floor slab
inline constexpr float kHouseWallHeight = 3.0f;                            // floor to ceiling
inline constexpr float kDoorX0 = -2.6f, kDoorX1 = -1.4f, kDoorTop = 2.2f;  // above floor
inline constexpr float kInteriorWallX = 1.5f;  // interior wall along y, doorway at y∈[0.5,1.5]
inline constexpr float kTableX = -2.5f, kTableY = 1.5f, kTableTop = 0.75f;  // above floor
inline constexpr float kTeapotRadius = 0.15f;   // widest body radius (spout reaches further)
inline constexpr float kTeapotHeight = 0.262f;  // base to knob top

// ---- woodland: trees on an 80 m ground plane around a central clearing ----------------
inline constexpr float kWoodHalf = 40.0f;
inline constexpr float kClearingRadius = 8.0f;
inline constexpr int kTreeCount = 300;
inline constexpr std::uint32_t kWoodSeed = 19790615u;

// ---- valley: 65×65 heightfield over ±96 m; a river meanders along y -------------------
inline constexpr int kValleyGrid = 65;
inline constexpr float kValleyHalf = 96.0f;
inline constexpr float kValleyFloorHalfWidth = 20.0f;  // flat valley floor either side
inline constexpr float kRiverHalfWidth = 6.0f;
inline constexpr float kBridgeY = 0.0f;  // the bridge crosses the river along x here
inline constexpr std::uint32_t kValleySeed = 4242u;
// x of the valley (and river) centre line at y; at y = 0 it runs straight along y.
inline float valleyCenterX(float y) {
  return 12.0f * std::cos(y / 30.0f);
}

}  // namespace camctl::scenes
