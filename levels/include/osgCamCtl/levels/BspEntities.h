#pragma once
// The entities of a .bsp's entity lump ({ "key" "value" … } blocks) as key → value maps, for
// what BspLevelGeometry needs beyond the spawn points (BspSpawnPoints): which brush model
// ("*N") an entity owns, and where items and weapons lie.
#include <map>
#include <string>
#include <string_view>
#include <vector>

namespace osgCamCtl {

class BspEntities {
 public:
  using Entity = std::map<std::string, std::string, std::less<>>;
  // Throws camctl::Error naming `name` for malformed text (an unterminated quote or entity).
  static std::vector<Entity> parse(std::string_view text, std::string_view name);
};

}  // namespace osgCamCtl
