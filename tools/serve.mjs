// A static file server for the web build, bound to 127.0.0.1 only.
//   node tools/serve.mjs ROOT [PORT]     (PORT 0 picks a free one)
// Also imported by the browser tests (startServer; their `routes` answer some paths
// themselves: { "/path": (req, res) => ... }, e.g. a generated model or a server that stalls).
import { createServer } from "node:http";
import { readFile, stat } from "node:fs/promises";
import { extname, join, normalize, resolve } from "node:path";
import { fileURLToPath } from "node:url";

const types = {
  ".html": "text/html; charset=utf-8", ".js": "text/javascript", ".mjs": "text/javascript",
  ".wasm": "application/wasm", ".json": "application/json", ".tdmesh": "application/octet-stream", ".png": "image/png",
  ".obj": "text/plain", ".mtl": "text/plain", ".css": "text/css",
};

export function startServer(root, port = 0, routes = {}) {
  const base = resolve(root);
  const server = createServer(async (req, res) => {
    try {
      const path = decodeURIComponent(new URL(req.url, "http://127.0.0.1").pathname);
      if (Object.hasOwn(routes, path)) return routes[path](req, res);
      let file = normalize(join(base, path));
      if (!file.startsWith(base)) throw Object.assign(new Error("outside root"), { code: 403 });
      if ((await stat(file)).isDirectory()) file = join(file, "index.html");
      const body = await readFile(file);
      res.writeHead(200, { "Content-Type": types[extname(file)] ?? "application/octet-stream",
                           "Content-Length": body.length, "Cache-Control": "no-store" });
      res.end(body);
    } catch (e) {
      const code = e.code === 403 ? 403 : 404;
      res.writeHead(code, { "Content-Type": "text/plain" });
      res.end(code === 403 ? "forbidden\n" : "not found\n");
    }
  });
  return new Promise((ok, fail) => {
    server.once("error", fail);
    server.listen(port, "127.0.0.1", () => ok({ server, url: `http://127.0.0.1:${server.address().port}/` }));
  });
}

if (process.argv[1] === fileURLToPath(import.meta.url)) {
  const [root = "build/web/site", port = "8080"] = process.argv.slice(2);
  const { url } = await startServer(root, Number(port));
  console.log(`Teardrop demo: ${url}  (Ctrl+C stops)`);
}
