#pragma once
// Scenes the tests and the report share for the hard cases: geometry where an approximation
// is known to struggle, built the same way wherever it is measured.
namespace td {

class Scene;

// A floor 40 x 40 at y = 0 and, when `wall`, a wall 1 high, 4 deep and 20 long standing on it,
// its face the plane x = 0 (grey Phong, no camera): an open floor, where AO must stay exactly
// 1 at any angle, and a crease, where it must fall towards the corner.
void addFloorAndWall(Scene& scene, bool wall = true);

// Sun shadows' hard cases: the same 40 x 40 floor, a 2-unit box standing on it at the origin
// and a wall 0.4 x 3 x 8 centred at (6, 1.5, 0) whose face x = 5.8 looks at the sun, which
// shines from kShadowCaseTowardsSun (left, above, behind) and casts (Light::castShadows).
// Acne shows on the lit floor, box top and wall face; peter-panning as a lit gap between the
// box's base and its shadow. No camera.
inline constexpr float kShadowCaseTowardsSun[3] = {-1.0f, 1.2f, -0.5f};
void addSunShadowCase(Scene& scene);

}  // namespace td
