// The report's cameras for the browser half, computed as the native sections compute them so
// that both halves render the same views (float32 arithmetic step by step, as glm::vec3 does):
//   cityViews      bench/report/ReportWorkloads.cpp cityViews (street, above, far)
//   aoCameras      bench/report/AoSection.cpp Walk::place (the street walk, then above, far)
//   cityWalk       bench/CityWalk.h (the occlusion walk from a named view)
// Each camera is {name, eye, target}; the engine fits the clip planes itself (setCamera), and
// teardrop-ao-reference does the same for the reference (fitClipPlanes).
const f = Math.fround;
const add = (a, b) => a.map((x, i) => f(x + b[i]));
const sub = (a, b) => a.map((x, i) => f(x - b[i]));
const scale = (a, s) => a.map((x) => f(x * s));
const normalize = (v) => {
  const inv = f(1 / Math.sqrt(f(f(f(v[0] * v[0]) + f(v[1] * v[1])) + f(v[2] * v[2]))));
  return scale(v, inv);
};

// bounds: {min: [x,y,z], max: [x,y,z]} of the city (the load report's "bounds");
// street: city.view.json ({eye, target}).
export function cityViews(bounds, street) {
  const min = bounds.min.map(f), max = bounds.max.map(f);
  const centre = scale(add(min, max), 0.5), size = sub(max, min);
  const extent = Math.max(size[0], size[2]);
  const tenth = f(0.1), fifteen = f(0.15), nine = f(0.9), fortyFive = f(0.45);
  const aboveEye = [f(min[0] + f(tenth * size[0])), f(f(max[1] * 1.5) + f(tenth * extent)), f(min[2] + f(tenth * size[2]))];
  const aboveTarget = [f(centre[0] + f(fifteen * size[0])), min[1], f(centre[2] + f(fifteen * size[2]))];
  const farEye = add(centre, [f(-nine * extent), f(fortyFive * extent), f(-nine * extent)]);
  return [
    { name: "street", eye: street.eye.map(f), target: street.target.map(f) },
    { name: "above", eye: aboveEye, target: aboveTarget },
    { name: "far", eye: farEye, target: centre },
  ];
}

export const kAoWalkStep = 0.15;  // AoSection.cpp kWalkStep: units a frame, a run at 60 fps

// `streetFrames` frames walking down the street, then the views from above and far.
export function aoCameras(bounds, street, streetFrames) {
  const views = cityViews(bounds, street);
  const e = views[0].eye, t = views[0].target;
  const forward = normalize([f(t[0] - e[0]), 0, f(t[2] - e[2])]);
  const gaze = sub(t, e);
  const out = [];
  for (let k = 0; k < streetFrames; ++k) {
    const eye = add(e, scale(forward, f(f(kAoWalkStep) * k)));
    out.push({ name: `street-${k}`, eye, target: add(eye, gaze) });
  }
  return out.concat(views.slice(1));
}

// The occlusion walk (bench/CityWalk.h walkFrom + at/target): `frames` cameras from `view`.
export function cityWalk(view, frames) {
  const ahead = [f(view.target[0] - view.eye[0]), 0, f(view.target[2] - view.eye[2])];
  const forward = normalize(ahead);
  const lookAhead = f(Math.hypot(ahead[0], ahead[2]));
  const lookDown = f(view.eye[1] - view.target[1]);
  const step = f(0.15);
  const out = [];
  for (let k = 0; k < frames; ++k) {
    const at = add(view.eye, scale(forward, f(step * k)));
    const yaw = f(f(25 * Math.PI / 180) * f(Math.sin(f(f(2 * Math.PI) * k) / 240)));
    const c = f(Math.cos(yaw)), s = f(Math.sin(yaw));
    const dir = [f(f(forward[0] * c) - f(forward[2] * s)), 0, f(f(forward[0] * s) + f(forward[2] * c))];
    out.push({ name: `${view.name}-${k}`, eye: at, target: sub(add(at, scale(dir, lookAhead)), [0, lookDown, 0]) });
  }
  return out;
}

// A camera as teardrop-ao-reference's --camera takes it: enough digits that the float32 each
// number is read back as is the one the browser gets (setCamera converts to float32 too).
export function cameraArgument(c) {
  return [...c.eye, ...c.target].map((x) => f(x).toPrecision(9)).join(",");
}
