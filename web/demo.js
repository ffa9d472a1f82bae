// The demo page: the generated Rungholt-class city with an FPS camera and a panel. URL
// options: ?scale=0.05 (a smaller city; the scales ./teardrop demo generated are listed in
// city/scales.json), ?path=forward|deferred|ssao (or its older name ?renderer=), ?vis=..., ?shadows=auto|on|off, ?model=URL&files=a,b (any
// other model, e.g. the real Rungholt), ?size=WxH, ?capture=N (tests: fixed time steps).
// Once the first frame is drawn the viewer is window.teardropDemo.
import { create } from "./teardrop.js";

const params = new URLSearchParams(location.search);
const $ = (id) => document.getElementById(id);
const canvas = $("canvas"), loading = $("loading"), loadingText = $("loading-text");
const progress = $("progress"), status = $("status");

function showError(message) {
  window.teardropError = message;
  loading.hidden = false;
  progress.hidden = true;
  loadingText.className = "error";
  loadingText.textContent = message;
  status.className = "error";
  status.textContent = message;
}

function hexToRgb(hex) {
  const n = parseInt(hex.slice(1), 16);
  return [(n >> 16 & 255) / 255, (n >> 8 & 255) / 255, (n & 255) / 255];
}

async function scales() {
  try {
    const r = await fetch("city/scales.json");
    if (r.ok) return (await r.json()).scales;
  } catch {}
  return [];
}

async function main() {
  const [w, h] = (params.get("size") ?? "1280x720").split("x").map(Number);
  canvas.width = w;
  canvas.height = h;
  const pathAsked = params.get("path") ?? params.get("renderer");
  const path = pathAsked ?? "ssao";  // the scene file's choice
  const available = await scales();
  const scale = params.get("scale") ?? (available.includes("1") ? "1" : available[0] ?? "1");
  for (const s of available.length ? available : [scale]) {
    const o = document.createElement("option");
    o.value = o.textContent = s;
    $("scale").append(o);
  }
  $("scale").value = scale;
  $("path").value = path;
  if (params.has("vis")) $("vis").value = params.get("vis");

  const options = { path, overlay: false };
  if (params.has("vis")) options.vis = params.get("vis");
  if (params.has("shadows")) options.shadows = $("shadows").value = params.get("shadows");
  if (params.has("capture")) options.capture = Number(params.get("capture"));
  if (params.has("dt")) options.dt = Number(params.get("dt"));
  const viewer = await create(canvas, options);
  viewer.addEventListener("progress", ({ detail: p }) => {
    progress.value = p.total > 0 ? p.done / p.total : 0;
    const mb = (n) => (n / 1048576).toFixed(1);
    loadingText.textContent = p.unit === "bytes"
        ? `${p.stage}: ${mb(p.done)} / ${mb(p.total)} MiB (${Math.round(100 * progress.value)}%)`
        : `${p.stage}: ${p.done} / ${p.total} ${p.unit}`;
    (window.teardropProgress ??= []).push(p);
  });
  viewer.addEventListener("error", (e) => showError(e.detail.message));

  // The city is a scene file (scenes/demo-city.json, copied beside each generated scale):
  // its lights, camera and walking controller come from data. Another model (?model=) is
  // shown with the viewer's default lights and an orbit-framed walking camera.
  try {
    if (params.has("model")) {
      await viewer.load(params.get("model"),
                        { files: (params.get("files") ?? "").split(",").filter(Boolean) });
    } else {
      // Start standing in a street: gen-city writes one for each scale (city.view.json,
      // docs/city.md), since every scale has its streets elsewhere. A city generated before
      // that file existed starts from the generic view over the bounds. Fetched (100 bytes)
      // before the model, so the camera is placed before the first frame of the city is drawn.
      const view = await fetch(`city/${scale}/city.view.json`).then((r) => (r.ok ? r.json() : null), () => null);
      await viewer.loadScene(`city/${scale}/scene.json`, { files: ["city.tdmesh", "city_atlas.png"] });
      if (view) viewer.setCamera(view.eye, view.target);
      else viewer.streetView();
    }
  } catch (e) {
    if (!params.has("model") && /HTTP 404/.test(e.message))
      return showError(`${e.message}\nThis city scale was not generated: run ./teardrop demo --scales ${scale}`);
    return showError(e.message);
  }
  if (pathAsked) viewer.setPath(path);
  if (params.has("vis")) viewer.setVis(params.get("vis"));
  loading.hidden = true;

  const apply = () => {
    viewer.setPath($("path").value);
    viewer.setVis($("vis").value);
    viewer.setSsao({ samples: Number($("ao-samples").value), radius: Number($("ao-radius").value) });
    viewer.setShadows($("shadows").value);
  };
  for (const id of ["path", "vis", "ao-samples", "ao-radius", "shadows"]) $(id).addEventListener("input", apply);
  for (const i of [0, 1])
    $("light" + i).addEventListener("input", (e) => viewer.setLight(i, { color: hexToRgb(e.target.value) }));
  $("scale").addEventListener("change", (e) => {
    params.set("scale", e.target.value);
    location.search = params.toString();
  });
  document.addEventListener("keydown", (e) => {
    if (e.key === "h" || e.key === "H") $("help").hidden = !$("help").hidden;
  });

  let lastFrames = 0, lastTime = performance.now();
  const tick = () => {
    if (viewer.error) return showError(viewer.error);
    const frames = viewer.frames;
    if (frames > 0) {
      const s = viewer.stats();
      const now = performance.now();
      const fps = (frames - lastFrames) / ((now - lastTime) / 1000);
      lastFrames = frames;
      lastTime = now;
      $("stats").textContent =
          `frame ${s.frame_ms.toFixed(1)} ms CPU  ${fps.toFixed(1)} fps\n` +
          `triangles ${s.triangles.toLocaleString()}\n` +
          `draw calls ${s.draw_calls}  chunks ${s.chunks_drawn}/${s.chunks_drawn + s.chunks_culled}\n` +
          `passes ${s.passes.join(", ")}\n` +
          `GPU ${(s.gpu_bytes / 1048576).toFixed(0)} MiB  (${s.api})`;
      window.teardropDemo = viewer;
      window.teardropFrames = frames;
    }
    setTimeout(tick, 500);
  };
  tick();
}

main().catch((e) => showError(e.message));
