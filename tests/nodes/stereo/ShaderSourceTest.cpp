// Shaders are embedded into the library and can be replaced from disk.
#include "osgCamCtl/ShaderSource.h"

#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>

#include "camctl/Error.h"

TEST(ShaderSource, EmbeddedSourcesAreTheShaderFiles) {
  const std::string embedded = osgCamCtl::shaderSource("stereo_update.frag");
  std::ifstream file(std::string(CAMCTL_SOURCE_DIR) + "/shaders/stereo_update.frag");
  std::string onDisk((std::istreambuf_iterator<char>(file)), std::istreambuf_iterator<char>());
  EXPECT_EQ(embedded, onDisk);
  EXPECT_NE(osgCamCtl::shaderSource("stereo_eye.vert").find("camctl_eyeSign"), std::string::npos);
}

TEST(ShaderSource, DirectoryFromTheEnvironmentOverrides) {
  const std::filesystem::path dir =
      std::filesystem::temp_directory_path() / "camctl_shader_override_test";
  std::filesystem::create_directories(dir);
  std::ofstream(dir / "copy_texels.frag") << "// replaced\n";
  ::setenv("CAMCTL_SHADER_DIR", dir.c_str(), 1);
  EXPECT_EQ(osgCamCtl::shaderSource("copy_texels.frag"), "// replaced\n");
  ::unsetenv("CAMCTL_SHADER_DIR");
  EXPECT_NE(osgCamCtl::shaderSource("copy_texels.frag"), "// replaced\n");
  std::filesystem::remove_all(dir);
}

TEST(ShaderSource, UnknownNameThrows) {
  EXPECT_THROW(osgCamCtl::shaderSource("no_such_shader.frag"), camctl::Error);
}
