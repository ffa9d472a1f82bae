// Reads an exact (float32) .tdmesh (format: docs/mesh-cache.md) and writes the geometry as flat
// typed arrays, so the peer engines build their meshes from typed arrays without any parser:
//   OUT/positions.f32  OUT/normals.f32  OUT/uvs.f32   (vertices, grouped by material)
//   OUT/indices.u32   per material group, relative to the group's first vertex
//   OUT/indices.u16   the same triangles, relative to their piece's first vertex (the .tdmesh's
//                     own 16-bit indices: for the "pieces" variants, ~600 meshes like Teardrop)
//   OUT/meta.json     counts, bounds, materials, groups, pieces, the cameras (corner; street
//                     from the city.view.json beside the .tdmesh), lights
//   node bench/web/flatten.mjs CITY.tdmesh OUT_DIR
import { existsSync, mkdirSync, readFileSync, writeFileSync, renameSync } from "node:fs";
import { dirname, join } from "node:path";
import { fileURLToPath } from "node:url";
import { cornerCamera, streetCamera, LIGHTS, AO } from "./camera.mjs";

const SECTION = { info: 1, materials: 2, shapes: 3, chunks: 4, vertices: 5, indices: 6, strings: 7 };

export function readTdmesh(path) {
  const buf = readFileSync(path);
  const dv = new DataView(buf.buffer, buf.byteOffset, buf.byteLength);
  const magic = buf.subarray(0, 8).toString("latin1");
  if (magic !== "TDMESH\r\n") throw new Error(`${path}: not a .tdmesh (magic)`);
  const version = dv.getUint32(8, true);
  if (version !== 1) throw new Error(`${path}: version ${version}, this reader knows 1`);
  if (dv.getUint32(12, true) !== 0x01020304) throw new Error(`${path}: other byte order`);
  const sectionCount = dv.getUint32(20, true);
  const fileSize = Number(dv.getBigUint64(24, true));
  if (fileSize !== buf.length) throw new Error(`${path}: size ${buf.length}, header says ${fileSize}`);
  const tableOffset = Number(dv.getBigUint64(32, true));
  const sections = {};
  for (let i = 0; i < sectionCount; ++i) {
    const at = tableOffset + 32 * i;
    sections[dv.getUint32(at, true)] = {
      offset: Number(dv.getBigUint64(at + 8, true)),
      size: Number(dv.getBigUint64(at + 16, true)),
      count: Number(dv.getBigUint64(at + 24, true)),
    };
  }
  for (const [name, kind] of Object.entries(SECTION))
    if (!sections[kind]) throw new Error(`${path}: section ${name} missing`);
  const strings = sections[SECTION.strings];
  const str = (at) => {
    const o = dv.getUint32(at, true), n = dv.getUint32(at + 4, true);
    return buf.subarray(strings.offset + o, strings.offset + o + n).toString("utf8");
  };
  const f32 = (at, n) => Array.from({ length: n }, (_, i) => dv.getFloat32(at + 4 * i, true));
  const info = sections[SECTION.info];
  const encoding = dv.getUint32(info.offset, true);
  if (encoding !== 0) throw new Error(`${path}: compact encoding; convert without --compact for the exact floats`);

  // MaterialRecord: 3 StringRef (24 B) + 11 float (44 B) = 68 B.
  const m = sections[SECTION.materials];
  const mStride = m.count ? m.size / m.count : 68;
  const materials = [];
  for (let i = 0; i < m.count; ++i) {
    const at = m.offset + i * mStride;
    materials.push({ name: str(at), diffuseMap: str(at + 8), bumpMap: str(at + 16),
                     ambient: f32(at + 24, 3), diffuse: f32(at + 36, 3), specular: f32(at + 48, 3),
                     shininess: dv.getFloat32(at + 60, true), opacity: dv.getFloat32(at + 64, true) });
  }
  // ShapeRecord: StringRef, i32 material, 9 u32, 2 u64, 6 float = 88 B.
  const s = sections[SECTION.shapes];
  const sStride = s.count ? s.size / s.count : 88;
  if (s.count && sStride !== 88) throw new Error(`${path}: shape records of ${sStride} bytes, expected 88`);
  const vSec = sections[SECTION.vertices], iSec = sections[SECTION.indices];
  const shapes = [];
  for (let i = 0; i < s.count; ++i) {
    const at = s.offset + i * sStride;
    const shape = {
      name: str(at), materialIndex: dv.getInt32(at + 8, true), encoding: dv.getUint32(at + 12, true),
      flags: dv.getUint32(at + 16, true), stride: dv.getUint32(at + 20, true),
      vertexCount: dv.getUint32(at + 24, true), indexSize: dv.getUint32(at + 28, true),
      indexCount: dv.getUint32(at + 32, true),
      vertexOffset: vSec.offset + Number(dv.getBigUint64(at + 48, true)),
      indexOffset: iSec.offset + Number(dv.getBigUint64(at + 56, true)),
      bounds: f32(at + 64, 6),
    };
    if (shape.encoding !== 0 || shape.stride < 32) throw new Error(`${path}: shape ${shape.name} is not exact float32`);
    shapes.push(shape);
  }
  return { buf, materials, shapes };
}

export function flatten(tdmeshPath, outDir) {
  const viewPath = join(dirname(tdmeshPath), "city.view.json");
  const t0 = performance.now();
  const { buf, materials, shapes } = readTdmesh(tdmeshPath);
  const dv = new DataView(buf.buffer, buf.byteOffset, buf.byteLength);
  // Groups in material order (-1, no material, last); pieces keep their file order inside.
  const keys = [...new Set(shapes.map((s) => s.materialIndex))].sort((a, b) => (a < 0) - (b < 0) || a - b);
  let vertexCount = 0, indexCount = 0;
  for (const s of shapes) { vertexCount += s.vertexCount; indexCount += s.indexCount; }
  const pos = new Float32Array(vertexCount * 3), nrm = new Float32Array(vertexCount * 3);
  const uv = new Float32Array(vertexCount * 2);
  const idx32 = new Uint32Array(indexCount), idx16 = new Uint16Array(indexCount);
  if (shapes.some((s) => s.indexSize !== 2)) throw new Error(`${tdmeshPath}: pieces with 32-bit indices (not the city?)`);
  const groups = [], pieces = [];
  let v = 0, n = 0;
  const min = [Infinity, Infinity, Infinity], max = [-Infinity, -Infinity, -Infinity];
  for (const key of keys) {
    const g = { material: key, name: key >= 0 ? materials[key].name : "(none)", vertexStart: v, indexStart: n, vertexCount: 0, indexCount: 0, pieces: 0 };
    for (const s of shapes.filter((x) => x.materialIndex === key)) {
      for (let i = 0; i < s.vertexCount; ++i) {
        const at = s.vertexOffset + i * s.stride, o = v + i;
        pos[3 * o] = dv.getFloat32(at, true); pos[3 * o + 1] = dv.getFloat32(at + 4, true); pos[3 * o + 2] = dv.getFloat32(at + 8, true);
        nrm[3 * o] = dv.getFloat32(at + 12, true); nrm[3 * o + 1] = dv.getFloat32(at + 16, true); nrm[3 * o + 2] = dv.getFloat32(at + 20, true);
        uv[2 * o] = dv.getFloat32(at + 24, true); uv[2 * o + 1] = dv.getFloat32(at + 28, true);
      }
      const base = v - g.vertexStart;
      for (let i = 0; i < s.indexCount; ++i) {
        const k = dv.getUint16(s.indexOffset + 2 * i, true);
        idx16[n + i] = k;
        idx32[n + i] = k + base;
      }
      for (let i = 0; i < 3; ++i) { min[i] = Math.min(min[i], s.bounds[i]); max[i] = Math.max(max[i], s.bounds[i + 3]); }
      pieces.push({ name: s.name, group: groups.length, vertexStart: v, vertexCount: s.vertexCount, indexStart: n, indexCount: s.indexCount, bounds: s.bounds });
      v += s.vertexCount; n += s.indexCount;
      g.vertexCount += s.vertexCount; g.indexCount += s.indexCount; g.pieces++;
    }
    groups.push(g);
  }
  const bounds = { min, max };
  const meta = {
    source: tdmeshPath, vertexCount, indexCount, triangles: indexCount / 3, bounds,
    camera: cornerCamera(bounds), lights: LIGHTS, ao: AO,
    streetCamera: existsSync(viewPath) ? streetCamera(bounds, JSON.parse(readFileSync(viewPath, "utf8"))) : null,
    materials: materials.map((m) => ({ ...m, diffuseMap: m.diffuseMap.split("/").pop() })),
    groups, pieces,
    files: { positions: "positions.f32", normals: "normals.f32", uvs: "uvs.f32", indices32: "indices.u32", indices16: "indices.u16" },
  };
  mkdirSync(outDir, { recursive: true });
  const put = (name, data) => {
    const tmp = join(outDir, name + ".tmp");
    writeFileSync(tmp, data);
    renameSync(tmp, join(outDir, name));
  };
  put("positions.f32", pos); put("normals.f32", nrm); put("uvs.f32", uv);
  put("indices.u32", idx32); put("indices.u16", idx16);
  put("meta.json", JSON.stringify(meta));  // last: its presence marks a complete folder
  return { meta, ms: performance.now() - t0 };
}

if (process.argv[1] === fileURLToPath(import.meta.url)) {
  const [input, out] = process.argv.slice(2);
  if (!input || !out) {
    console.error("usage: node bench/web/flatten.mjs CITY.tdmesh OUT_DIR");
    process.exit(2);
  }
  const { meta, ms } = flatten(input, out);
  console.log(`${out}: ${meta.vertexCount} vertices, ${meta.triangles} triangles, ${meta.groups.length} groups, ${meta.pieces.length} pieces (${ms.toFixed(0)} ms)`);
}
