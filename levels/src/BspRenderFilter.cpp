#include "osgCamCtl/levels/BspRenderFilter.h"

#include <osg/AlphaFunc>
#include <osg/BlendFunc>
#include <osg/Depth>
#include <osg/Geode>
#include <osg/Geometry>
#include <osg/NodeVisitor>
#include <osg/PolygonMode>
#include <osg/Texture2D>
#include <osgDB/ReadFile>

#include <filesystem>
#include <map>

#include <string>
#include <vector>

#include "SkyBoxState.h"
#include "camctl/Error.h"
#include "osgCamCtl/levels/Q3Flags.h"

namespace osgCamCtl {

namespace {

struct GeodeFinder : osg::NodeVisitor {
  GeodeFinder() : osg::NodeVisitor(TRAVERSE_ALL_CHILDREN) {}
  std::vector<osg::Geode*> geodes;
  void apply(osg::Geode& geode) override { geodes.push_back(&geode); }
};

// The face behind each of the plugin's drawables, in the order it adds them.
std::vector<int> drawableFaces(const BspLumps& lumps) {
  std::vector<int> faces;
  for (int type : {BspLumps::Mesh, BspLumps::Polygon})
    for (std::size_t f = 0; f < lumps.faces.size(); ++f)
      if (lumps.faces[f].type == type) faces.push_back(static_cast<int>(f));
  for (std::size_t f = 0; f < lumps.faces.size(); ++f) {
    const BspLumps::Face& face = lumps.faces[f];
    if (face.type != BspLumps::Patch) continue;
    const int pieces = ((face.patchWidth - 1) / 2) * ((face.patchHeight - 1) / 2);
    faces.insert(faces.end(), static_cast<std::size_t>(pieces), static_cast<int>(f));
  }
  return faces;
}

bool textured(const osg::Drawable& drawable) {
  const osg::StateSet* state = drawable.getStateSet();
  const auto* texture = state ? dynamic_cast<const osg::Texture*>(
                                    state->getTextureAttribute(0, osg::StateAttribute::TEXTURE))
                              : nullptr;
  return texture && texture->getImage(0);
}

// The plugin draws a polygon face as a triangle fan over its vertices; q3map2's merged (meta)
// surfaces are not fans of their vertices, so the fan covers holes and misses parts. The
// face's mesh vertices are its true triangles: they replace the fan. False if already done.
bool triangulate(osg::Drawable& drawable, const BspLumps& lumps, const BspLumps::Face& face) {
  auto* geometry = drawable.asGeometry();
  if (!geometry || geometry->getNumPrimitiveSets() != 1 || face.meshVertCount < 3) return false;
  const auto* fan = dynamic_cast<const osg::DrawArrays*>(geometry->getPrimitiveSet(0));
  if (!fan || fan->getMode() != osg::PrimitiveSet::TRIANGLE_FAN ||
      fan->getFirst() != face.firstVertex || fan->getCount() != face.vertexCount)
    return false;
  osg::ref_ptr<osg::DrawElementsUInt> triangles =
      new osg::DrawElementsUInt(osg::PrimitiveSet::TRIANGLES);
  for (int k = 0; k + 2 < face.meshVertCount; k += 3)
    for (int corner = 0; corner < 3; ++corner)
      triangles->push_back(static_cast<unsigned>(
          face.firstVertex +
          lumps.meshVerts[static_cast<std::size_t>(face.firstMeshVert + k + corner)]));
  geometry->setPrimitiveSet(0, triangles.get());
  return true;
}

// The textures of shaders whose name is no image but whose script draws one (beams, flames,
// terrain blends, windows), read once per filter from the level's folder (…/maps/x.bsp →
// …/): the image as written, else with Quake's other extension (.tga, then .jpg).
class ScriptTextures {
 public:
  ScriptTextures(const std::filesystem::path& root, const ShaderScripts& scripts)
      : _root(root), _scripts(scripts) {}

  osg::Texture2D* texture(const std::string& shader) {
    const auto [it, added] = _textures.try_emplace(shader);
    if (added) it->second = load(shader);
    return it->second.get();
  }

 private:
  osg::ref_ptr<osg::Texture2D> load(const std::string& shader) const {
    const ShaderScript* script = _scripts.find(shader);
    if (!script || script->image.empty()) return nullptr;
    const std::filesystem::path written = _root / script->image;
    std::filesystem::path stem = written;
    stem.replace_extension();
    for (const std::filesystem::path& file :
         {written, std::filesystem::path(stem.string() + ".tga"),
          std::filesystem::path(stem.string() + ".jpg")}) {
      std::error_code error;
      if (!std::filesystem::is_regular_file(file, error)) continue;
      if (osg::ref_ptr<osg::Image> image = osgDB::readRefImageFile(file.string())) {
        osg::ref_ptr<osg::Texture2D> texture = new osg::Texture2D(image.get());
        texture->setWrap(osg::Texture::WRAP_S, osg::Texture::REPEAT);
        texture->setWrap(osg::Texture::WRAP_T, osg::Texture::REPEAT);
        return texture;
      }
    }
    return nullptr;
  }

  std::filesystem::path _root;
  const ShaderScripts& _scripts;
  std::map<std::string, osg::ref_ptr<osg::Texture2D>> _textures;
};

// The sky box state of each sky shader whose skyParms name a far box with all six images.
class SkyBoxes {
 public:
  SkyBoxes(const std::filesystem::path& root, const ShaderScripts& scripts)
      : _root(root), _scripts(scripts) {}
  osg::StateSet* state(const std::string& shader) {
    const auto [it, added] = _states.try_emplace(shader);
    const ShaderScript* script = _scripts.find(shader);
    if (added && script && !script->skyBox.empty())
      it->second = detail::SkyBoxState::create(_root, script->skyBox);
    return it->second.get();
  }

 private:
  std::filesystem::path _root;
  const ShaderScripts& _scripts;
  std::map<std::string, osg::ref_ptr<osg::StateSet>> _states;
};

// Draws `drawable` with its script's image, blended as the script's stage blends: additive
// beams and flames, alpha-tested grates; the plugin's wireframe for untextured polygons goes.
// Unlit: the plugin binds no lightmap to faces it had no texture for.
void retexture(osg::Drawable& drawable, osg::Texture2D* texture, const ShaderScript& script,
               bool opaque) {
  osg::StateSet* state = drawable.getOrCreateStateSet();
  state->setTextureAttributeAndModes(0, texture, osg::StateAttribute::ON);
  state->removeAttribute(osg::StateAttribute::POLYGONMODE);
  if (script.alphaTested)
    state->setAttributeAndModes(new osg::AlphaFunc(osg::AlphaFunc::GEQUAL, 0.5f));
  if (opaque) return;
  state->setAttributeAndModes(script.additive
                                  ? new osg::BlendFunc(GL_ONE, GL_ONE)
                                  : new osg::BlendFunc(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA));
  state->setAttribute(new osg::Depth(osg::Depth::LESS, 0.0, 1.0, false));  // no depth writes
  state->setRenderingHint(osg::StateSet::TRANSPARENT_BIN);
}

}  // namespace

BspRenderFilter::Report BspRenderFilter::apply(osg::Node& level, const BspLevelGeometry& geometry) {
  const std::vector<int> faces = drawableFaces(geometry.lumps());
  GeodeFinder finder;
  level.accept(finder);
  osg::Geode* plugin = nullptr;
  for (osg::Geode* geode : finder.geodes)
    if (geode->getNumDrawables() == faces.size()) plugin = geode;
  if (!plugin)
    throw camctl::Error(
        "cannot filter the level's drawables: no node of " + std::to_string(faces.size()) +
        " drawables, as OSG's bsp plugin makes for this level, in '" + level.getName() + "'");
  const std::filesystem::path root = geometry.file().parent_path().parent_path();
  ScriptTextures textures(root, geometry.scripts());
  SkyBoxes skies(root, geometry.scripts());
  Report report;
  report.drawables = static_cast<unsigned>(faces.size());
  for (unsigned i = 0; i < plugin->getNumDrawables(); ++i) {
    osg::Drawable& drawable = *plugin->getDrawable(i);
    const BspLumps::Face& face = geometry.lumps().faces[static_cast<std::size_t>(faces[i])];
    if (face.type == BspLumps::Polygon && triangulate(drawable, geometry.lumps(), face))
      ++report.triangulated;
    const BspLevelGeometry::Shader& shader = geometry.shader(face.shader);
    const std::string& name = geometry.lumps().shaders[static_cast<std::size_t>(face.shader)].name;
    const bool clipOrTrigger = !(shader.contents & Q3Contents::Solid) &&
                               (shader.contents & (Q3Contents::PlayerClip | Q3Contents::Trigger));
    osg::StateSet* sky = shader.surface & Q3Surface::Sky ? skies.state(name) : nullptr;
    osg::Texture2D* texture = nullptr;
    if (!shader.drawn() || clipOrTrigger) {
      ++report.undrawn;
      drawable.setNodeMask(0);
    } else if (sky) {  // whether or not the plugin found an image of the shader's name
      drawable.setStateSet(sky);
      ++report.sky;
    } else if (textured(drawable)) {
      continue;
    } else if (!(shader.surface & Q3Surface::Sky) && (texture = textures.texture(name))) {
      retexture(drawable, texture, *geometry.scripts().find(name), shader.opaque);
      ++report.retextured;
    } else {
      ++report.untextured;
      drawable.setNodeMask(0);
    }
  }
  return report;
}

}  // namespace osgCamCtl
