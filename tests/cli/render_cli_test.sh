#!/usr/bin/env bash
# `teardrop render` end to end, for one API: the PNG matches its golden, the statistics JSON has
# the documented fields, and bad input fails with a message naming the file.
#   render_cli_test.sh TEARDROP_BINARY API GOLDEN_DIR TESTDATA_DIR OUT_DIR
set -euo pipefail
bin=$1 api=$2 goldens=$3 testdata=$4 out=$5
mkdir -p "$out"
fail() { echo "FAIL: $*" >&2; exit 1; }

"$bin" render --api "$api" --scene primitives --size 320x180 --frames 3 \
  --out "$out/cli_primitives_$api.png" --stats "$out/cli_primitives_$api.json" 2>"$out/log_$api.txt" \
  || fail "render exited non-zero: $(cat "$out/log_$api.txt")"
# Same tolerance as the golden tests (tests/gl/GoldenTest.cpp states the reasons).
"$bin" compare "$out/cli_primitives_$api.png" "$goldens/primitives.png" \
  --max-channel 4 --max-fraction 0.003 || fail "the rendered PNG differs from its golden"

node -e '
  const s = JSON.parse(require("fs").readFileSync(process.argv[1], "utf8"));
  const want = ["api", "path", "passes", "draw_calls", "triangles", "gpu_bytes", "render_targets", "frame_ms"];
  for (const k of want) if (!(k in s)) throw new Error("stats lack " + k);
  if (s.api !== process.argv[2]) throw new Error("api " + s.api);
  if (s.path !== "forward" || JSON.stringify(s.passes) !== "[\"forward\"]") throw new Error("passes");
  if (s.draw_calls !== 6 || s.triangles <= 0 || s.gpu_bytes <= 0 || !(s.frame_ms > 0)) throw new Error("counts");
  if (s.render_targets.length !== 2 || s.render_targets[0].width !== 320) throw new Error("targets");
  if (s.effects.aa.ran || s.effects.output.ran) throw new Error("effects: " + JSON.stringify(s.effects));
  if (s.capabilities.api !== process.argv[2]) throw new Error("capabilities");
' "$out/cli_primitives_$api.json" "$api" || fail "statistics JSON"

# --model frames any OBJ and reports the load.
"$bin" render --api "$api" --model "$testdata/obj/tinyobjloader-models/cube.obj" --size 64x64 \
  --out "$out/cli_cube_$api.png" --stats "$out/cli_cube_$api.json" 2>/dev/null || fail "--model"
node -e '
  const s = JSON.parse(require("fs").readFileSync(process.argv[1], "utf8"));
  const l = s.load;
  if (l.triangles !== 12 || !(l.total_ms >= 0)) throw new Error("load report");
  for (const k of ["vertices", "dropped", "repaired", "positions", "chunks", "encoding", "gpu_bytes"])
    if (!(k in l)) throw new Error("load lacks " + k);
  for (const k of ["read", "parse", "normals", "chunks", "pack"])
    if (!(l.stages_ms[k] >= 0)) throw new Error("load lacks stage " + k);
  if (l.source !== "obj" || l.dropped !== 0) throw new Error("load source/dropped");
' "$out/cli_cube_$api.json" || fail "load report"

# gen-city -> convert -> render from the cache: the generated town goes through the same loader
# as any OBJ, and its cache renders the same picture.
city="$out/city_$api"
rm -rf "$city"
"$bin" gen-city --quiet --scale 0.002 --out "$city" >/dev/null || fail "gen-city"
for f in city.obj city.mtl city_atlas.png; do [ -s "$city/$f" ] || fail "gen-city wrote no $f"; done
"$bin" convert --quiet "$city/city.obj" "$city/city-copy.tdmesh" || fail "convert"
"$bin" render --api "$api" --model "$city/city.obj" --cache off --size 160x90 \
  --out "$city/from_obj.png" --stats "$city/from_obj.json" 2>/dev/null || fail "render the city OBJ"
"$bin" render --api "$api" --model "$city/city-copy.tdmesh" --size 160x90 \
  --out "$city/from_cache.png" --stats "$city/from_cache.json" 2>/dev/null || fail "render the cache"
"$bin" compare "$city/from_obj.png" "$city/from_cache.png" --max-channel 0 --max-fraction 0 \
  || fail "the cache renders differently from its OBJ"
node -e '
  const a = JSON.parse(require("fs").readFileSync(process.argv[1], "utf8")).load;
  const b = JSON.parse(require("fs").readFileSync(process.argv[2], "utf8")).load;
  if (b.source !== "cache" || a.source !== "obj") throw new Error("sources " + a.source + " " + b.source);
  if (a.triangles !== b.triangles || a.vertices !== b.vertices || a.positions !== b.positions)
    throw new Error("counts differ");
  if (a.materials !== 4) throw new Error("city materials " + a.materials);
' "$city/from_obj.json" "$city/from_cache.json" || fail "cache load report"
# A truncated cache is refused by name; the good one beside it is not touched by a failed convert.
head -c 1000 "$city/city-copy.tdmesh" > "$city/cut.tdmesh"
if "$bin" render --api "$api" --model "$city/cut.tdmesh" 2>"$city/err.txt"; then fail "truncated cache rendered"; fi
grep -q "cut.tdmesh: truncated" "$city/err.txt" || fail "truncated-cache error: $(cat "$city/err.txt")"
cp "$city/city-copy.tdmesh" "$city/keep.tdmesh"
if "$bin" convert --quiet "$testdata/obj/tinyobjloader-models/issue-140-zero-face-idx.obj" "$city/keep.tdmesh" 2>/dev/null; then
  fail "a malformed OBJ converted"; fi
cmp -s "$city/city-copy.tdmesh" "$city/keep.tdmesh" || fail "a failed convert changed the existing cache"
if "$bin" gen-city --scale -1 --out "$city/x" 2>/dev/null; then fail "gen-city accepted scale -1"; fi

# Bad input: an error naming the file (and line), a non-zero exit, no crash, no output written.
rm -f "$out/never.png"
if "$bin" render --api "$api" --model "$testdata/obj/tinyobjloader-models/issue-140-zero-face-idx.obj" \
     --out "$out/never.png" 2>"$out/err_$api.txt"; then fail "a malformed OBJ rendered"; fi
grep -q "issue-140-zero-face-idx.obj:16:" "$out/err_$api.txt" || fail "error lacks file:line: $(cat "$out/err_$api.txt")"
[ ! -e "$out/never.png" ] || fail "a failed render wrote its PNG"
if "$bin" render --api "$api" --model /nonexistent/missing.obj 2>"$out/err2_$api.txt"; then fail "missing OBJ"; fi
grep -q "/nonexistent/missing.obj: cannot open" "$out/err2_$api.txt" || fail "missing-file error: $(cat "$out/err2_$api.txt")"
if "$bin" render --size 12 2>/dev/null; then fail "bad --size accepted"; fi
if "$bin" render --occlusion sometimes 2>"$out/err3_$api.txt"; then fail "bad --occlusion accepted"; fi
grep -q "occlusion sometimes: expected auto, on or off" "$out/err3_$api.txt" || fail "--occlusion error: $(cat "$out/err3_$api.txt")"
if "$bin" render --ao-intensity -1 2>"$out/err4_$api.txt"; then fail "negative --ao-intensity accepted"; fi
grep -q "ao-intensity -1" "$out/err4_$api.txt" || fail "--ao-intensity error: $(cat "$out/err4_$api.txt")"
if "$bin" render --ao-resolution quarter 2>"$out/err5_$api.txt"; then fail "bad --ao-resolution accepted"; fi
grep -q "ao-resolution quarter: expected full or half" "$out/err5_$api.txt" || fail "--ao-resolution error: $(cat "$out/err5_$api.txt")"
# Half-resolution AO: the stats say so and list the upsample pass.
"$bin" render --api "$api" --scene primitives --path ssao --ao-resolution half --size 64x36 \
  --out "$out/half_ao_$api.png" --stats "$out/half_ao_$api.json" 2>/dev/null || fail "--ao-resolution half render"
node -e '
  const s = JSON.parse(require("fs").readFileSync(process.argv[1], "utf8"));
  const f = s.last_frame ?? s.lastFrame ?? s;
  const text = JSON.stringify(f);
  if (!text.includes("\"resolution\":\"half\"") || !text.includes("ssao-upsample")) throw new Error(text.slice(0, 400));
' "$out/half_ao_$api.json" || fail "half-resolution stats"
echo "render CLI ($api): ok"
