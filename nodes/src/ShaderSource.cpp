#include "osgCamCtl/ShaderSource.h"

#include <osgDB/FileUtils>

#include <cstdlib>
#include <fstream>
#include <sstream>

#include "camctl/Error.h"

namespace osgCamCtl {

namespace detail {
const char* embeddedShader(const char* name);  // generated: EmbeddedShaders.cpp
}

namespace {

bool readFile(const std::string& path, std::string& text) {
  std::ifstream in(path, std::ios::binary);
  if (!in) return false;
  std::ostringstream buffer;
  buffer << in.rdbuf();
  text = buffer.str();
  return true;
}

}  // namespace

std::string shaderSource(const std::string& name) {
  std::string text;
  if (const char* dir = std::getenv("CAMCTL_SHADER_DIR"); dir && *dir) {
    std::string path(dir);
    path += '/';
    path += name;
    if (readFile(path, text)) return text;
  }
  std::string found = osgDB::findDataFile(std::string("camctl/shaders/").append(name));
  if (found.empty()) found = osgDB::findDataFile(name);
  if (!found.empty() && readFile(found, text)) return text;
  if (const char* embedded = detail::embeddedShader(name.c_str())) return embedded;
  std::string message("osgCamCtl: no shader named '");
  message += name;
  message += "' (not embedded, not in $CAMCTL_SHADER_DIR or the osgDB data path)";
  throw camctl::Error(message);
}

osg::ref_ptr<osg::Shader> loadShader(osg::Shader::Type type, const std::string& name) {
  osg::ref_ptr<osg::Shader> shader = new osg::Shader(type, shaderSource(name));
  shader->setName(name);
  return shader;
}

}  // namespace osgCamCtl
