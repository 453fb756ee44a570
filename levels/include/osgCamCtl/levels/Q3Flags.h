#pragma once
// Quake 3's content and surface flags (q_shared.h's CONTENTS_* and surfaceflags.h's SURF_*),
// as a .bsp's shader lump stores them per shader and the shader scripts' surfaceparms set
// them (ShaderScripts). Contents say what a volume is (solid, water, a clip brush); surface
// flags what a face is (sky, not drawn, not solid).
#include <cstdint>

namespace osgCamCtl {

struct Q3Contents {
  static constexpr std::uint32_t Solid = 0x1;
  static constexpr std::uint32_t Lava = 0x8;
  static constexpr std::uint32_t Slime = 0x10;
  static constexpr std::uint32_t Water = 0x20;
  static constexpr std::uint32_t Fog = 0x40;
  static constexpr std::uint32_t NotTeam1 = 0x80;
  static constexpr std::uint32_t NotTeam2 = 0x100;
  static constexpr std::uint32_t NoBotClip = 0x200;
  static constexpr std::uint32_t AreaPortal = 0x8000;
  static constexpr std::uint32_t PlayerClip = 0x10000;
  static constexpr std::uint32_t MonsterClip = 0x20000;
  static constexpr std::uint32_t Teleporter = 0x40000;
  static constexpr std::uint32_t JumpPad = 0x80000;
  static constexpr std::uint32_t ClusterPortal = 0x100000;
  static constexpr std::uint32_t DoNotEnter = 0x200000;
  static constexpr std::uint32_t BotClip = 0x400000;
  static constexpr std::uint32_t Mover = 0x800000;
  static constexpr std::uint32_t Origin = 0x1000000;
  static constexpr std::uint32_t Body = 0x2000000;
  static constexpr std::uint32_t Corpse = 0x4000000;
  static constexpr std::uint32_t Detail = 0x8000000;
  static constexpr std::uint32_t Structural = 0x10000000;
  static constexpr std::uint32_t Translucent = 0x20000000;
  static constexpr std::uint32_t Trigger = 0x40000000;
  static constexpr std::uint32_t NoDrop = 0x80000000;
  // The liquids and fog: volumes a camera may enter.
  static constexpr std::uint32_t Liquid = Lava | Slime | Water;
};

struct Q3Surface {
  static constexpr std::uint32_t NoDamage = 0x1;
  static constexpr std::uint32_t Slick = 0x2;
  static constexpr std::uint32_t Sky = 0x4;
  static constexpr std::uint32_t Ladder = 0x8;
  static constexpr std::uint32_t NoImpact = 0x10;
  static constexpr std::uint32_t NoMarks = 0x20;
  static constexpr std::uint32_t Flesh = 0x40;
  static constexpr std::uint32_t NoDraw = 0x80;
  static constexpr std::uint32_t Hint = 0x100;
  static constexpr std::uint32_t Skip = 0x200;
  static constexpr std::uint32_t NoLightmap = 0x400;
  static constexpr std::uint32_t PointLight = 0x800;
  static constexpr std::uint32_t MetalSteps = 0x1000;
  static constexpr std::uint32_t NoSteps = 0x2000;
  static constexpr std::uint32_t NonSolid = 0x4000;
  static constexpr std::uint32_t LightFilter = 0x8000;
  static constexpr std::uint32_t AlphaShadow = 0x10000;
  static constexpr std::uint32_t NoDynamicLight = 0x20000;
  static constexpr std::uint32_t Dust = 0x40000;
};

}  // namespace osgCamCtl
