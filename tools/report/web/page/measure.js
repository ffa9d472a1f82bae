// The browser side of the report's WebGL2 measurements: one Teardrop viewer at a time (the
// public create() of teardrop.js, as any page uses it), stepped one frame at a time by
// frames.js, with what each frame drew read back right after it.
//
// AO is read as floats where the browser allows it: the engine's final pass draws into the
// default framebuffer, which in a browser is the RGBA8 canvas, so with `floatOutput` this page
// hands the engine an RGBA32F framebuffer in its place (every bind of framebuffer 0 binds it;
// EXT_color_buffer_float makes it renderable and readable as floats). The AO view writes AO
// unencoded (shaders_es/deferred.frag), so what is read is the AO targets' values as the
// lighting pass saw them: R16F values with aoTarget "r16f", 8-bit steps with "r8".
import { create } from "../teardrop.js";

let viewer = null, canvas = null, gl = null, output = null;
const kept = new Map();  // name -> [RGBA8 frames], for comparisons made in the page
let lastRgba = null, lastAo = null;

function installFloatOutput(context, width, height) {
  if (!context.getExtension("EXT_color_buffer_float"))
    return { format: null, reason: "EXT_color_buffer_float is missing: AO read from the 8-bit canvas" };
  const bind = WebGL2RenderingContext.prototype.bindFramebuffer;
  const fbo = context.createFramebuffer();
  const color = context.createTexture();
  const depth = context.createRenderbuffer();
  const before = context.getParameter(context.FRAMEBUFFER_BINDING);
  const tex = context.getParameter(context.TEXTURE_BINDING_2D);
  const rb = context.getParameter(context.RENDERBUFFER_BINDING);
  context.bindTexture(context.TEXTURE_2D, color);
  context.texStorage2D(context.TEXTURE_2D, 1, context.RGBA32F, width, height);
  context.bindRenderbuffer(context.RENDERBUFFER, depth);
  context.renderbufferStorage(context.RENDERBUFFER, context.DEPTH24_STENCIL8, width, height);
  bind.call(context, context.FRAMEBUFFER, fbo);
  context.framebufferTexture2D(context.FRAMEBUFFER, context.COLOR_ATTACHMENT0, context.TEXTURE_2D, color, 0);
  context.framebufferRenderbuffer(context.FRAMEBUFFER, context.DEPTH_STENCIL_ATTACHMENT, context.RENDERBUFFER, depth);
  const status = context.checkFramebufferStatus(context.FRAMEBUFFER);
  context.bindTexture(context.TEXTURE_2D, tex);
  context.bindRenderbuffer(context.RENDERBUFFER, rb);
  if (status !== context.FRAMEBUFFER_COMPLETE) {
    bind.call(context, context.FRAMEBUFFER, before);
    return { format: null, reason: `an RGBA32F framebuffer is incomplete here (status ${status}): AO read from the 8-bit canvas` };
  }
  // From now on "framebuffer 0" is this one, for the engine and everything else on the page.
  context.bindFramebuffer = function (target, framebuffer) {
    return bind.call(this, target, framebuffer ?? fbo);
  };
  if (before === null) bind.call(context, context.FRAMEBUFFER, fbo);
  return { format: "RGBA32F", fbo, width, height, bind };
}

// Opens a viewer on a fresh canvas. `options` are create()'s; `floatOutput` asks for the
// RGBA32F output above. Nothing is drawn until frame().
export async function open(options, { floatOutput = false } = {}) {
  if (viewer) {
    close();
    await reportFrames.step();  // the old engine's loop runs once more, sees it quit and cleans up
  }
  canvas = document.createElement("canvas");
  canvas.width = options.width;
  canvas.height = options.height;
  document.body.append(canvas);
  viewer = await create(canvas, { scene: "empty", overlay: false, ...options });
  gl = viewer._core.GL.currentContext.GLctx;
  output = floatOutput ? installFloatOutput(gl, options.width, options.height) : { format: null, reason: "not asked" };
  return {
    output: output.format ?? "RGBA8 canvas", outputReason: output.format ? "" : output.reason,
    timerQuery: !!gl.getExtension("EXT_disjoint_timer_query_webgl2"),
    renderer: gl.getParameter(gl.RENDERER), version: gl.getParameter(gl.VERSION),
  };
}

export async function load(url, files = []) {
  return viewer.load(url, { files });
}

export function setCamera(eye, target) {
  viewer.setCamera(eye, target);
}

function readCanvas() {
  const w = gl.drawingBufferWidth, h = gl.drawingBufferHeight;
  const px = new Uint8Array(w * h * 4);
  const read = gl.getParameter(gl.READ_FRAMEBUFFER_BINDING), pack = gl.getParameter(gl.PIXEL_PACK_BUFFER_BINDING);
  WebGL2RenderingContext.prototype.bindFramebuffer.call(gl, gl.READ_FRAMEBUFFER, null);
  if (pack) gl.bindBuffer(gl.PIXEL_PACK_BUFFER, null);
  gl.readPixels(0, 0, w, h, gl.RGBA, gl.UNSIGNED_BYTE, px);
  WebGL2RenderingContext.prototype.bindFramebuffer.call(gl, gl.READ_FRAMEBUFFER, read);
  if (pack) gl.bindBuffer(gl.PIXEL_PACK_BUFFER, pack);
  // readPixels rows run bottom-up; the engine's pictures (and the reference) top-down.
  const out = new Uint8Array(px.length), row = w * 4;
  for (let y = 0; y < h; ++y) out.set(px.subarray((h - 1 - y) * row, (h - y) * row), y * row);
  return { width: w, height: h, rgba: out };
}

// The AO view's values, one float a pixel, row 0 at the top.
function readAo() {
  if (!output?.format) {
    const { width, height, rgba } = readCanvas();
    const ao = new Float32Array(width * height);
    for (let k = 0; k < ao.length; ++k) ao[k] = rgba[4 * k] / 255;
    return ao;
  }
  const { fbo, width: w, height: h, bind } = output;
  const px = new Float32Array(w * h * 4);
  const read = gl.getParameter(gl.READ_FRAMEBUFFER_BINDING), pack = gl.getParameter(gl.PIXEL_PACK_BUFFER_BINDING);
  bind.call(gl, gl.READ_FRAMEBUFFER, fbo);
  if (pack) gl.bindBuffer(gl.PIXEL_PACK_BUFFER, null);
  gl.readPixels(0, 0, w, h, gl.RGBA, gl.FLOAT, px);
  bind.call(gl, gl.READ_FRAMEBUFFER, read);
  if (pack) gl.bindBuffer(gl.PIXEL_PACK_BUFFER, pack);
  const ao = new Float32Array(w * h);
  for (let y = 0; y < h; ++y)
    for (let x = 0; x < w; ++x) ao[y * w + x] = px[4 * ((h - 1 - y) * w + x)];
  return ao;
}

// The share of pixels whose colour differs in any channel, alpha aside (bench/CityWalk.h's
// differingPixelShare, what the native occlusion section measures).
function differingPixelShare(a, b) {
  const n = Math.min(a.length, b.length) / 4;
  let wrong = 0;
  for (let p = 0; p < n * 4; p += 4)
    if (a[p] !== b[p] || a[p + 1] !== b[p + 1] || a[p + 2] !== b[p + 2]) ++wrong;
  return n ? wrong / n : 0;
}

// A 1x1 readback: returns once the frame's commands have run (the harness's sync, for frames
// whose picture is not needed).
function sync() {
  const read = gl.getParameter(gl.READ_FRAMEBUFFER_BINDING), pack = gl.getParameter(gl.PIXEL_PACK_BUFFER_BINDING);
  const bind = WebGL2RenderingContext.prototype.bindFramebuffer;
  if (pack) gl.bindBuffer(gl.PIXEL_PACK_BUFFER, null);
  if (output?.format) {  // the float output: read as floats (the only format it allows)
    bind.call(gl, gl.READ_FRAMEBUFFER, output.fbo);
    gl.readPixels(0, 0, 1, 1, gl.RGBA, gl.FLOAT, new Float32Array(4));
  } else {
    bind.call(gl, gl.READ_FRAMEBUFFER, null);
    gl.readPixels(0, 0, 1, 1, gl.RGBA, gl.UNSIGNED_BYTE, new Uint8Array(4));
  }
  bind.call(gl, gl.READ_FRAMEBUFFER, read);
  if (pack) gl.bindBuffer(gl.PIXEL_PACK_BUFFER, pack);
}

// Draws one frame. read: "ao" keeps the AO values (takeAo), "rgba8" the canvas, "sync" only
// waits for the frame (1x1 readback); keep: the
// RGBA8 frame is kept under that name; compare: {name, index}: returns the share of pixels
// that differ from kept frame `index` of that name.
export async function frame({ read = null, keep = null, compare = null } = {}) {
  const { wallMs, value } = await reportFrames.step(() => {
    if (read === "ao") lastAo = readAo();
    else if (read === "rgba8") lastRgba = readCanvas().rgba;
    else if (read === "sync") sync();
    return null;
  });
  void value;
  const error = viewer.error;
  if (error) throw new Error(error);
  const s = viewer.stats();
  const out = { wallMs, passMs: s.pass_ms, triangles: s.triangles, chunksDrawn: s.chunks_drawn, occlusion: s.occlusion };
  if (read === "rgba8" && keep) {
    if (!kept.has(keep)) kept.set(keep, []);
    kept.get(keep).push(lastRgba);
  }
  if (read === "rgba8" && compare) {
    const ref = kept.get(compare.name)?.[compare.index];
    if (!ref) throw new Error(`no kept frame ${compare.name}[${compare.index}]`);
    out.differing = differingPixelShare(lastRgba, ref);
  }
  return out;
}

// What the frame's statistics say about its targets and programs (once per configuration).
export function stats() {
  return viewer.stats();
}

// The last AO read, as base64 of its float32 bytes (little-endian, as typed arrays are here).
export function takeAo() {
  const bytes = new Uint8Array(lastAo.buffer);
  let s = "";
  for (let i = 0; i < bytes.length; i += 0x8000) s += String.fromCharCode.apply(null, bytes.subarray(i, i + 0x8000));
  return btoa(s);
}

// Channels (alpha aside) of the last RGBA8 frames kept under two names that differ, and by how much.
export function channelDifference(a, b) {
  const x = kept.get(a)?.at(-1), y = kept.get(b)?.at(-1);
  if (!x || !y) throw new Error(`kept frames ${a} and ${b} are needed`);
  let channels = 0, differing = 0, max = 0;
  for (let i = 0; i < x.length && i < y.length; ++i) {
    if (i % 4 === 3) continue;
    ++channels;
    const d = Math.abs(x[i] - y[i]);
    if (d) ++differing;
    max = Math.max(max, d);
  }
  return { channels, differing, max };
}

export function forget() {
  kept.clear();
}

export function close() {
  viewer?.destroy();
  canvas?.remove();
  viewer = canvas = gl = output = null;
  lastAo = lastRgba = null;
}
