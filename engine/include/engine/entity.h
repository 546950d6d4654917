// Entity handles: small values (index + generation) that never dangle across a reset.
#pragma once

#include <cstdint>
#include <limits>

namespace engine {

/// Names one entity of a Registry; stale once that entity is destroyed (generation moves on).
struct Entity {
  std::uint32_t index = std::numeric_limits<std::uint32_t>::max();
  std::uint32_t generation = 0;

  friend constexpr bool operator==(Entity a, Entity b) = default;
  friend constexpr auto operator<=>(Entity a, Entity b) = default;
};

/// The handle that names no entity.
inline constexpr Entity kNullEntity{};

}  // namespace engine
