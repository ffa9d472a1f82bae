#pragma once
// Scenes the tests and the report share for the hard cases: geometry where an approximation
// is known to struggle, built the same way wherever it is measured.
namespace td {

class Scene;

// A floor 40 x 40 at y = 0 and, when `wall`, a wall 1 high, 4 deep and 20 long standing on it,
// its face the plane x = 0 (grey Phong, no camera): an open floor, where AO must stay exactly
// 1 at any angle, and a crease, where it must fall towards the corner.
void addFloorAndWall(Scene& scene, bool wall = true);

}  // namespace td
