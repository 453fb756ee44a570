#pragma once
// GLSL sources of the node kit. Every file of shaders/ is embedded into the library at
// build time (shaders/EmbedShaders.cmake); a file of the same name found at run time
// replaces the embedded text, so shaders can be edited without rebuilding:
//   1. $CAMCTL_SHADER_DIR/<name>
//   2. osgDB's data file path: camctl/shaders/<name>, then <name>
#include <string>

#include <osg/Shader>
#include <osg/ref_ptr>

namespace osgCamCtl {

// The source text of shader file `name` (e.g. "stereo_eye.vert"). Throws camctl::Error
// when no file of that name is embedded or found.
std::string shaderSource(const std::string& name);

// An osg::Shader of `type` from shaderSource(name), named after the file.
osg::ref_ptr<osg::Shader> loadShader(osg::Shader::Type type, const std::string& name);

}  // namespace osgCamCtl
