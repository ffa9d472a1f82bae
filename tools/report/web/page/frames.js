// Loaded before the engine (a classic script): takes over requestAnimationFrame so that the
// engine draws exactly when the measurement asks (reportFrames.step), each frame inside a real
// animation frame of the browser, which is also when WebGL delivers query results (timer
// and occlusion queries are never ready within the task that issued them).
(() => {
  const native = window.requestAnimationFrame.bind(window);
  let pending = new Map(), nextId = 1;
  window.requestAnimationFrame = (cb) => {
    const id = nextId++;
    pending.set(id, cb);
    return id;
  };
  window.cancelAnimationFrame = (id) => pending.delete(id);
  // Runs the callbacks the engine asked for in the next animation frame, then `after()` in the
  // same task (before the browser composites and clears the canvas). Resolves with the wall
  // time of the engine's callbacks plus `after` and with what `after` returned.
  window.reportFrames = {
    step(after) {
      return new Promise((resolve, reject) => native((ts) => {
        const list = [...pending.values()];
        pending = new Map();
        const start = performance.now();
        try {
          for (const cb of list) cb(ts);
          const value = after ? after() : undefined;
          resolve({ wallMs: performance.now() - start, value, callbacks: list.length });
        } catch (e) {
          reject(e);
        }
      }));
    },
  };
})();
