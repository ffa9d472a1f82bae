// Shared by the peer pages: the URL options, the flat city arrays (written by flatten.mjs
// from the exact .tdmesh) and colour helpers.
//   ?data=URL_OF_FLAT_FOLDER/  &mode=forward|ssao|n8ao|...  &pieces=1 (one mesh per .tdmesh
//   piece, ~600, with its bounds, like Teardrop; default one mesh per material group)
//   &frames=N &warmup=N (harness.js)  &size=1280x720
export const params = new URLSearchParams(location.search);
export const [WIDTH, HEIGHT] = (params.get("size") ?? "1280x720").split("x").map(Number);
export const MODE = params.get("mode") ?? "forward";
export const PIECES = params.get("pieces") === "1";
export const DATA = params.get("data") ?? "../data/0.1/flat/";

export function canvas() {
  const c = document.getElementById("canvas");
  c.width = WIDTH;
  c.height = HEIGHT;
  c.style.width = WIDTH + "px";
  c.style.height = HEIGHT + "px";
  return c;
}

async function bytes(url) {
  const r = await fetch(url);
  if (!r.ok) throw new Error(`${url}: HTTP ${r.status}`);
  return r.arrayBuffer();
}

// meta.json and the arrays (all downloads in parallel), as typed arrays.
export async function loadFlat(base = DATA) {
  const meta = await (await fetch(base + "meta.json")).json();
  const f = meta.files;
  const [p, n, u, i32, i16] = await Promise.all([f.positions, f.normals, f.uvs, PIECES ? null : f.indices32,
                                                 PIECES ? f.indices16 : null].map((x) => x ? bytes(base + x) : null));
  window.bench?.mark("downloaded");
  return {
    meta, atlasUrl: base + "../" + meta.materials[0].diffuseMap,
    positions: new Float32Array(p), normals: new Float32Array(n), uvs: new Float32Array(u),
    indices32: i32 && new Uint32Array(i32), indices16: i16 && new Uint16Array(i16),
  };
}

// The meshes to build: per material group (Uint32 indices relative to the group's first
// vertex) or per piece (Uint16 indices relative to the piece's first vertex, with bounds).
export function parts(city) {
  const { meta } = city;
  const list = PIECES ? meta.pieces.map((p) => ({ ...p, material: meta.groups[p.group].material }))
                      : meta.groups.map((g) => ({ ...g, bounds: null }));
  return list.map((x) => ({
    name: x.name, material: x.material, bounds: x.bounds ?? groupBounds(meta, x),
    positions: city.positions.subarray(3 * x.vertexStart, 3 * (x.vertexStart + x.vertexCount)),
    normals: city.normals.subarray(3 * x.vertexStart, 3 * (x.vertexStart + x.vertexCount)),
    uvs: city.uvs.subarray(2 * x.vertexStart, 2 * (x.vertexStart + x.vertexCount)),
    indices: (PIECES ? city.indices16 : city.indices32).subarray(x.indexStart, x.indexStart + x.indexCount),
    vertexCount: x.vertexCount,
  }));
}

function groupBounds(meta, g) {
  const b = [Infinity, Infinity, Infinity, -Infinity, -Infinity, -Infinity];
  for (const p of meta.pieces) {
    if (meta.groups[p.group] !== g && meta.groups[p.group].material !== g.material) continue;
    for (let i = 0; i < 3; ++i) { b[i] = Math.min(b[i], p.bounds[i]); b[i + 3] = Math.max(b[i + 3], p.bounds[i + 3]); }
  }
  return b;
}

export const srgbToLinear = (c) => (c <= 0.04045 ? c / 12.92 : Math.pow((c + 0.055) / 1.055, 2.4));
export const linear3 = (rgb) => rgb.map(srgbToLinear);

// The camera (see camera.mjs): ?view=street (default) stands in a street (the generator's
// city.view.json, meta.streetCamera); ?view=corner is the earlier rounds' view from the
// bounds (meta.camera); ?view=detail looks down into the streets near the centre (with the
// corner view's clip planes).
// ?camera={"eye","target","near","far"} (JSON) is any camera (the report's: camera.mjs cameraAt).
export function viewOf(meta) {
  if (params.has("camera")) return { up: [0, 1, 0], fovY: 45, ...JSON.parse(params.get("camera")) };
  const view = params.get("view") ?? "street";
  if (view === "corner") return meta.camera;
  if (view === "detail") return { ...meta.camera, ...DETAIL };
  if (!meta.streetCamera) throw new Error("meta.json has no street camera (no city.view.json beside the .tdmesh)");
  return meta.streetCamera;
}
export const DETAIL = { eye: [-28, 38, 30], target: [4, 6, 0] };
