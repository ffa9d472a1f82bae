// Teardrop for web pages: an ES module with one viewer per canvas.
//
//   import { create } from "./teardrop.js";
//   const viewer = await create(canvas, { path: "ssao" });
//   viewer.addEventListener("progress", (e) => console.log(e.detail));
//   await viewer.load("models/city.tdmesh", { files: ["city_atlas.png"] });
//   viewer.setPath("deferred");
//   console.log(viewer.stats());
//   viewer.destroy();
//
// or, without code: <teardrop-view src="models/city.tdmesh" files="city_atlas.png"
//                                  path="ssao" width="640" height="360"></teardrop-view>
//
// Each viewer is its own WebAssembly instance (own memory, own WebGL2 context), so several
// viewers on a page are independent, and destroy() gives the context and the memory back.
import createTeardropCore from "./teardrop-core.js";

const PATHS = ["forward", "deferred", "ssao"];  // the render paths
// The core's memory: INITIAL_MEMORY and MAXIMUM_MEMORY in web/CMakeLists.txt.
const kInitialMemory = 16 * 1048576;
const kMaxMemory = 4 * 1073741824;
// The default of the viewer's stallTimeout (milliseconds without a byte from the server).
const kDefaultStallTimeout = 30000;

// Fetches `url` with progress: returns the bytes, calling onProgress(done, total) per chunk.
// A download that receives nothing for `stallMs` milliseconds (waiting for the response or
// between two chunks) is aborted with an error. An idle timeout rather than an overall
// deadline: the full city is 199 MB, which a slow link may take minutes to bring while it
// keeps arriving, but a server that has stopped sending will send nothing more.
async function fetchBytes(url, onProgress, stallMs) {
  const controller = new AbortController();
  let timer = 0, stalled = false, done = 0, total = 0;
  const rearm = () => {
    clearTimeout(timer);
    if (stallMs > 0) timer = setTimeout(() => { stalled = true; controller.abort(); }, stallMs);
  };
  const stallError = () => new Error(
      `${url}: download stalled: nothing received for ${stallMs / 1000} s ` +
      `(${done} of ${total || "unknown"} bytes arrived) [net.stall]`);
  rearm();
  try {
    let response;
    try {
      response = await fetch(url, { signal: controller.signal });
    } catch (e) {
      throw stalled ? stallError() : new Error(`${url}: download failed (${e.message}) [net.fetch]`);
    }
    if (!response.ok) throw new Error(`${url}: HTTP ${response.status} ${response.statusText} [net.fetch]`);
    total = Number(response.headers.get("Content-Length")) || 0;
    if (!response.body) {
      const bytes = new Uint8Array(await response.arrayBuffer());
      onProgress(bytes.length, bytes.length);
      return bytes;
    }
    const reader = response.body.getReader();
    const parts = [];
    for (;;) {
      const { value, done: end } = await reader.read();
      rearm();
      if (end) break;
      parts.push(value);
      done += value.length;
      onProgress(done, Math.max(total, done));
    }
    if (total && done < total) throw new Error(`${url}: truncated download (${done} of ${total} bytes) [net.fetch]`);
    const bytes = new Uint8Array(done);
    let at = 0;
    for (const p of parts) {
      bytes.set(p, at);
      at += p.length;
    }
    return bytes;
  } catch (e) {
    throw stalled ? stallError() : e;
  } finally {
    clearTimeout(timer);
  }
}

// The stable id an error message carries, as "[file.not-found]" (docs/errors.md; the engine's
// messages carry them, and so do the viewer's own: net.fetch, net.stall, memory.out), or "" if
// it carries none. Pages branch on this, never on the words.
export function errorCodeOf(message) {
  const ids = String(message).match(/\[([a-z]+\.[a-z0-9-]+)\]/g);
  return ids ? ids[ids.length - 1].slice(1, -1) : "";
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
  constructor(canvas, core, options = {}) {
    super();
    this.canvas = canvas;
    this._options = { ...options };  // what a restart after an abort starts again with
    this._destroyed = false;
    this._restarting = false;
    this._loadSerial = 0;
    this.lastLoad = null;  // the load report of the last model
    // Milliseconds a download may receive nothing before it fails (fetchBytes).
    this.stallTimeout = options.stallTimeout ?? kDefaultStallTimeout;
    this._attach(core);
    this._onLost = (e) => {
      e.preventDefault();  // without this the browser never restores the context
      if (this._restarting) return;  // _restart() drops the aborted instance's GPU objects
      this._core._teardrop_context_lost();
      this._emit("contextlost", {});
    };
    this._onRestored = () => {
      if (this._restarting) return;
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

  _attach(core) {
    this._core = core;
    core.teardropOnProgress = (stage, unit, done, total) =>
      this._emit("progress", { stage, unit, done, total });
  }
  // The Emscripten abort message once the instance has aborted, else "".
  get _aborted() {
    return this._core?.teardropStatus?.abort ?? "";
  }

  // After a WebAssembly abort (memory ran out mid-load: the core is linked with
  // ABORTING_MALLOC, so a malloc that cannot grow the memory aborts) the instance is dead: its main loop has stopped and its heap is
  // whatever it was mid-parse, so nothing in it may run again. The viewer keeps its canvas,
  // listeners and settings and starts a fresh instance on the same canvas. The canvas's
  // WebGL context is shared by both, so it is lost and restored first: that frees the dead
  // instance's buffers and textures, which nothing would delete otherwise.
  async _restart() {
    const canvas = this.canvas;
    this._restarting = true;
    try {
      const gl = canvas.getContext("webgl2");
      const ext = gl?.getExtension("WEBGL_lose_context");
      if (ext && !gl.isContextLost()) {
        const lost = new Promise((r) => canvas.addEventListener("webglcontextlost", r, { once: true }));
        ext.loseContext();
        await lost;
        // The browser allows a restore only once the lost event's dispatch has finished
        // (it reads defaultPrevented then); a promise resumes before that.
        await new Promise((r) => setTimeout(r, 0));
        const restored = new Promise((r) => canvas.addEventListener("webglcontextrestored", r, { once: true }));
        ext.restoreContext();
        await restored;
      }
      detachCore(this._core);
      this._attach(await startCore(canvas, this._options));
      this._setInput(document.activeElement === canvas || document.pointerLockElement === canvas);
    } finally {
      this._restarting = false;
    }
  }

  _emit(type, detail) {
    if (type === "error") detail = { ...detail, code: errorCodeOf(detail.message) };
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
    return this._destroyed ? "" : this._aborted || this._string(this._core._teardrop_error());
  }
  // Bytes of WebAssembly memory this viewer's engine holds (it grows, never shrinks).
  get memoryBytes() {
    return this._destroyed ? 0 : this._core.HEAPU8.length;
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
        this._emit("progress", { stage: "download", unit: "bytes", done, total }), this.stallTimeout);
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
      const text = new TextDecoder().decode(await fetchBytes(url, () => {}, this.stallTimeout));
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
      let message = this._describeFailure(url, e);
      if (this._aborted && !this._destroyed) {
        try {
          await this._restart();
          message += "; the viewer restarted its engine (the scene is empty)";
        } catch (again) {
          this._destroyed = true;  // nothing left to call into
          message += `; restarting the engine failed too (${again.message})`;
        }
      }
      this._emit("error", { message });
      throw new Error(message);
    }
  }

  // Fetches `files` (paths relative to `url`'s folder) into `folder`, with progress. A file
  // must stay in that folder, on the model's origin (docs/limits.md, "Confinement"): an
  // absolute URL, a path from the root or a ".." step is refused before anything is fetched.
  async _fetchFiles(url, files, folder) {
    for (const f of files) {
      const outside = typeof f !== "string" || f === "" || /^[a-z][a-z0-9+.-]*:|^[\\/]/i.test(f) ||
                      f.split(/[\\/]/).includes("..");
      if (outside)
        throw new Error(`${url}: file ${JSON.stringify(String(f)).slice(0, 202)} is outside the model's folder ` +
                        "(files are paths inside it, on its origin) [path.outside]");
    }
    for (const f of files) {
      const bytes = await fetchBytes(baseOf(url) + f, (done, total) =>
        this._emit("progress", { stage: "download " + f, unit: "bytes", done, total }), this.stallTimeout);
      this._check();
      const path = folder + f;
      this._core.FS.mkdirTree(path.slice(0, path.lastIndexOf("/")));
      this._core.FS.writeFile(path, bytes);
    }
  }

  // A WebAssembly abort while loading is almost always memory running out (the module cannot
  // grow past what the browser grants): say so, naming the file, instead of "Aborted()".
  _describeFailure(url, e) {
    const mib = (n) => `${Math.round(n / 1048576)} MiB`;
    // Emscripten's words ("OOM" when memory could not grow) and how far the memory had grown.
    const message = this._aborted
        ? `Aborted(${this._core.teardropStatus.what}): its memory had grown to ` +
          `${mib(this._core.HEAPU8.length)} of at most ${mib(this._options.maxMemory ?? kMaxMemory)}`
        : e instanceof Error ? e.message : String(e);
    if (/Aborted|RuntimeError|out of memory|Cannot enlarge memory/i.test(message))
      return `${url}: the engine stopped while loading it, most likely out of memory ` +
             `(${message}); try a smaller scale or the compact encoding [memory.out]`;
    return message;
  }

  // The render path: forward, deferred or ssao (setRenderer is its older name).
  setPath(name, { vis } = {}) {
    this._check();
    if (!PATHS.includes(name)) throw new Error(`unknown render path '${name}' (${PATHS.join(", ")})`);
    this._withString(name, (p) => this._core._teardrop_set_path(p));
    delete this._options.renderer;  // the older spelling must not win over it at a restart
    this._options.path = name;
    if (vis) this.setVis(vis);
  }
  setRenderer(name, options) {
    this.setPath(name, options);
  }
  setVis(name) {
    this._check();
    if (!this._withString(name, (p) => this._core._teardrop_set_vis(p)))
      throw new Error(`unknown visualisation '${name}'`);
    this._options.vis = name;
  }
  // Sun shadows: "auto" (a sun that asks casts), "on" (the brightest sun casts) or "off".
  setShadows(mode) {
    this._check();
    if (!this._withString(String(mode), (p) => this._core._teardrop_set_shadows(p)))
      throw new Error(`unknown shadow mode '${mode}' (auto, on or off)`);
    this._options.shadows = mode;
  }
  setSsao({ samples = 4, radius = 0.5 } = {}) {  // the engine's defaults (SsaoSettings)
    this._check();
    this._core._teardrop_set_ssao(samples, radius);
    Object.assign(this._options, { aoSamples: samples, aoRadius: radius });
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
    detachCore(this._core);
    this._core = null;
    this._emit("destroyed", {});
  }
}

// Starts an engine on `canvas`. Options of the page: width, height (pixels; default the
// canvas's size), scene (a built-in scene name), overlay (frame-time text), wasmUrl (where
// teardrop-core.wasm lives, default beside this module), stallTimeout (milliseconds a download
// may receive nothing before load() fails; default 30000, 0 waits forever), maxMemory (bytes
// the engine's WebAssembly memory may grow to; default and most 4 GiB, least 16 MiB), capture
// (test mode: fixed 1/60 s steps; frame N is held) and dt (fixed seconds per frame).
// Every other option is a render setting of the engine's one table (engine/RenderOptionTable.cpp,
// the same as the native CLI's flags, README "Render settings"), in camelCase: path
// (forward|deferred|ssao; its older name renderer still reads), vis, gbuffer, srgb, exposure, toneMap (none|neutral|aces), hdr, aa
// (auto|on|off: FXAA), fxaaThreshold, fxaaSubpixel, occlusion, occlusionAutoChunks, shadows,
// shadowCascades, shadowResolution, shadowFilter, shadowDistance, ao, aoSkipSteps, aoEstimator,
// aoSamples, aoSlices, aoSteps, aoRadius, aoIntensity, aoResolution, aoBlur, aoTarget. An
// unknown option or a bad value makes create() throw with the engine's message.
export async function create(canvas, options = {}) {
  if (!(canvas instanceof HTMLCanvasElement)) throw new Error("create(canvas): not a <canvas>");
  const probe = document.createElement("canvas").getContext("webgl2");
  if (!probe) throw new Error("This browser has no WebGL2, which Teardrop needs.");
  probe.getExtension("WEBGL_lose_context")?.loseContext();
  const width = options.width ?? (canvas.width || 960);
  const height = options.height ?? (canvas.height || 540);
  const resolved = { ...options, width, height };
  const core = await startCore(canvas, resolved);
  const viewer = new Viewer(canvas, core, resolved);
  const error = viewer.error;
  if (error) {
    viewer.destroy();
    throw new Error(error);
  }
  return viewer;
}

// create()'s own options; the rest go to the engine (startCore).
const kPageOptions = new Set(["width", "height", "scene", "overlay", "wasmUrl", "stallTimeout", "maxMemory"]);

// One engine instance (the module factory) on `canvas` with create()'s options. An abort
// (Emscripten's, e.g. memory that cannot grow) is kept in core.teardropStatus.abort.
async function startCore(canvas, options) {
  const args = ["--size", `${options.width}x${options.height}`, "--scene", options.scene ?? "empty"];
  // Every option create() does not handle itself is a render setting: passed to the engine as
  // --kebab-case (aoSkipSteps: --ao-skip-steps; engine/RenderOptionTable.cpp lists them), which
  // refuses a setting it does not have or a bad value, and create() throws with its message.
  for (const [key, value] of Object.entries(options)) {
    if (kPageOptions.has(key) || value === undefined) continue;
    args.push("--" + key.replace(/[A-Z]/g, (c) => "-" + c.toLowerCase()), String(value));
  }
  args.push("--overlay", options.overlay ? "1" : "0");
  const status = { abort: "", what: "" };
  const init = {
    canvas,
    arguments: args,
    print: (t) => console.log(t),
    printErr: (t) => console.warn(t),
    onAbort: (what) => {
      status.what = String(what);
      status.abort = "The engine stopped: " + what;
    },
    locateFile: (path, prefix) =>
      path.endsWith(".wasm") && options.wasmUrl ? options.wasmUrl : prefix + path,
  };
  // The memory is made here (the core is linked with IMPORTED_MEMORY) so that a page can
  // give each viewer less than the build's maximum.
  if (options.maxMemory !== undefined) {
    const pages = (bytes) => Math.ceil(bytes / 65536);
    if (!(options.maxMemory >= kInitialMemory && options.maxMemory <= kMaxMemory))
      throw new Error(`maxMemory ${options.maxMemory}: expected ${kInitialMemory} to ${kMaxMemory} bytes`);
    init.wasmMemory = new WebAssembly.Memory({ initial: pages(kInitialMemory), maximum: pages(options.maxMemory) });
  }
  // Emscripten's Browser.init(), which main() runs when GLFW makes its window, adds
  // pointerlockchange listeners to `document` that nothing ever removes, and each holds the
  // whole instance: every destroyed viewer's engine and memory stayed alive (found by
  // bench/web/soak.mjs, docs/browser-soak.md). So what main() attaches to the page is
  // recorded (preRun to postRun is one synchronous stretch: no other code runs in between)
  // and detached when the instance goes (detachCore).
  const stop = recordListeners([document, window, canvas], status.listeners = []);
  init.preRun = [() => stop.start()];
  init.postRun = [() => stop()];
  try {
    const core = await createTeardropCore(init);
    core.teardropStatus = status;
    reuseGlNames(core.GL);
    return core;
  } finally {
    stop();
  }
}

// Emscripten names GL objects from one counter for every kind (buffers, textures, programs,
// queries, ...), never reuses a name, and pads each kind's table with nulls up to that
// counter. A context restore remakes every GPU object (2770 for the full city), so each
// restore grew seven tables by 2770 entries: about 140 KiB of JS heap a restore, without
// bound (docs/browser-soak.md). GL lets a deleted name be reused (native drivers do), so each
// table hands out its own free slots. Deletes only null a slot, unannounced, so free slots are
// found by a scan, run once the table has handed out half its length since the last one (a
// scan's cost is spread over those names).
function reuseGlNames(GL) {
  if (!GL?.getNewId) return;
  const newId = (table) => {
    if (table.length === 0) table.push(null);  // 0 is "no object"
    const free = (table.teardropFree ??= []);
    table.teardropSinceScan = (table.teardropSinceScan ?? 0) + 1;
    if (!free.length && table.teardropSinceScan >= table.length / 2) {
      table.teardropSinceScan = 0;
      for (let i = table.length - 1; i > 0; --i) if (table[i] == null) free.push(i);
    }
    while (free.length) {
      const id = free.pop();
      if (id < table.length && table[id] == null) return id;
    }
    return table.length;  // the caller stores the object there at once
  };
  // glGetProgramiv refuses a program name at or past GL.counter ("not generated by GL").
  GL.getNewId = (table) => {
    const id = newId(table);
    GL.counter = Math.max(GL.counter, id + 1);
    return id;
  };
}

// Records into `list` the listeners added to `targets` between start() and the returned
// function's call, by wrapping their addEventListener for that time.
function recordListeners(targets, list) {
  let undo = [];
  const stop = () => {
    for (const u of undo) u();
    undo = [];
  };
  stop.start = () => {
    undo = targets.map((target) => {
      const own = Object.hasOwn(target, "addEventListener"), add = target.addEventListener;
      target.addEventListener = function (type, listener, options) {
        list.push([target, type, listener, options]);
        return add.call(target, type, listener, options);
      };
      return () => (own ? (target.addEventListener = add) : delete target.addEventListener);
    });
  };
  return stop;
}

// Detaches what a core's main() attached to the page (recorded by startCore): for an engine
// that quit normally GLFW has removed most of it already, for an aborted one nothing has.
function detachCore(core) {
  for (const [target, type, listener, options] of core.teardropStatus?.listeners ?? [])
    target.removeEventListener(type, listener, options);
}

// <teardrop-view src="model.tdmesh" files="a.png,b.mtl" path="ssao" width="640"
// height="360">: a viewer without code (`renderer`, the path's older name, still reads). `viewer` is the element's Viewer once "ready" fires;
// "progress" and "error" events bubble from it. Removing the element destroys the viewer.
export class TeardropView extends HTMLElement {
  static get observedAttributes() {
    return ["src", "path", "renderer", "vis"];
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
      path: this.getAttribute("path") ?? this.getAttribute("renderer") ?? "forward",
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
      this.dispatchEvent(new CustomEvent("error", { detail: { message: e.message, code: errorCodeOf(e.message) }, bubbles: true }));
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
    if ((name === "path" || name === "renderer") && value) this.viewer.setPath(value);
    if (name === "vis" && value) this.viewer.setVis(value);
    if (name === "src" && value) this.viewer.load(value, { files: (this.getAttribute("files") ?? "").split(",").filter(Boolean) }).catch(() => {});
  }
}
if (typeof customElements !== "undefined" && !customElements.get("teardrop-view"))
  customElements.define("teardrop-view", TeardropView);
