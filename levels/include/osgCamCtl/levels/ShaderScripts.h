#pragma once
// Quake 3 shader scripts (scripts/*.shader): what each shader says about its surface beyond
// the .bsp's shader lump — its surfaceparms (nodraw, nonsolid, trans, sky, playerclip, water,
// fog, trigger, …, as Q3Surface / Q3Contents flags, by q3map2's rule: a shader is solid
// unless a parm such as nonsolid, water or playerclip takes that away) and whether it is
// opaque: its first stage drawn without blending (blendFunc other than GL_ONE GL_ZERO) and
// no stage alpha-tested (alphaFunc), not marked trans.
//
// The parser is bounded and total: any text, garbage included, gives a (possibly empty)
// set of shaders and a count of problems, never a crash or an exception; comments (//,
// /* */), quoted tokens, nested braces and unterminated blocks are handled, each script is
// at most kMaxScriptBytes, at most kMaxShaders are kept. Names are case-insensitive.
// A later definition of a name replaces an earlier one, so scripts are added from the lowest
// priority to the highest: the data folder's .pk3 archives in Quake's (alphabetical) order,
// then a scripts/ folder of the level's own.
#include <cstdint>
#include <filesystem>
#include <map>
#include <string>
#include <string_view>

#include "osgCamCtl/levels/Q3Flags.h"

namespace osgCamCtl {

struct ShaderScript {
  std::uint32_t surfaceFlags = 0;
  std::uint32_t contentFlags = Q3Contents::Solid;
  bool blended = false;      // its first stage blends with what lies behind
  bool alphaTested = false;  // a stage has holes (alphaFunc)
  std::string skyBox;        // skyParms' far box ("env/xxx"), empty when none
  // The image it draws: the first stage map (clampMap, animMap's first frame) that is not
  // $lightmap or $whiteimage, else qer_editorimage; as written (Quake tries .tga, then .jpg).
  std::string image;
  bool additive = false;  // that image's stage adds (blendFunc add, GL_ONE GL_ONE)
  bool opaque() const {
    return !(contentFlags & Q3Contents::Translucent) && !blended && !alphaTested;
  }
};

class ShaderScripts {
 public:
  static constexpr std::size_t kMaxScriptBytes = 4u << 20;
  static constexpr std::size_t kMaxShaders = 1u << 16;
  static constexpr std::size_t kMaxTokenBytes = 256;

  // Parses one script's text, adding (or replacing) its shaders. Never throws.
  void parse(std::string_view text);
  // Every scripts/*.shader member of one .pk3 archive, in the archive's order. Throws
  // camctl::Error for an archive that cannot be read.
  void addArchive(const std::filesystem::path& pk3);
  // Every *.shader file of a folder, sorted by name; a missing folder adds nothing.
  void addFolder(const std::filesystem::path& folder);
  // The scripts a level sees: the .pk3 archives of `dataDir` (empty: none), then the
  // scripts/ folder beside the folder holding the .bsp (…/maps/x.bsp → …/scripts/).
  static ShaderScripts forLevel(const std::filesystem::path& bsp,
                                const std::filesystem::path& dataDir);

  const ShaderScript* find(std::string_view name) const;
  std::size_t size() const { return _shaders.size(); }
  // Shaders cut short, stray braces, tokens too long, unreadable script files, …
  std::size_t problems() const { return _problems; }

 private:
  std::map<std::string, ShaderScript, std::less<>> _shaders;
  std::size_t _problems = 0;
};

}  // namespace osgCamCtl
