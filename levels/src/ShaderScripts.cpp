#include "osgCamCtl/levels/ShaderScripts.h"

#include <algorithm>
#include <array>
#include <cctype>
#include <fstream>
#include <optional>
#include <sstream>
#include <utility>
#include <vector>

#include "Pk3Archive.h"
#include "camctl/Error.h"

namespace osgCamCtl {
namespace fs = std::filesystem;
namespace {

std::string lower(std::string_view text) {
  std::string out(text);
  std::transform(out.begin(), out.end(), out.begin(),
                 [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  return out;
}

// A surfaceparm: the flags it adds, and the contents it takes away (q3map2's
// game_quake3.h table; the ones for lighting and sounds only set their surface flag).
struct SurfaceParm {
  const char* name;
  std::uint32_t contentsAdded, contentsRemoved, surfaceAdded;
};
using C = Q3Contents;
using S = Q3Surface;
constexpr std::array<SurfaceParm, 36> kSurfaceParms = {{
    {"water", C::Water, C::Solid, 0},
    {"slime", C::Slime, C::Solid, 0},
    {"lava", C::Lava, C::Solid, 0},
    {"fog", C::Fog, C::Solid, 0},
    {"playerclip", C::PlayerClip, C::Solid, 0},
    {"monsterclip", C::MonsterClip, C::Solid, 0},
    {"botclip", C::BotClip, C::Solid, 0},
    {"nobotclip", C::NoBotClip, 0, 0},
    {"nonsolid", 0, C::Solid, S::NonSolid},
    {"trigger", C::Trigger, C::Solid, 0},
    {"trans", C::Translucent, 0, 0},
    {"detail", C::Detail, 0, 0},
    {"structural", C::Structural, 0, 0},
    {"areaportal", C::AreaPortal, C::Solid, 0},
    {"clusterportal", C::ClusterPortal, C::Solid, 0},
    {"donotenter", C::DoNotEnter, C::Solid, 0},
    {"origin", C::Origin, C::Solid, 0},
    {"nodrop", C::NoDrop, C::Solid, 0},
    {"teleporter", C::Teleporter, C::Solid, 0},
    {"jumppad", C::JumpPad, C::Solid, 0},
    {"sky", 0, 0, S::Sky},
    {"nodraw", 0, 0, S::NoDraw},
    {"hint", 0, 0, S::Hint},
    {"skip", 0, 0, S::Skip},
    {"slick", 0, 0, S::Slick},
    {"noimpact", 0, 0, S::NoImpact},
    {"nomarks", 0, 0, S::NoMarks},
    {"ladder", 0, 0, S::Ladder},
    {"nodamage", 0, 0, S::NoDamage},
    {"flesh", 0, 0, S::Flesh},
    {"nolightmap", 0, 0, S::NoLightmap},
    {"pointlight", 0, 0, S::PointLight},
    {"metalsteps", 0, 0, S::MetalSteps},
    {"nosteps", 0, 0, S::NoSteps},
    {"alphashadow", 0, 0, S::AlphaShadow},
    {"nodlight", 0, 0, S::NoDynamicLight},
}};

// Quake 3's tokens (COM_ParseExt): blank-separated words, "quoted" words, // and /* */
// comments; braces are tokens of their own even when glued to a word.
class Tokenizer {
 public:
  explicit Tokenizer(std::string_view text) : _text(text) {}
  std::size_t longTokens = 0;

  // The next token; with sameLine, none past the end of the current line.
  std::optional<std::string> next(bool sameLine) {
    if (_pushed) return std::exchange(_pushed, std::nullopt);
    if (!skipBlanks(sameLine)) return std::nullopt;
    const char c = _text[_at];
    if (c == '{' || c == '}') return std::string(1, _text[_at++]);
    std::string token;
    if (c == '"') {
      ++_at;
      while (_at < _text.size() && _text[_at] != '"' && _text[_at] != '\n')
        append(token, _text[_at++]);
      if (_at < _text.size() && _text[_at] == '"') ++_at;
      return token;
    }
    while (_at < _text.size() && !std::isspace(static_cast<unsigned char>(_text[_at])) &&
           _text[_at] != '{' && _text[_at] != '}' && !startsComment())
      append(token, _text[_at++]);
    return token;
  }

  // Gives `token` back: the next next() returns it.
  void pushBack(std::string token) { _pushed = std::move(token); }

 private:
  void append(std::string& token, char c) {
    if (token.size() < ShaderScripts::kMaxTokenBytes)
      token.push_back(c);
    else if (token.size() == ShaderScripts::kMaxTokenBytes && ++longTokens)
      token.push_back('\0');  // marks it cut once; such a name matches no shader
  }
  bool startsComment() const {
    return _text[_at] == '/' && _at + 1 < _text.size() &&
           (_text[_at + 1] == '/' || _text[_at + 1] == '*');
  }
  // Skips blanks and comments; false at the end (or, with sameLine, at a line's end).
  bool skipBlanks(bool sameLine) {
    while (_at < _text.size()) {
      const char c = _text[_at];
      if (c == '\n' && sameLine) return false;
      if (std::isspace(static_cast<unsigned char>(c)) || c == '\0') {
        ++_at;
      } else if (c == '/' && _at + 1 < _text.size() && _text[_at + 1] == '/') {
        while (_at < _text.size() && _text[_at] != '\n') ++_at;
      } else if (c == '/' && _at + 1 < _text.size() && _text[_at + 1] == '*') {
        const std::size_t end = _text.find("*/", _at + 2);
        const std::size_t stop = end == std::string_view::npos ? _text.size() : end + 2;
        // A block comment that spans a line ends the line for a same-line read.
        if (sameLine && _text.substr(_at, stop - _at).find('\n') != std::string_view::npos) {
          _at = stop;
          return false;
        }
        _at = stop;
      } else {
        return true;
      }
    }
    return false;
  }

  std::string_view _text;
  std::size_t _at = 0;
  std::optional<std::string> _pushed;
};

bool isKeyword(const std::string& token) {
  const std::string word = lower(token);
  return token == "{" || token == "}" || word == "surfaceparm" || word == "skyparms" ||
         word == "blendfunc" || word == "alphafunc" || word == "map" || word == "clampmap" ||
         word == "animmap" || word == "qer_editorimage";
}

// The arguments of a keyword this parser does not need: the rest of its line, as Quake skips
// them, but a keyword or brace on the same line (one-line shaders) is read after all.
void skipArguments(Tokenizer& tokens) {
  while (std::optional<std::string> token = tokens.next(true))
    if (isKeyword(*token)) {
      tokens.pushBack(std::move(*token));
      return;
    }
}

void applySurfaceParm(ShaderScript& shader, const std::string& parm) {
  for (const SurfaceParm& p : kSurfaceParms)
    if (parm == p.name) {
      shader.contentFlags = (shader.contentFlags | p.contentsAdded) & ~p.contentsRemoved;
      shader.surfaceFlags |= p.surfaceAdded;
    }
}

// blendFunc's arguments: a shorthand (add, filter, blend) or a source and destination
// factor; opaque only as GL_ONE GL_ZERO (the default).
struct Blend {
  bool blends = false, adds = false;
};
Blend blends(Tokenizer& tokens) {
  const std::optional<std::string> first = tokens.next(true);
  if (!first) return {};
  const std::string source = lower(*first);
  if (source == "add") return {true, true};
  if (source == "filter" || source == "blend") return {true, false};
  const std::optional<std::string> second = tokens.next(true);
  const std::string destination = second ? lower(*second) : "";
  return {!(source == "gl_one" && destination == "gl_zero"),
          source == "gl_one" && destination == "gl_one"};
}

// The body of one shader after its opening brace; false if the text ended inside it.
bool parseBody(Tokenizer& tokens, ShaderScript& shader) {
  int depth = 1, stage = 0, imageStage = 0;
  std::string editorImage;
  while (depth > 0) {
    const std::optional<std::string> token = tokens.next(false);
    if (!token) {
      if (shader.image.empty()) shader.image = editorImage;
      return false;
    }
    if (*token == "{") {
      if (++depth == 2) ++stage;
      continue;
    }
    if (*token == "}") {
      --depth;
      continue;
    }
    const std::string keyword = lower(*token);
    if (depth == 1 && keyword == "surfaceparm") {
      if (const std::optional<std::string> parm = tokens.next(true))
        applySurfaceParm(shader, lower(*parm));
    } else if (depth == 1 && keyword == "skyparms") {
      if (const std::optional<std::string> box = tokens.next(true); box && *box != "-")
        shader.skyBox = *box;
    } else if (depth == 1 && keyword == "qer_editorimage") {
      if (std::optional<std::string> image = tokens.next(true)) editorImage = std::move(*image);
    } else if (depth == 2 && (keyword == "map" || keyword == "clampmap" || keyword == "animmap")) {
      if (keyword == "animmap") tokens.next(true);  // its frequency, then the frames
      std::optional<std::string> image = tokens.next(true);
      if (image && !image->starts_with("$") && shader.image.empty()) {
        shader.image = std::move(*image);
        imageStage = stage;
      }
    } else if (depth == 2 && keyword == "blendfunc") {
      const Blend blend = blends(tokens);
      if (stage == 1) shader.blended = blend.blends;  // later stages blend onto the first
      if (stage == imageStage) shader.additive = blend.adds;
    } else if (depth == 2 && keyword == "alphafunc") {
      shader.alphaTested = true;
    }
    skipArguments(tokens);
  }
  if (shader.image.empty()) shader.image = editorImage;
  return true;
}

}  // namespace

void ShaderScripts::parse(std::string_view text) {
  if (text.size() > kMaxScriptBytes) {
    ++_problems;
    return;
  }
  Tokenizer tokens(text);
  std::optional<std::string> pending;  // a word read as a brace that may name the next shader
  for (;;) {
    std::optional<std::string> name = pending ? std::move(pending) : tokens.next(false);
    pending.reset();
    if (!name) break;
    if (*name == "{" || *name == "}") {  // a block without a name, or a stray brace
      ++_problems;
      ShaderScript ignored;
      if (*name == "{" && !parseBody(tokens, ignored)) break;
      continue;
    }
    std::optional<std::string> brace = tokens.next(false);
    if (!brace || *brace != "{") {  // a word that opens nothing: garbage
      ++_problems;
      if (brace && *brace != "}") pending = std::move(brace);
      continue;
    }
    ShaderScript shader;
    const bool complete = parseBody(tokens, shader);
    if (!complete) ++_problems;  // cut short: what it said so far still counts
    if (_shaders.size() < kMaxShaders || _shaders.count(lower(*name)))
      _shaders[lower(*name)] = shader;
    else
      ++_problems;
    if (!complete) break;
  }
  _problems += tokens.longTokens;
}

void ShaderScripts::addArchive(const fs::path& pk3) {
  const detail::Pk3Archive archive(pk3);
  for (const std::string& member : archive.names()) {
    const fs::path path(member);
    if (!member.starts_with("scripts/") || lower(path.extension().string()) != ".shader") continue;
    try {
      parse(archive.read(member, kMaxScriptBytes));
    } catch (const camctl::Error&) {
      ++_problems;  // one unreadable script: the others still count
    }
  }
}

void ShaderScripts::addFolder(const fs::path& folder) {
  std::error_code error;
  std::vector<fs::path> files;
  for (fs::directory_iterator it(folder, error), end; !error && it != end; it.increment(error))
    if (lower(it->path().extension().string()) == ".shader" && it->is_regular_file(error))
      files.push_back(it->path());
  std::sort(files.begin(), files.end());
  for (const fs::path& file : files) {
    if (fs::file_size(file, error) > kMaxScriptBytes || error) {
      ++_problems;
      continue;
    }
    std::ifstream in(file, std::ios::binary);
    std::ostringstream text;
    text << in.rdbuf();
    parse(text.str());
  }
}

ShaderScripts ShaderScripts::forLevel(const fs::path& bsp, const fs::path& dataDir) {
  ShaderScripts scripts;
  std::error_code error;
  if (!dataDir.empty() && fs::is_directory(dataDir, error)) {
    std::vector<fs::path> archives;
    for (fs::directory_iterator it(dataDir, error), end; !error && it != end; it.increment(error))
      if (lower(it->path().extension().string()) == ".pk3" && it->is_regular_file(error))
        archives.push_back(it->path());
    std::sort(archives.begin(), archives.end());  // Quake's order: later ones override
    for (const fs::path& archive : archives) scripts.addArchive(archive);
  }
  const fs::path own = fs::absolute(bsp, error).parent_path().parent_path() / "scripts";
  if (!fs::equivalent(own, dataDir / "scripts", error)) scripts.addFolder(own);
  return scripts;
}

const ShaderScript* ShaderScripts::find(std::string_view name) const {
  const auto it = _shaders.find(lower(name));
  return it == _shaders.end() ? nullptr : &it->second;
}

}  // namespace osgCamCtl
