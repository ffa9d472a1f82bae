// Teardrop for web pages: an ES module with one viewer per canvas.
//
//   import { create } from "./teardrop.js";
//   const viewer = await create(canvas, { renderer: "ssao" });
//   viewer.addEventListener("progress", (e) => console.log(e.detail));
//   await viewer.load("models/city.tdmesh", { files: ["city_atlas.png"] });
//   viewer.setRenderer("deferred");
//   console.log(viewer.stats());
//   viewer.destroy();
//
// or, without code: <teardrop-view src="models/city.tdmesh" files="city_atlas.png"
//                                  renderer="ssao" width="640" height="360"></teardrop-view>
//
// Each viewer is its own WebAssembly instance (own memory, own WebGL2 context), so several
// viewers on a page are independent, and destroy() gives the context and the memory back.
import createTeardropCore from "./teardrop-core.js";

const RENDERERS = ["forward", "deferred", "ssao"];

// Fetches `url` with progress: returns the bytes, calling onProgress(done, total) per chunk.
async function fetchBytes(url, onProgress) {
  let response;
  try {
    response = await fetch(url);
  } catch (e) {
    throw new Error(`${url}: download failed (${e.message})`);
  }
  if (!response.ok) throw new Error(`${url}: HTTP ${response.status} ${response.statusText}`);
  const total = Number(response.headers.get("Content-Length")) || 0;
  if (!response.body) {
    const bytes = new Uint8Array(await response.arrayBuffer());
    onProgress(bytes.length, bytes.length);
    return bytes;
  }
  const reader = response.body.getReader();
  const parts = [];
  let done = 0;
  for (;;) {
    const { value, done: end } = await reader.read();
    if (end) break;
    parts.push(value);
    done += value.length;
    onProgress(done, Math.max(total, done));
  }
  if (total && done < total) throw new Error(`${url}: truncated download (${done} of ${total} bytes)`);
  const bytes = new Uint8Array(done);
  let at = 0;
  for (const p of parts) {
    bytes.set(p, at);
    at += p.length;
  }
  return bytes;
}

function baseOf(url) {
  const clean = url.split("?")[0];
  return clean.includes("/") ? clean.slice(0, clean.lastIndexOf("/") + 1) : "";
}
function nameOf(url) {
  return url.split("?")[0].split("/").pop();
}

export class Viewer extends EventTarget {
  // Use create(): the engine starts asynchronously.
  constructor(canvas, core) {
    super();
    this.canvas = canvas;
    this._core = core;
    this._destroyed = false;
    this._loadSerial = 0;
    this.lastLoad = null;  // the load report of the last model
    core.teardropOnProgress = (stage, unit, done, total) =>
      this._emit("progress", { stage, unit, done, total });
    this._onLost = (e) => {
      e.preventDefault();  // without this the browser never restores the context
      this._core._teardrop_context_lost();
      this._emit("contextlost", {});
    };
    this._onRestored = () => {
      // A restored context has no extensions enabled (float colour targets, timer queries):
      // enable them again the way the runtime did at creation, before the engine rebuilds.
      const GL = this._core.GL;
      if (GL?.currentContext) {
        GL.currentContext.initExtensionsDone = false;
        GL.initExtensions(GL.currentContext);
      }
      this._core._teardrop_context_restored();
      this._emit("contextrestored", {});
    };
    canvas.addEventListener("webglcontextlost", this._onLost);
    canvas.addEventListener("webglcontextrestored", this._onRestored);
    // Keys reach every viewer on the page (the engine listens on window); only the one the
    // user is working with reacts to them.
    this._onFocus = () => this._setInput(true);
    this._onBlur = () => this._setInput(document.pointerLockElement === canvas);
    this._onLock = () => this._setInput(document.pointerLockElement === canvas ||
                                        document.activeElement === canvas);
    if (!canvas.hasAttribute("tabindex")) canvas.tabIndex = 0;
    canvas.addEventListener("focus", this._onFocus);
    canvas.addEventListener("blur", this._onBlur);
    document.addEventListener("pointerlockchange", this._onLock);
  }

  _emit(type, detail) {
    this.dispatchEvent(new CustomEvent(type, { detail }));
  }
  _setInput(on) {
    if (!this._destroyed) this._core._teardrop_set_input_enabled(on ? 1 : 0);
  }
  _check() {
    if (this._destroyed) throw new Error("this Teardrop viewer was destroyed");
  }
  _string(ptr) {
    return this._core.UTF8ToString(ptr);
  }
  _withString(s, fn) {
    const bytes = new TextEncoder().encode(s + "\0");
    const ptr = this._core._malloc(bytes.length);
    this._core.HEAPU8.set(bytes, ptr);
    try {
      return fn(ptr);
    } finally {
      this._core._free(ptr);
    }
  }

  // The engine's error, if it stopped or a call failed ("" when none).
  get error() {
    return this._destroyed ? "" : this._string(this._core._teardrop_error());
  }
  // Frames drawn so far.
  get frames() {
    return this._destroyed ? 0 : this._core._teardrop_frames();
  }

  // Loads an OBJ or .tdmesh from `url` (plus `files`, e.g. its MTL and textures, fetched
  // into the same folder first) and shows it instead of the current scene. Progress events:
  // { stage, unit, done, total } for the downloads, then the engine's own stages.
  async load(url, { files = [] } = {}) {
    return this._loading(url, async (folder) => {
      const core = this._core;
      await this._fetchFiles(url, files, folder);
      const bytes = await fetchBytes(url, (done, total) =>
        this._emit("progress", { stage: "download", unit: "bytes", done, total }));
      this._check();
      // The model goes straight into the engine's memory: one copy, read in place.
      const ptr = core._malloc(bytes.length || 1);
      if (!ptr) throw new Error(`${url}: not enough memory for ${bytes.length} bytes`);
      core.HEAPU8.set(bytes, ptr);
      return this._withString(folder + nameOf(url), (name) =>
        core._teardrop_load_buffer(ptr, bytes.length, name));
    });
  }

  // Loads a scene file (JSON, docs/scene-files.md) from `url`, after fetching `files` (the
  // models and textures it names, relative to the file's folder) into the same folder; the
  // file's objects, lights, camera, scripts and renderer settings replace the current scene.
  async loadScene(url, { files = [] } = {}) {
    return this._loading(url, async (folder) => {
      await this._fetchFiles(url, files, folder);
      const text = new TextDecoder().decode(await fetchBytes(url, () => {}));
      this._check();
      return this._withString(text, (t) => this._withString(nameOf(url), (n) =>
        this._withString(folder, (b) => this._core._teardrop_load_scene(t, n, b))));
    });
  }

  // Runs one load in a fresh folder of the engine's file system: `start(folder)` returns the
  // engine's 1/0; the report becomes lastLoad and a "load" event, a failure an "error" event
  // and a rejection with the same message.
  async _loading(url, start) {
    this._check();
    const folder = "/models/" + ++this._loadSerial + "/";
    try {
      this._core.FS.mkdirTree(folder);
      if (!(await start(folder))) throw new Error(this.error);
      const report = JSON.parse(this._string(this._core._teardrop_load_json()));
      this.lastLoad = report;
      this._emit("load", report);
      return report;
    } catch (e) {
      const message = this._describeFailure(url, e);
      this._emit("error", { message });
      throw new Error(message);
    }
  }

  // Fetches `files` (paths relative to `url`'s folder) into `folder`, with progress.
  async _fetchFiles(url, files, folder) {
    for (const f of files) {
      const bytes = await fetchBytes(baseOf(url) + f, (done, total) =>
        this._emit("progress", { stage: "download " + f, unit: "bytes", done, total }));
      this._check();
      const path = folder + f;
      this._core.FS.mkdirTree(path.slice(0, path.lastIndexOf("/")));
      this._core.FS.writeFile(path, bytes);
    }
  }

  // A WebAssembly abort while loading is almost always memory running out (the module cannot
  // grow past what the browser grants): say so, naming the file, instead of "Aborted()".
  _describeFailure(url, e) {
    const message = e instanceof Error ? e.message : String(e);
    if (/Aborted|RuntimeError|out of memory|Cannot enlarge memory/i.test(message))
      return `${url}: the engine stopped while loading it, most likely out of memory ` +
             `(${message}); try a smaller scale or the compact encoding`;
    return message;
  }

  setRenderer(name, { vis } = {}) {
    this._check();
    if (!RENDERERS.includes(name)) throw new Error(`unknown renderer '${name}' (${RENDERERS.join(", ")})`);
    this._withString(name, (p) => this._core._teardrop_set_renderer(p));
    if (vis) this.setVis(vis);
  }
  setVis(name) {
    this._check();
    if (!this._withString(name, (p) => this._core._teardrop_set_vis(p)))
      throw new Error(`unknown visualisation '${name}'`);
  }
  setSsao({ samples = 4, radius = 0.5 } = {}) {  // the engine's defaults (SsaoSettings)
    this._check();
    this._core._teardrop_set_ssao(samples, radius);
  }
  // Light `index` (scene order): colour as [r, g, b] in 0..1 (sRGB) and intensity.
  setLight(index, { color, intensity } = {}) {
    this._check();
    const c = color ?? [-1, -1, -1];
    return this._core._teardrop_set_light(index, c[0], c[1], c[2], intensity ?? -1) === 1;
  }
  setCamera(eye, target) {
    this._check();
    this._core._teardrop_set_camera(eye[0], eye[1], eye[2], target[0], target[1], target[2]);
  }
  // The demo's start view: inside one corner of the model, looking across it.
  streetView() {
    this._check();
    this._core._teardrop_street_view();
  }
  // Test mode: runs exactly `frames` more frames of fixed steps, then holds time; resolves
  // when they have been drawn.
  async advance(frames) {
    this._check();
    const target = this._core._teardrop_frames() + frames;
    this._core._teardrop_advance(frames);
    while (this._core && this._core._teardrop_frames() < target) await new Promise((r) => setTimeout(r, 5));
  }
  // Time scale: 1 real time, 0 paused (frames still render).
  setTimeScale(scale) {
    this._check();
    this._core._teardrop_set_time_scale(scale);
  }

  // The same JSON as `teardrop render --stats` (passes, draw calls, triangles, GPU bytes,
  // frame ms, ...), plus `camera` { position, forward }.
  stats() {
    this._check();
    return JSON.parse(this._string(this._core._teardrop_stats_json()));
  }

  // The next rendered frame as { width, height, pixels } (RGBA, top row first).
  async capture() {
    this._check();
    const core = this._core;
    const start = core._teardrop_frames();
    core._teardrop_capture_next();
    while (core._teardrop_frames() < start + 2) {
      await new Promise((r) => requestAnimationFrame(r));
      this._check();
      if (this.error) throw new Error(this.error);
    }
    const w = core._teardrop_capture_width(), h = core._teardrop_capture_height();
    const ptr = core._teardrop_capture_pixels();
    return { width: w, height: h, pixels: new Uint8ClampedArray(core.HEAPU8.slice(ptr, ptr + w * h * 4)) };
  }

  // The frame held by capture mode (create(canvas, { capture: N }): frame N after the start
  // or after the last load), or the last one capture() took.
  heldCapture() {
    this._check();
    const core = this._core;
    const w = core._teardrop_capture_width(), h = core._teardrop_capture_height();
    const ptr = core._teardrop_capture_pixels();
    return { width: w, height: h, pixels: new Uint8ClampedArray(core.HEAPU8.slice(ptr, ptr + w * h * 4)) };
  }

  // The next frame as a PNG data URL.
  async screenshot() {
    const { width, height, pixels } = await this.capture();
    const c = document.createElement("canvas");
    c.width = width;
    c.height = height;
    c.getContext("2d").putImageData(new ImageData(pixels, width, height), 0, 0);
    return c.toDataURL("image/png");
  }

  // Rebuilds shaders from sources written into /shaders_es (hot reload from the page).
  reloadShaders(sources = {}) {
    this._check();
    for (const [name, text] of Object.entries(sources)) this._core.FS.writeFile("/shaders_es/" + name, text);
    const replaced = this._core._teardrop_reload_shaders();
    return { replaced, errors: JSON.parse(this._string(this._core._teardrop_shader_errors())) };
  }

  // Stops the engine, gives the WebGL context back to the browser and drops the memory.
  destroy() {
    if (this._destroyed) return;
    this._core._teardrop_destroy();
    this._destroyed = true;
    const canvas = this.canvas;
    canvas.removeEventListener("webglcontextlost", this._onLost);
    canvas.removeEventListener("webglcontextrestored", this._onRestored);
    canvas.removeEventListener("focus", this._onFocus);
    canvas.removeEventListener("blur", this._onBlur);
    document.removeEventListener("pointerlockchange", this._onLock);
    const gl = this._core.GL?.currentContext?.GLctx ?? canvas.getContext("webgl2");
    gl?.getExtension("WEBGL_lose_context")?.loseContext();
    this._core = null;
    this._emit("destroyed", {});
  }
}

// Starts an engine on `canvas`. Options: width, height (pixels; default the canvas's size),
// renderer (forward|deferred|ssao), vis, gbuffer, aoSamples, aoRadius, aoIntensity,
// aoEstimator (hemisphere|horizon), aoSlices, aoSteps (horizon), srgb (fast|exact: the
// 8-bit output encode, docs/srgb.md), occlusion (auto|on|off: skip chunks hidden behind
// nearer ones, docs/occlusion.md), scene (a built-in
// scene name), overlay (frame-time text), capture (test mode: fixed 1/60 s steps; frame N
// is held), dt (fixed seconds per frame), wasmUrl (where teardrop-core.wasm lives, default beside this module).
export async function create(canvas, options = {}) {
  if (!(canvas instanceof HTMLCanvasElement)) throw new Error("create(canvas): not a <canvas>");
  const probe = document.createElement("canvas").getContext("webgl2");
  if (!probe) throw new Error("This browser has no WebGL2, which Teardrop needs.");
  probe.getExtension("WEBGL_lose_context")?.loseContext();
  const width = options.width ?? (canvas.width || 960);
  const height = options.height ?? (canvas.height || 540);
  const args = ["--size", `${width}x${height}`, "--scene", options.scene ?? "empty"];
  const flags = { renderer: "--renderer", vis: "--vis", gbuffer: "--gbuffer", srgb: "--srgb",
                  occlusion: "--occlusion",
                  aoSamples: "--ao-samples", aoRadius: "--ao-radius", aoIntensity: "--ao-intensity",
                  aoEstimator: "--ao-estimator", aoSlices: "--ao-slices", aoSteps: "--ao-steps",
                  capture: "--capture",
                  dt: "--dt" };
  for (const [key, flag] of Object.entries(flags))
    if (options[key] !== undefined) args.push(flag, String(options[key]));
  args.push("--overlay", options.overlay ? "1" : "0");
  let abortMessage = "";
  const core = await createTeardropCore({
    canvas,
    arguments: args,
    print: (t) => console.log(t),
    printErr: (t) => console.warn(t),
    onAbort: (what) => { abortMessage = "The engine stopped: " + what; },
    locateFile: (path, prefix) =>
      path.endsWith(".wasm") && options.wasmUrl ? options.wasmUrl : prefix + path,
  });
  const viewer = new Viewer(canvas, core);
  const error = abortMessage || viewer.error;
  if (error) {
    viewer.destroy();
    throw new Error(error);
  }
  return viewer;
}

// <teardrop-view src="model.tdmesh" files="a.png,b.mtl" renderer="ssao" width="640"
// height="360">: a viewer without code. `viewer` is the element's Viewer once "ready" fires;
// "progress" and "error" events bubble from it. Removing the element destroys the viewer.
export class TeardropView extends HTMLElement {
  static get observedAttributes() {
    return ["src", "renderer", "vis"];
  }
  constructor() {
    super();
    this.viewer = null;
    this._starting = null;
  }
  connectedCallback() {
    if (this._starting) return;
    const canvas = document.createElement("canvas");
    canvas.width = Number(this.getAttribute("width") ?? 640);
    canvas.height = Number(this.getAttribute("height") ?? 360);
    canvas.style.display = "block";
    canvas.style.maxWidth = "100%";
    this.replaceChildren(canvas);
    const forward = (type) => (e) =>
      this.dispatchEvent(new CustomEvent(type, { detail: e.detail, bubbles: true }));
    this._starting = create(canvas, {
      renderer: this.getAttribute("renderer") ?? "forward",
      vis: this.getAttribute("vis") ?? undefined,
    }).then(async (viewer) => {
      if (!this.isConnected) return viewer.destroy();
      this.viewer = viewer;
      for (const type of ["progress", "error", "load", "contextlost", "contextrestored"])
        viewer.addEventListener(type, forward(type));
      this.dispatchEvent(new CustomEvent("ready", { detail: viewer, bubbles: true }));
      const src = this.getAttribute("src");
      if (src) await viewer.load(src, { files: (this.getAttribute("files") ?? "").split(",").filter(Boolean) });
    }).catch((e) => {
      this.dispatchEvent(new CustomEvent("error", { detail: { message: e.message }, bubbles: true }));
      const p = document.createElement("p");
      p.textContent = e.message;
      p.style.color = "#c33";
      this.append(p);
    });
  }
  disconnectedCallback() {
    this.viewer?.destroy();
    this.viewer = null;
    this._starting = null;
  }
  attributeChangedCallback(name, old, value) {
    if (!this.viewer || old === value) return;
    if (name === "renderer" && value) this.viewer.setRenderer(value);
    if (name === "vis" && value) this.viewer.setVis(value);
    if (name === "src" && value) this.viewer.load(value, { files: (this.getAttribute("files") ?? "").split(",").filter(Boolean) }).catch(() => {});
  }
}
if (typeof customElements !== "undefined" && !customElements.get("teardrop-view"))
  customElements.define("teardrop-view", TeardropView);
