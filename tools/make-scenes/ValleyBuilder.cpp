// Valley: a heightfield (kValleyGrid² vertices over ±kValleyHalf) of mountains with a
// flat-bottomed valley meandering along y, a river bed carved into the valley floor and
// a stone bridge across the river at y = kBridgeY. Heights are value noise on a lattice
// filled by a fixed-seed camctl::DeterministicRandom, so the terrain is the same on every platform.
// Vertex colours follow height, slope and the river (grass, rock, snow, sand, wet bed).
#include <algorithm>
#include <cmath>
#include <vector>

#include "Mesh.h"
#include "Scenes.h"
#include "camctl/DeterministicRandom.h"
#include "common/SceneLayout.h"

namespace camctl::scenes {
namespace {

constexpr float kCell = 2.0f * kValleyHalf / static_cast<float>(kValleyGrid - 1);
constexpr float kRiverDepth = 2.5f;
constexpr float kSkirtBottom = -6.0f;  // the terrain is closed by skirts and a bottom

float smoothstep(float edge0, float edge1, float x) {
  const float t = std::clamp((x - edge0) / (edge1 - edge0), 0.0f, 1.0f);
  return t * t * (3.0f - 2.0f * t);
}
osg::Vec4 mix(const osg::Vec4& a, const osg::Vec4& b, float t) {
  return a * (1.0f - t) + b * t;
}

// Value noise: random values on an integer lattice (wrapping every kLattice cells),
// blended with a smoothstep; fractal sums of octaves give the mountains.
class ValueNoise {
 public:
  explicit ValueNoise(std::uint32_t seed) : _values(kLattice * kLattice) {
    DeterministicRandom random(seed);
    for (float& v : _values) v = random.uniformFloat();
  }
  // In [0, 1].
  float operator()(float x, float y) const {
    const float fx = std::floor(x), fy = std::floor(y);
    const int ix = static_cast<int>(fx), iy = static_cast<int>(fy);
    const float sx = smoothstep(0.0f, 1.0f, x - fx), sy = smoothstep(0.0f, 1.0f, y - fy);
    const float a = at(ix, iy), b = at(ix + 1, iy), c = at(ix, iy + 1), d = at(ix + 1, iy + 1);
    return (a * (1 - sx) + b * sx) * (1 - sy) + (c * (1 - sx) + d * sx) * sy;
  }
  // Octaves of halving amplitude and doubling frequency, normalised to [0, 1].
  float fractal(float x, float y, int octaves) const {
    float sum = 0.0f, amplitude = 1.0f, total = 0.0f;
    for (int o = 0; o < octaves; ++o) {
      const float offset = 17.0f * static_cast<float>(o);  // decorrelates the octaves
      sum += amplitude * (*this)(x + offset, y - offset);
      total += amplitude;
      x *= 2.0f;
      y *= 2.0f;
      amplitude *= 0.5f;
    }
    return sum / total;
  }

 private:
  static constexpr int kLattice = 64;
  float at(int x, int y) const {
    return _values[(y & (kLattice - 1)) * kLattice + (x & (kLattice - 1))];
  }
  std::vector<float> _values;
};

// Terrain height at (x, y): valley floor + mountains rising beyond the floor's half width
// - the river bed.
float terrainHeight(const ValueNoise& noise, float x, float y) {
  const float d = std::abs(x - valleyCenterX(y));
  const float floor = 4.0f + 1.5f * noise.fractal(x / 25.0f, y / 25.0f, 2);
  const float rise = smoothstep(kValleyFloorHalfWidth, 70.0f, d);
  const float mountains = rise * 48.0f * (0.5f + noise.fractal(x / 45.0f + 100.0f, y / 45.0f, 4));
  const float river =
      kRiverDepth * (1.0f - smoothstep(kRiverHalfWidth - 2.0f, kRiverHalfWidth + 1.0f, d));
  return floor + mountains - river;
}

osg::Vec4 terrainColor(float x, float y, float height, const osg::Vec3& normal) {
  const osg::Vec4 grass(0.32f, 0.5f, 0.22f, 1), meadow(0.42f, 0.52f, 0.26f, 1);
  const osg::Vec4 rock(0.46f, 0.43f, 0.4f, 1), snow(0.93f, 0.94f, 0.96f, 1);
  const osg::Vec4 sand(0.66f, 0.6f, 0.44f, 1), bed(0.28f, 0.38f, 0.46f, 1);
  const float d = std::abs(x - valleyCenterX(y));
  osg::Vec4 c = mix(grass, meadow, smoothstep(8.0f, 30.0f, height));
  c = mix(c, rock, smoothstep(0.88f, 0.72f, normal.z()));
  c = mix(c, snow, smoothstep(36.0f, 44.0f, height) * smoothstep(0.55f, 0.7f, normal.z()));
  c = mix(c, sand, 1.0f - smoothstep(kRiverHalfWidth, kRiverHalfWidth + 2.5f, d));
  return mix(c, bed, 1.0f - smoothstep(kRiverHalfWidth - 2.5f, kRiverHalfWidth - 0.5f, d));
}

}  // namespace

osg::ref_ptr<osg::Group> buildValley() {
  const ValueNoise noise(kValleySeed);
  const int n = kValleyGrid;
  auto coord = [](int i) { return -kValleyHalf + kCell * static_cast<float>(i); };
  // Heights on the grid, rounded to centimetres first so normals and bridge agree with
  // the file.
  std::vector<float> heights(n * n);
  for (int j = 0; j < n; ++j)
    for (int i = 0; i < n; ++i)
      heights[j * n + i] = std::round(terrainHeight(noise, coord(i), coord(j)) * 100.0f) / 100.0f;
  auto height = [&](int i, int j) { return heights[j * n + i]; };

  Mesh terrain("terrain", {1, 1, 1, 1});
  for (int j = 0; j < n; ++j)
    for (int i = 0; i < n; ++i) {
      // Central differences (one-sided at the border) give smooth per-vertex normals.
      const int i0 = std::max(i - 1, 0), i1 = std::min(i + 1, n - 1);
      const int j0 = std::max(j - 1, 0), j1 = std::min(j + 1, n - 1);
      const float dx = (height(i1, j) - height(i0, j)) / (kCell * static_cast<float>(i1 - i0));
      const float dy = (height(i, j1) - height(i, j0)) / (kCell * static_cast<float>(j1 - j0));
      osg::Vec3 normal(-dx, -dy, 1.0f);
      normal.normalize();
      const osg::Vec3 p(coord(i), coord(j), height(i, j));
      terrain.addVertex(p, normal, terrainColor(p.x(), p.y(), p.z(), normal));
    }
  for (int j = 0; j + 1 < n; ++j)
    for (int i = 0; i + 1 < n; ++i) {
      const unsigned a = static_cast<unsigned>(j * n + i), b = a + 1;
      const unsigned c = b + static_cast<unsigned>(n), d = a + static_cast<unsigned>(n);
      terrain.addQuad(a, b, c, d);  // counter-clockwise seen from above
    }

  // Skirts down the four borders and a bottom plate make the terrain a closed solid.
  Mesh skirt("terrain-skirt", {0.42f, 0.34f, 0.26f, 1.0f});
  struct Border {
    int i0, j0, di, dj;  // start and step along the border, walking counter-clockwise
    osg::Vec3 outward;
  };
  const Border borders[] = {{0, 0, 1, 0, {0, -1, 0}},
                            {n - 1, 0, 0, 1, {1, 0, 0}},
                            {n - 1, n - 1, -1, 0, {0, 1, 0}},
                            {0, n - 1, 0, -1, {-1, 0, 0}}};
  for (const Border& b : borders) {
    const unsigned first = static_cast<unsigned>(skirt.vertexCount());
    for (int k = 0; k < n; ++k) {
      const int i = b.i0 + k * b.di, j = b.j0 + k * b.dj;
      skirt.addVertex({coord(i), coord(j), kSkirtBottom}, b.outward);
      skirt.addVertex({coord(i), coord(j), height(i, j)}, b.outward);
    }
    for (int k = 0; k + 1 < n; ++k) {
      const unsigned low = first + static_cast<unsigned>(2 * k);
      skirt.addQuad(low, low + 2, low + 3, low + 1);
    }
  }
  {
    const float h = kValleyHalf;
    const osg::Vec3 down(0, 0, -1);
    const unsigned a = skirt.addVertex({-h, -h, kSkirtBottom}, down);
    const unsigned b = skirt.addVertex({-h, h, kSkirtBottom}, down);
    const unsigned c = skirt.addVertex({h, h, kSkirtBottom}, down);
    const unsigned d = skirt.addVertex({h, -h, kSkirtBottom}, down);
    skirt.addQuad(a, b, c, d);
  }

  // Bridge across the river at y = kBridgeY: deck resting on abutments on both banks, a
  // pier in the river bed, parapets along both edges. Its ends sit on grid vertices.
  Mesh bridge("bridge", {0.62f, 0.58f, 0.52f, 1.0f});
  const int jb = static_cast<int>(std::lround((kBridgeY + kValleyHalf) / kCell));
  const int ic = static_cast<int>(std::lround((valleyCenterX(kBridgeY) + kValleyHalf) / kCell));
  const int reach = static_cast<int>(std::ceil((kRiverHalfWidth + 2.0f) / kCell));
  const float x0 = coord(ic - reach), x1 = coord(ic + reach), y = coord(jb);
  float bedLow = height(ic, jb);
  for (int i = ic - reach; i <= ic + reach; ++i) bedLow = std::min(bedLow, height(i, jb));
  const float bankLow = std::min(height(ic - reach, jb), height(ic + reach, jb));
  const float deckTop = std::max(height(ic - reach, jb), height(ic + reach, jb)) + 0.6f;
  const float deckBottom = deckTop - 0.5f, halfWidth = 1.8f;
  addBox(bridge, {x0 - 1.0f, y - halfWidth, deckBottom}, {x1 + 1.0f, y + halfWidth, deckTop});
  for (const float side : {-1.0f, 1.0f}) {
    const float e = y + side * halfWidth, inner = e - side * 0.25f;
    addBox(bridge, {x0 - 1.0f, std::min(e, inner), deckTop},
           {x1 + 1.0f, std::max(e, inner), deckTop + 1.0f});
  }
  for (const float end : {x0, x1})
    addBox(bridge, {end - 1.0f, y - halfWidth, bankLow - 1.0f},
           {end + 1.0f, y + halfWidth, deckBottom});
  const float mid = coord(ic);
  addBox(bridge, {mid - 0.6f, y - 1.2f, bedLow - 0.5f}, {mid + 0.6f, y + 1.2f, deckBottom});

  osg::ref_ptr<osg::Group> valley = sceneRoot("valley");
  for (const Mesh* mesh : {&terrain, &skirt, &bridge}) mesh->addTo(*valley);
  return valley;
}

}  // namespace camctl::scenes
