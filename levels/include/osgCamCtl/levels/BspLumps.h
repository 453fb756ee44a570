#pragma once
// The lumps of a Quake 3 level (.bsp, IBSP 46) that its geometry and semantics need, read
// after BspFile::validate has checked every index in them: shaders (name, surface and content
// flags), planes, brushes and their sides, models, vertex positions, mesh vertices, faces
// and the entity text. Coordinates are Quake units as stored (right-handed, z up); every
// index a record holds is in range, so users index the vectors without further checks.
#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

#include <Eigen/Core>

namespace osgCamCtl {

struct BspLumps {
  struct Shader {  // 72 B: name[64], surfaceFlags, contentFlags
    std::string name;
    std::uint32_t surfaceFlags = 0, contentFlags = 0;
  };
  struct Plane {  // 16 B: normal[3], dist; a brush lies behind its sides: normal·p <= dist
    Eigen::Vector3f normal;
    float distance = 0;
  };
  struct Brush {  // 12 B
    int firstSide = 0, sideCount = 0, shader = 0;
  };
  struct BrushSide {  // 8 B
    int plane = 0, shader = 0;
  };
  struct Model {  // 40 B; model 0 is the world, the others the entities' brush models ("*N")
    Eigen::Vector3f mins, maxs;
    int firstFace = 0, faceCount = 0, firstBrush = 0, brushCount = 0;
  };
  enum FaceType : int { Polygon = 1, Patch = 2, Mesh = 3, Billboard = 4 };
  struct Face {  // 104 B
    int shader = 0, type = 0, firstVertex = 0, vertexCount = 0, firstMeshVert = 0,
        meshVertCount = 0, lightmap = -1, patchWidth = 0, patchHeight = 0;
  };

  std::string entities;
  std::vector<Shader> shaders;
  std::vector<Plane> planes;
  std::vector<Brush> brushes;
  std::vector<BrushSide> brushSides;
  std::vector<Model> models;
  std::vector<Eigen::Vector3f> vertices;  // 44 B records, their positions
  std::vector<int> meshVerts;             // offsets from a face's firstVertex
  std::vector<Face> faces;

  // Validates `file` (BspFile::validate), then reads it; throws camctl::Error naming it.
  static BspLumps read(const std::filesystem::path& file);
};

}  // namespace osgCamCtl
