#include "SkyBoxState.h"

#include <osg/Program>
#include <osg/Shader>
#include <osg/Texture2D>
#include <osg/Uniform>
#include <osgDB/ReadFile>

#include <array>

namespace osgCamCtl::detail {

namespace {

// Model space is the plugin's (Quake units in metres, y negated): the direction from the eye
// to the vertex there, interpolated, is the view direction at each pixel.
constexpr const char* kVertex = R"(#version 120
varying vec3 direction;
void main() {
  vec3 eye = (gl_ModelViewMatrixInverse * vec4(0.0, 0.0, 0.0, 1.0)).xyz;
  direction = gl_Vertex.xyz - eye;
  gl_Position = ftransform();
}
)";

// tr_sky.c: on side i the point (s, t) of [-1, 1]² lies at st_to_vec[i]; images are read
// bottom-up by OSG, so Quake's 1 - (t + 1) / 2 from the top is (t + 1) / 2 here.
constexpr const char* kFragment = R"(#version 120
uniform sampler2D rt, bk, lf, ft, up, dn;
varying vec3 direction;
vec2 at(float s, float t) { return vec2(s + 1.0, t + 1.0) * 0.5; }
void main() {
  vec3 d = vec3(direction.x, -direction.y, direction.z);
  vec3 a = abs(d);
  vec4 c;
  if (a.x >= a.y && a.x >= a.z) {
    d /= a.x;
    c = d.x > 0.0 ? texture2D(rt, at(-d.y, d.z)) : texture2D(bk, at(d.y, d.z));
  } else if (a.y >= a.z) {
    d /= a.y;
    c = d.y > 0.0 ? texture2D(lf, at(d.x, d.z)) : texture2D(ft, at(-d.x, d.z));
  } else {
    d /= a.z;
    c = d.z > 0.0 ? texture2D(up, at(-d.y, -d.x)) : texture2D(dn, at(-d.y, d.x));
  }
  gl_FragColor = vec4(c.rgb, 1.0);
}
)";

osg::ref_ptr<osg::Image> readSide(const std::filesystem::path& root, const std::string& name) {
  for (const char* extension : {".tga", ".jpg"}) {
    const std::filesystem::path file = root / (name + extension);
    std::error_code error;
    if (!std::filesystem::is_regular_file(file, error)) continue;
    if (osg::ref_ptr<osg::Image> image = osgDB::readRefImageFile(file.string())) return image;
  }
  return nullptr;
}

}  // namespace

osg::ref_ptr<osg::StateSet> SkyBoxState::create(const std::filesystem::path& root,
                                                const std::string& box) {
  constexpr std::array<const char*, 6> kSides = {"rt", "bk", "lf", "ft", "up", "dn"};
  osg::ref_ptr<osg::StateSet> state = new osg::StateSet;
  for (unsigned unit = 0; unit < kSides.size(); ++unit) {
    osg::ref_ptr<osg::Image> image = readSide(root, box + "_" + kSides[unit]);
    if (!image) return nullptr;
    osg::ref_ptr<osg::Texture2D> texture = new osg::Texture2D(image.get());
    texture->setWrap(osg::Texture::WRAP_S, osg::Texture::CLAMP_TO_EDGE);
    texture->setWrap(osg::Texture::WRAP_T, osg::Texture::CLAMP_TO_EDGE);
    state->setTextureAttributeAndModes(unit, texture.get(), osg::StateAttribute::ON);
    state->addUniform(new osg::Uniform(kSides[unit], static_cast<int>(unit)));
  }
  osg::ref_ptr<osg::Program> program = new osg::Program;
  program->addShader(new osg::Shader(osg::Shader::VERTEX, kVertex));
  program->addShader(new osg::Shader(osg::Shader::FRAGMENT, kFragment));
  state->setAttributeAndModes(program.get());
  return state;
}

}  // namespace osgCamCtl::detail
