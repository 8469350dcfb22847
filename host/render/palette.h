#pragma once
// The few colours every picture shares, so that red means the same thing in each of them.
#include <glm/vec3.hpp>

namespace sdm::palette {

inline constexpr glm::vec3 kBackground{1.0f, 1.0f, 1.0f};
inline constexpr glm::vec3 kGrey{0.78f, 0.78f, 0.78f};         // a plain shaded surface
inline constexpr glm::vec3 kRed{0.9f, 0.1f, 0.08f};            // seen from behind, or flipped
inline constexpr glm::vec3 kGhost{0.35f, 0.55f, 0.95f};        // the target, faint
inline constexpr glm::vec3 kText{0.2f, 0.2f, 0.2f};
// Anchor vs free: blue and orange of the Okabe-Ito set (told apart with any colour vision, and
// neither is the red of a flipped face).
inline constexpr glm::vec3 kAnchor{0.0f, 0.45f, 0.70f};
inline constexpr glm::vec3 kFree{0.90f, 0.62f, 0.0f};

}  // namespace sdm::palette
