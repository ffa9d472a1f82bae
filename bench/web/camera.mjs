// Teardrop's street view, written from the C++ (engine/scenes/BuiltinScenes.cpp,
// placeStreetCamera + fitClipPlanes) so every engine gets the same camera:
//   size   = max - min of the mesh bounds
//   target = (min.x + 0.5 size.x, min.y + 0.45 size.y, min.z + 0.5 size.z)
//   eye    = target + (-0.3 size.x, 0, +0.3 size.z)
//   far    = 1.01 x the distance from the eye to the farthest bounds corner, near = far / 10000
//   vertical field of view 45 degrees (Camera's default), up = +y.
// Float32 rounding (Math.fround) follows the C++ glm::vec3 arithmetic step by step.
const f = Math.fround;

// (This was the benchmark's "street" view until the generator wrote city.view.json; it is
// now --view corner: at scale 0.1 it faces one wall, at scale 1 it stands inside a house.)
export function cornerCamera(bounds) {
  const { min, max } = bounds;
  const size = [0, 1, 2].map((i) => f(max[i] - min[i]));
  const target = [f(min[0] + f(0.5 * size[0])), f(min[1] + f(0.45 * size[1])), f(min[2] + f(0.5 * size[2]))];
  const eye = [f(target[0] + f(-0.3 * size[0])), f(target[1] + 0), f(target[2] + f(0.3 * size[2]))];
  return cameraAt(bounds, eye, target);
}

// The street view: the camera gen-city writes as city.view.json (citygen/city/
// StreetView.cpp: a street near the centre, eye 1.7 blocks above it, looking along it), with
// the clip planes Teardrop's setCamera fits (fitClipPlanes) from that eye.
export function streetCamera(bounds, view) {
  return cameraAt(bounds, view.eye.map(f), view.target.map(f));
}

export function cameraAt(bounds, eye, target) {
  const { min, max } = bounds;
  let farthest = 0;
  for (let i = 0; i < 8; ++i) {
    const c = [i & 1 ? max[0] : min[0], i & 2 ? max[1] : min[1], i & 4 ? max[2] : min[2]];
    farthest = Math.max(farthest, Math.hypot(c[0] - eye[0], c[1] - eye[1], c[2] - eye[2]));
  }
  const far = f(Math.max(f(farthest * 1.01), 1e-3));
  return { eye, target, up: [0, 1, 0], fovY: 45, near: f(far * 1e-4), far };
}

// The scene's lights (BuiltinScenes.cpp addKeyAndFill), in the engines' terms: directions the
// light travels along (unit), colours as the sRGB numbers the C++ passes to srgb(), and the
// ambient terms (linear, per light: 0.06 sun + 0.02 fill, times the material's Ka = 1).
const norm = (v) => { const l = Math.hypot(...v); return v.map((x) => x / l); };
export const LIGHTS = {
  sun: { direction: norm([-0.5, -1, -0.35]), srgb: [1, 0.96, 0.88], specular: true },
  fill: { direction: norm([0.6, -0.3, 0.8]), srgb: [0.35, 0.42, 0.55], specular: false },
  ambientLinear: 0.08,
  backgroundSrgb: [0.12, 0.14, 0.18],
};

// Teardrop's SSAO defaults (README: --ao-samples 16, --ao-radius 0.5 world units), which the
// peers' AO passes are set to where they have the same knob.
export const AO = { samples: 16, radius: 0.5 };
