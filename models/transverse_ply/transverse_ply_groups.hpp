#pragma once
// Particle groups of the transverse ply generator, shared with its analysis:
// bit k of ParticleState::group is membership of group_names()[k].

#include <cstdint>
#include <string>
#include <vector>

namespace fracdem::transverse_ply {

inline constexpr std::uint32_t kRails = 1u << 0;
inline constexpr std::uint32_t kRailBottom = 1u << 1;
inline constexpr std::uint32_t kRailTop = 1u << 2;
inline constexpr std::uint32_t kPly = 1u << 3;
inline constexpr std::uint32_t kBottomRow = 1u << 4;  // fibres next to the bottom interface
inline constexpr std::uint32_t kTopRow = 1u << 5;     // fibres next to the top interface

inline std::vector<std::string> group_names() {
  return {"rails", "rail_bottom", "rail_top", "ply", "bottom_row", "top_row"};
}

}  // namespace fracdem::transverse_ply
