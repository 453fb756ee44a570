// ShaderScripts on crafted text: surfaceparms become Quake 3's flags by q3map2's rule, the
// first stage's blendFunc and any alphaFunc make a shader non-opaque, comments, quotes and
// nested braces are read as Quake reads them, and garbage gives problems, never a crash.
// On OpenArena's archives: the common shaders read as the game defines them.
#include "osgCamCtl/levels/ShaderScripts.h"

#include <gtest/gtest.h>

#include <random>
#include <string>

#include "OpenArenaTestSupport.h"
#include "osgCamCtl/levels/Q3Flags.h"

using namespace openarena_test;
using osgCamCtl::Q3Contents;
using osgCamCtl::Q3Surface;
using osgCamCtl::ShaderScript;
using osgCamCtl::ShaderScripts;

TEST(ShaderScripts, SurfaceParmsAndStagesBecomeFlags) {
  ShaderScripts scripts;
  scripts.parse(R"(
// a comment { with a brace
textures/Test/Clip
{
	surfaceparm nodraw /* block
	comment */ surfaceparm nonsolid
	surfaceparm playerclip
}
textures/test/water { surfaceparm trans surfaceparm water
  { map "textures/test/water.tga" blendFunc GL_ONE GL_SRC_ALPHA }
}
textures/test/wall
{
	qer_editorimage textures/test/wall.tga
	{ map $lightmap rgbGen identity }
	{ map textures/test/wall.tga blendFunc GL_DST_COLOR GL_ZERO }
}
textures/test/grate { cull none { map textures/test/grate.tga alphaFunc GE128 depthWrite }
	{ map $lightmap blendFunc filter depthFunc equal } }
textures/test/sky { surfaceparm sky surfaceparm noimpact skyparms env/test/sky - - }
textures/test/opaqueblend { { map a.tga blendfunc gl_one gl_zero } }
)");
  EXPECT_EQ(scripts.size(), 6u);
  EXPECT_EQ(scripts.problems(), 0u);
  const ShaderScript* clip = scripts.find("TEXTURES/test/clip");
  ASSERT_TRUE(clip);
  EXPECT_EQ(clip->contentFlags, Q3Contents::PlayerClip);  // not solid: nonsolid, playerclip
  EXPECT_EQ(clip->surfaceFlags, Q3Surface::NoDraw | Q3Surface::NonSolid);
  const ShaderScript* water = scripts.find("textures/test/water");
  ASSERT_TRUE(water);
  EXPECT_EQ(water->contentFlags, Q3Contents::Water | Q3Contents::Translucent);
  EXPECT_TRUE(water->blended);
  EXPECT_FALSE(water->opaque());
  const ShaderScript* wall = scripts.find("textures/test/wall");
  ASSERT_TRUE(wall);  // a later stage's filter multiplies an opaque first stage
  EXPECT_EQ(wall->contentFlags, Q3Contents::Solid);
  EXPECT_TRUE(wall->opaque());
  EXPECT_TRUE(scripts.find("textures/test/grate")->alphaTested);
  EXPECT_FALSE(scripts.find("textures/test/grate")->opaque());
  const ShaderScript* sky = scripts.find("textures/test/sky");
  ASSERT_TRUE(sky);
  EXPECT_EQ(sky->surfaceFlags, Q3Surface::Sky | Q3Surface::NoImpact);
  EXPECT_EQ(sky->skyBox, "env/test/sky");
  EXPECT_TRUE(sky->opaque());
  EXPECT_TRUE(scripts.find("textures/test/opaqueblend")->opaque());
  // The image each draws: the first stage map past $lightmap, with its stage's blend.
  EXPECT_EQ(water->image, "textures/test/water.tga");
  EXPECT_FALSE(water->additive);
  EXPECT_EQ(wall->image, "textures/test/wall.tga");
  EXPECT_EQ(scripts.find("textures/test/grate")->image, "textures/test/grate.tga");
  EXPECT_EQ(sky->image, "");
  ShaderScripts images;
  images.parse(R"(beam { qer_editorimage e.jpg { map b.jpg blendFunc GL_ONE GL_ONE } }
flame { { animMap 10 f1.tga f2.tga blendfunc add } }
editor { qer_editorimage textures/e.tga { map $lightmap } })");
  EXPECT_EQ(images.find("beam")->image, "b.jpg");
  EXPECT_TRUE(images.find("beam")->additive);
  EXPECT_EQ(images.find("flame")->image, "f1.tga");
  EXPECT_TRUE(images.find("flame")->additive);
  EXPECT_EQ(images.find("editor")->image, "textures/e.tga");
  EXPECT_EQ(scripts.find("textures/test/missing"), nullptr);
  // A later definition replaces an earlier one.
  scripts.parse("textures/test/wall { surfaceparm nodraw }");
  EXPECT_EQ(scripts.find("textures/test/wall")->surfaceFlags, Q3Surface::NoDraw);
  EXPECT_EQ(scripts.size(), 6u);
}

TEST(ShaderScripts, GarbageGivesProblemsNotCrashes) {
  ShaderScripts scripts;
  scripts.parse("} } { surfaceparm nodraw } lonely words textures/ok { surfaceparm sky }");
  EXPECT_NE(scripts.find("textures/ok"), nullptr);  // read after the garbage
  EXPECT_EQ(scripts.find("textures/ok")->surfaceFlags, Q3Surface::Sky);
  EXPECT_GE(scripts.problems(), 3u);
  ShaderScripts cut;
  cut.parse("textures/cut { surfaceparm nonsolid { { { map x.tga \"unterminated");
  ASSERT_NE(cut.find("textures/cut"), nullptr);  // what it said before the end counts
  EXPECT_EQ(cut.find("textures/cut")->contentFlags, 0u);
  EXPECT_EQ(cut.problems(), 1u);
  ShaderScripts comment;
  comment.parse("textures/a { surfaceparm nodraw } /* never closed textures/b { }");
  EXPECT_EQ(comment.size(), 1u);
  ShaderScripts tooLong;
  tooLong.parse(std::string(ShaderScripts::kMaxTokenBytes * 4, 'x') + " { }");
  EXPECT_EQ(tooLong.problems(), 1u);
  ShaderScripts tooBig;
  tooBig.parse(std::string(ShaderScripts::kMaxScriptBytes + 1, ' '));
  EXPECT_EQ(tooBig.problems(), 1u);
  // Random bytes, and random tokens of the language: bounded, total.
  std::mt19937 random(18);
  const char* words[] = {"{",  "}",      "surfaceparm", "nodraw",  "\"",        "//",
                         "/*", "*/",     "blendFunc",   "\n",      "alphaFunc", "textures/x",
                         " ",  "GL_ONE", "\t",          "skyparms"};
  for (int trial = 0; trial < 200; ++trial) {
    std::string text;
    for (int i = 0; i < 400; ++i)
      text += trial % 2 ? std::string(1, static_cast<char>(random()))
                        : std::string(words[random() % std::size(words)]) + " ";
    ShaderScripts any;
    any.parse(text);
    EXPECT_LE(any.size(), 400u);
  }
}

TEST(ShaderScripts, OpenArenasCommonShadersReadAsTheGameDefinesThem) {
  REQUIRE_OPENARENA_DATA();
  TempFolder level;  // a level of its own beside the data folder, with a scripts/ folder
  fs::create_directories(level.path() / "maps");
  fs::create_directories(level.path() / "scripts");
  std::ofstream(level.path() / "scripts" / "mine.shader")
      << "textures/common/caulk { surfaceparm nodraw surfaceparm water }\n";
  const ShaderScripts scripts =
      ShaderScripts::forLevel(level.path() / "maps" / "x.bsp", kPackageData);
  EXPECT_GT(scripts.size(), 1000u);
  const ShaderScript* clip = scripts.find("textures/common/clip");
  ASSERT_TRUE(clip);
  EXPECT_TRUE(clip->contentFlags & Q3Contents::PlayerClip);
  EXPECT_FALSE(clip->contentFlags & Q3Contents::Solid);
  EXPECT_TRUE(clip->surfaceFlags & Q3Surface::NoDraw);
  const ShaderScript* hint = scripts.find("textures/common/hint");
  ASSERT_TRUE(hint);
  EXPECT_TRUE(hint->surfaceFlags & Q3Surface::Hint);
  const ShaderScript* beam = scripts.find("textures/sfx/beam");
  ASSERT_TRUE(beam);
  EXPECT_FALSE(beam->opaque());
  // The level's own script overrides the archives'.
  ASSERT_TRUE(scripts.find("textures/common/caulk"));
  EXPECT_TRUE(scripts.find("textures/common/caulk")->contentFlags & Q3Contents::Water);
}
