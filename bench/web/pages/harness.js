// The timing harness, the same for every engine. A classic script loaded before the engine,
// so it wraps requestAnimationFrame before any engine keeps a reference to it.
//
// Every animation frame runs the callbacks the engine asked for (its own render loop:
// Emscripten's main loop, three's setAnimationLoop, Babylon's runRenderLoop, PlayCanvas's
// app tick, the raw page's loop) and then, once the page has said the model is in the scene
// (bench.modelReady()), synchronises with the GPU: a 1x1 readPixels of the default
// framebuffer, which returns only when every command of the frame has executed (in the GPU
// process, on SwiftShader's CPU threads). A frame's time is from the start of the animation
// frame to the end of that readback: the engine's JavaScript/WebAssembly work plus the GPU
// work, the same measure for all. Time to first frame = performance.now() at the end of the
// first synchronised frame with the model = milliseconds since navigation start (download,
// parse, upload, shader compilation and the first frame all included).
(() => {
  const params = new URLSearchParams(location.search);
  // ?seed=N: Math.random as a fixed sequence (mulberry32), before any engine draws from it:
  // three's SSAOPass and Babylon's SSAO2 make their kernels and noise at random, so without it
  // their AO (and its error) changes from one page load to the next.
  if (params.has("seed")) {
    let a = Number(params.get("seed")) >>> 0;
    Math.random = () => {
      a = (a + 0x6d2b79f5) >>> 0;
      let t = a;
      t = Math.imul(t ^ (t >>> 15), t | 1);
      t ^= t + Math.imul(t ^ (t >>> 7), t | 61);
      return ((t ^ (t >>> 14)) >>> 0) / 4294967296;
    };
  }
  const native = window.requestAnimationFrame.bind(window);
  const nativeCancel = window.cancelAnimationFrame.bind(window);
  let pending = new Map(), nextId = 1, scheduled = 0;
  const B = {
    warmup: Number(params.get("warmup") ?? 1),
    wanted: Number(params.get("frames") ?? 5),
    probe: (params.get("probe") ?? "640,216").split(",").map(Number),  // x, y from the bottom
    gl: null, loadedAt: null, beforeReady: { frames: 0, ms: 0 }, frames: [], done: false, failed: null, notes: {}, marks: {},
    px: new Uint8Array(4),
  };
  window.bench = B;
  B.setContext = (gl) => {
    B.gl = gl;
    const a = gl.getContextAttributes();
    B.notes.context = { antialias: a.antialias, alpha: a.alpha, depth: a.depth, stencil: a.stencil,
                        width: gl.drawingBufferWidth, height: gl.drawingBufferHeight };
  };
  B.mark = (name) => { B.marks[name] = performance.now(); };
  B.modelReady = () => { B.loadedAt = performance.now(); };
  B.fail = (e) => { B.failed = String(e && e.stack || e); console.error(B.failed); };
  window.addEventListener("error", (e) => B.fail(e.error || e.message));
  window.addEventListener("unhandledrejection", (e) => B.fail(e.reason));

  function sync(gl) {
    const fb = gl.getParameter(gl.READ_FRAMEBUFFER_BINDING);
    const pbo = gl.getParameter(gl.PIXEL_PACK_BUFFER_BINDING);
    if (fb) gl.bindFramebuffer(gl.READ_FRAMEBUFFER, null);
    if (pbo) gl.bindBuffer(gl.PIXEL_PACK_BUFFER, null);
    gl.readPixels(B.probe[0], B.probe[1], 1, 1, gl.RGBA, gl.UNSIGNED_BYTE, B.px);
    if (fb) gl.bindFramebuffer(gl.READ_FRAMEBUFFER, fb);
    if (pbo) gl.bindBuffer(gl.PIXEL_PACK_BUFFER, pbo);
    return Array.from(B.px);
  }

  // The whole last frame (before the browser composites it and the drawing buffer is cleared).
  function grab(gl) {
    const w = gl.drawingBufferWidth, h = gl.drawingBufferHeight, px = new Uint8Array(w * h * 4);
    const fb = gl.getParameter(gl.READ_FRAMEBUFFER_BINDING);
    if (fb) gl.bindFramebuffer(gl.READ_FRAMEBUFFER, null);
    gl.readPixels(0, 0, w, h, gl.RGBA, gl.UNSIGNED_BYTE, px);
    if (fb) gl.bindFramebuffer(gl.READ_FRAMEBUFFER, fb);
    B.lastFrame = { width: w, height: h, px };
  }
  // The picture of the `settle`-th synchronised frame from now, as shot() returns it (the
  // report's AO walk: tools/report/web/peers.mjs moves the camera, then takes this).
  B.grabAfter = (settle = 1) => new Promise((resolve) => { B.grabWanted = { left: settle, resolve }; });
  B.shot = () => {
    if (!B.lastFrame) return null;
    const { width, height, px } = B.lastFrame;
    let s = "";
    for (let i = 0; i < px.length; i += 0x8000) s += String.fromCharCode.apply(null, px.subarray(i, i + 0x8000));
    return { width, height, rgba: btoa(s) };
  };

  function tick(ts) {
    scheduled = 0;
    if (B.done) return;  // measured: the engine's loop stops, its last frame stays on screen
    const list = pending;
    pending = new Map();
    const start = performance.now();
    for (const cb of list.values()) {
      try { cb(ts); } catch (e) { B.fail(e); }
    }
    if (B.loadedAt === null) {  // frames an engine draws while its model is still loading
      B.beforeReady.frames++;
      B.beforeReady.ms += performance.now() - start;
    }
    if (B.loadedAt !== null && B.gl && !B.failed) {
      const pixel = sync(B.gl);
      const end = performance.now();
      B.frames.push({ start, end, ms: end - start, pixel });
      if (B.grabWanted && --B.grabWanted.left <= 0) {
        const wanted = B.grabWanted;
        B.grabWanted = null;
        grab(B.gl);
        wanted.resolve(B.shot());
      }
      if (B.frames.length >= 1 + B.warmup + B.wanted) {
        B.done = true;
        if (params.get("shot") === "1") grab(B.gl);  // after the timing: the picture of the last frame
      }
    }
  }
  window.requestAnimationFrame = (cb) => {
    const id = nextId++;
    pending.set(id, cb);
    if (!scheduled) scheduled = native(tick);
    return id;
  };
  window.cancelAnimationFrame = (id) => { pending.delete(id); };
  void nativeCancel;

  // What the runner reads at the end.
  B.result = () => {
    const f = B.frames;
    return {
      loadedMs: B.loadedAt, firstFrameMs: f.length ? f[0].end : null,
      firstFrameOnlyMs: f.length ? f[0].ms : null, firstPixel: f.length ? f[0].pixel : null,
      steadyMs: f.slice(1 + B.warmup).map((x) => x.ms), warmupMs: f.slice(1, 1 + B.warmup).map((x) => x.ms),
      marks: B.marks, notes: B.notes, failed: B.failed, beforeReady: B.beforeReady,
    };
  };
})();
