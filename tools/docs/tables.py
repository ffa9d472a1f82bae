"""What each generated region of docs/ says, rendered from benchmark data (generated.py runs
these; measure.py writes docs/data/). Each renderer reads its files through Data, so a missing
or malformed file names itself, and writes Markdown whose every figure comes from the data:
tables, the line saying when, where and how it was measured, and readings computed from them."""

import json
import os


class DataError(Exception):
    pass


class Data:
    def __init__(self, root):
        self.root = root
        self._cache = {}

    def load(self, relpath):
        if relpath not in self._cache:
            path = os.path.join(self.root, relpath)
            try:
                with open(path, encoding="utf-8") as f:
                    self._cache[relpath] = json.load(f)
            except OSError as e:
                raise DataError(f"{relpath}: cannot read it ({e.strerror}); run ./teardrop docs-data")
            except json.JSONDecodeError as e:
                raise DataError(f"{relpath}: not JSON ({e})")
        return self._cache[relpath]


def num(x, digits=2):
    if x is None:
        return "–"
    return f"{x:,.{digits}f}".replace(",", " ") if abs(x) >= 10000 else f"{x:.{digits}f}"


def mib(b):
    return f"{b / 1048576:.2f} MiB"


def mb(b):
    return f"{b / 1e6:.1f} MB"


def measured_line(d):
    """When, where and how: the wrapper measure.py puts around a benchmark's own JSON."""
    m = d["machine"]
    load = d["load_average_before"][0]
    commit = m["commit"] + (" with local changes" if m.get("dirty") else "")
    return (f"Measured {d['date']} at commit {commit}: {m['cpu']} ({m['cores']} cores), "
            f"{m['gl_renderer']}, load average {load:.2f} before; `{d['command']}` "
            f"({d['seconds']:.0f} s).")


# ---------------------------------------------------------------- frame times (frame_bench)

FRAME_HI = "docs/data/frame-1280x720.json"
FRAME_LO = "docs/data/frame-320x180.json"
API = {"gl": "GL 4.2 core", "gles": "GLES 3.0"}
RENDERER = {"forward": "forward", "deferred": "deferred", "ssao": "deferred + SSAO"}


def frame_rows(data, path):
    return data.load(path)["results"]["results"]


def find(rows, **match):
    for r in rows:
        if all(r.get(k) == v for k, v in match.items()):
            return r
    raise DataError(f"no result for {match}")


def frame_forward(data):
    hi, lo = frame_rows(data, FRAME_HI), frame_rows(data, FRAME_LO)
    out = ["| scene | API | 1280×720 median / p90 ms | 320×180 median / p90 ms | GPU memory at 1280×720 |",
           "|---|---|---|---|---|"]
    for r in hi:
        if r["path"] != "forward":
            continue
        s = find(lo, scene=r["scene"], api=r["api"], path="forward")
        out.append(f"| {r['scene']} | {API[r['api']]} | {num(r['median_ms'])} / {num(r['p90_ms'])} | "
                   f"{num(s['median_ms'])} / {num(s['p90_ms'])} | {mib(r['gpu_bytes'])} |")
    out += ["", measured_line(data.load(FRAME_HI)), "", measured_line(data.load(FRAME_LO))]
    return "\n".join(out)


def frame_passes(data):
    hi = frame_rows(data, FRAME_HI)
    out = ["| scene | API | path | frame median / p90 ms | G-buffer B/px | GPU memory | GPU ms per pass |",
           "|---|---|---|---|---|---|---|"]
    for r in hi:
        passes = ", ".join(f"{k} {num(v)}" for k, v in r["pass_gpu_ms"].items())
        out.append(f"| {r['scene']} | {API[r['api']]} | {RENDERER[r['path']]} | {num(r['median_ms'])} / "
                   f"{num(r['p90_ms'])} | {r['gbuffer_bytes_per_pixel']} | {mib(r['gpu_bytes'])} | {passes} |")
    out += ["", measured_line(data.load(FRAME_HI))]
    return "\n".join(out)


def spread(values, digits=2, unit=""):
    lo, hi = min(values), max(values)
    if f"{lo:.{digits}f}" == f"{hi:.{digits}f}":
        return f"{lo:.{digits}f}{unit}"
    return f"{lo:.{digits}f}–{hi:.{digits}f}{unit}"


def frame_reading(data):
    hi, lo = frame_rows(data, FRAME_HI), frame_rows(data, FRAME_LO)
    scenes = sorted({r["scene"] for r in hi})
    gles_vs_gl = [find(hi, scene=r["scene"], api="gles", path=r["path"])["median_ms"] / r["median_ms"]
                  for r in hi if r["api"] == "gl"]
    size = [r["median_ms"] / find(lo, scene=r["scene"], api=r["api"], path="forward")["median_ms"]
            for r in hi if r["path"] == "forward"]
    deferred = [find(hi, scene=s, api="gl", path="deferred")["median_ms"] /
                find(hi, scene=s, api="gl", path="forward")["median_ms"] for s in scenes]
    ssao = [find(hi, scene=s, api="gl", path="ssao")["median_ms"] /
            find(hi, scene=s, api="gl", path="forward")["median_ms"] for s in scenes]
    fwd = find(hi, scene=scenes[0], api="gl", path="forward")
    fwd_pass = sum(fwd["pass_gpu_ms"].values())
    d = find(hi, scene=scenes[0], api="gl", path="deferred")
    s = find(hi, scene=scenes[0], api="gl", path="ssao")
    width, height = data.load(FRAME_HI)["results"]["width"], data.load(FRAME_HI)["results"]["height"]
    gbuffer = d["gbuffer_bytes_per_pixel"] * width * height
    ao_passes = {k: v for k, v in s["pass_gpu_ms"].items() if k.startswith("ssao") or k.startswith("ao")}
    return "\n".join([
        f"- GLES costs {spread(gles_vs_gl)}× what GL does for the same scene and path: one shader "
        "source, one rasteriser.",
        f"- 1280×720 has 16× the pixels of 320×180 and costs {spread(size, 1)}× the time in forward: "
        "the time follows the pixels, and per-draw CPU work does not show at these draw counts.",
        f"- Deferred costs {spread(deferred)}× forward, deferred + SSAO {spread(ssao)}× (GL, both scenes). "
        f"The G-buffer is {d['gbuffer_bytes_per_pixel']} B/px, {mib(gbuffer)} at {width}×{height}, "
        "memory forward does not allocate.",
        f"- The forward pass's timer query reads {num(fwd_pass)} ms for {scenes[0]} while its frame takes "
        f"{num(fwd['median_ms'])} ms: llvmpipe bins draws and rasterises them at the flush, after the "
        "query has ended. Passes that sample textures written earlier force that flush inside their own "
        "query, so deferred and SSAO pass times add up to their frame times. On llvmpipe, trust frame "
        "times for forward.",
        f"- The AO passes ({', '.join(f'{k} {num(v)} ms' for k, v in ao_passes.items())}, {scenes[0]}, GL) "
        "are what SSAO adds; their settings against ray-traced AO are the report's ao section.",
    ])


# ------------------------------------------------------ occlusion walk (occlusion_walk.cpp)

WALK = "docs/data/occlusion-walk-s1.json"


def walk_rows(data):
    return data.load(WALK)["results"]["results"]


def occlusion_walk(data):
    d = data.load(WALK)
    res = d["results"]
    out = ["| path | occlusion | frame ms | triangles drawn | draws | chunks hidden | frames differing | "
           "pixels differing: mean / worst frame |", "|---|---|---|---|---|---|---|---|"]
    for r in res["results"]:
        on = r["occlusion"] == "on"
        # The bench compares every frame it rendered: the walk's frames and 3 warm-up frames
        # (o.maxFrames = frames + 3 in occlusion_walk.cpp).
        differing = f"{r['frames_differing']} / {res['frames'] + 3}" if on else "—"
        pixels = (f"{100 * r['mean_pixels_differing']:.4f}% / {100 * r['worst_pixels_differing']:.3f}%"
                  if on else "—")
        ms = f"**{num(r['median_ms'], 1)}**" if on else num(r["median_ms"], 1)
        out.append(f"| {RENDERER[r['path']]} | {r['occlusion']} | {ms} | {r['mean_triangles']:,.0f} | "
                   f"{r['mean_draws']:.0f} | {r['mean_chunks_hidden']:.0f} | {differing} | {pixels} |")
    out += ["", f"{res['width']}×{res['height']}, GL 4.2 core, {res['runs']} runs of {res['frames']} frames, "
            f"{res['step']:.2f} units a frame. " + measured_line(d)]
    return "\n".join(out)


def occlusion_walk_reading(data):
    rows = walk_rows(data)
    res = data.load(WALK)["results"]
    pixels = res["width"] * res["height"]
    f_off = find(rows, path="forward", occlusion="off")
    f_on = find(rows, path="forward", occlusion="on")
    s_off = find(rows, path="ssao", occlusion="off")
    s_on = find(rows, path="ssao", occlusion="on")
    share = f_on["mean_triangles"] / f_off["mean_triangles"]
    return "\n".join([
        f"- Occlusion culling draws {100 * share:.0f}% of the triangles in the frustum (1 in "
        f"{1 / share:.1f}), and forward frames take {f_on['median_ms'] / f_off['median_ms']:.2f}× the time. "
        f"Deferred + SSAO gains less ({s_on['median_ms'] / s_off['median_ms']:.2f}×) because its "
        "full-screen passes do not depend on the geometry.",
        f"- The error while walking: {100 * f_on['mean_pixels_differing']:.4f}% of the pixels on average "
        f"({f_on['mean_pixels_differing'] * pixels:.0f} of {pixels:,}), "
        f"{100 * f_on['worst_pixels_differing']:.3f}% ({f_on['worst_pixels_differing'] * pixels:.0f}) in the "
        "worst frame, each for one frame.",
        f"- The test boxes cost draws ({f_on['mean_draws'] - f_off['mean_draws']:+.0f} a frame: "
        f"{f_on['mean_chunks_hidden']:.0f} boxes, minus the runs of chunks that are no longer merged), "
        "which on llvmpipe are cheap; the fill of the boxes is depth-only.",
    ])


WEB_OCCLUSION = "bench/web/results/s0.1-street-occlusion-diagnostic.json"


def occlusion_browser(data):
    j = data.load(WEB_OCCLUSION)
    out = ["| page | occlusion | steady median ms | triangles drawn | chunks hidden |", "|---|---|---|---|---|"]
    for engine, page, occ in [("teardrop-forward-noocclusion", "forward", "off"),
                              ("teardrop-forward", "forward", "auto"),
                              ("teardrop-ssao-noocclusion", "deferred + SSAO", "off"),
                              ("teardrop-ssao", "deferred + SSAO", "auto")]:
        runs = [r for r in j["results"] if r["engine"] == engine and not r.get("failed")]
        if not runs or engine not in j["summary"]:
            raise DataError(f"{WEB_OCCLUSION}: no runs of {engine}")
        tris = [r["info"]["triangles"] for r in runs]
        hidden = [r["info"]["occlusion"]["chunks_hidden"] for r in runs]
        med = j["summary"][engine]["medianMs"]
        ms = f"**{med:,.0f}**" if occ == "auto" else f"{med:,.0f}"
        out.append(f"| {page} | {occ} | {ms} | {spread([t / 1000 for t in tris], 0, ' k')} | "
                   f"{spread(hidden, 0)} |")
    b = j["browser"]
    out += ["", f"Headless Chromium {b['chromium']} on SwiftShader, {b['canvas']}, the scale-{j['scale']} city "
            f"from its {j['view']} camera, {j['runs']} runs interleaved × ({j['warmup']} warm-up + {j['frames']} "
            f"frames), {j['date'][:10]}, {j['machine']['cpu']} ({j['machine']['cores']} cores)."]
    return "\n".join(out)


# --------------------------------------------------------- asset loading (asset_bench.cpp)

ASSETS = "docs/data/asset-loading-s1.json"
ASSETS_HUGE = "docs/data/asset-loading-s1-hugetlb.json"


def cases(data, path=ASSETS):
    return {c["name"]: c for c in data.load(path)["results"]["cases"]}


def assets_machine(data):
    d = data.load(ASSETS)
    m = d["results"]["machine"]
    return (f"**Machine:** {m['cpu']} ({m['cores']} cores), {m['memory_bytes'] / 1e9:.1f} GB, {m['kernel']}, "
            f"{m['page_bytes'] // 1024} KiB pages; transparent huge pages: enabled "
            f"`{m['transparent_hugepage_enabled']}`, defrag `{m['transparent_hugepage_defrag']}`; load average "
            f"{m['loadavg_end'].split()[0]} at the end. "
            + measured_line(d))


def assets_model(data):
    s = data.load(ASSETS)["results"]["source"]
    c = cases(data)
    exact = c["teardrop_obj_exact"]
    return (f"**Model:** `gen-city --scale 1` (seed 1): {mb(s['obj_bytes'])} OBJ, {s['positions']:,} positions, "
            f"{s['triangles']:,} triangles ({s['triangles'] // 2:,} quads); loaded: {s['vertices']:,} unique vertices "
            f"(4 per quad, plus {100 * (s['vertices'] / (2 * s['triangles']) - 1):.1f}% where pieces meet) in "
            f"{s['shapes']} GPU pieces and {s['chunks']} culling chunks, {mb(exact['gpu_bytes'])} GPU-ready (Exact).")


def assets_results(data):
    out = ["| Case | Wall median | Wall min | CPU median | Sys median | Peak extra | GPU-ready | Peak / GPU-ready |",
           "|---|---:|---:|---:|---:|---:|---:|---:|"]
    for c in data.load(ASSETS)["results"]["cases"]:
        gpu = mb(c["gpu_bytes"]) if c.get("gpu_bytes") else "–"
        ratio = f"{c['peak_extra_vs_gpu']:.2f}" if c.get("peak_extra_vs_gpu") else "–"
        out.append(f"| `{c['name']}` | {c['wall_ms_median']:.0f} ms | {c['wall_ms_min']:.0f} ms | "
                   f"{c['cpu_ms_median']:.0f} ms | {c['sys_ms_median']:.0f} ms | {c['peak_extra_mb']:.1f} MB | "
                   f"{gpu} | {ratio} |")
    s = data.load(ASSETS)["results"]["source"]
    out += ["", f"{data.load(ASSETS)['results']['runs']} runs. File sizes: OBJ {mb(s['obj_bytes'])}, Exact cache "
            f"{mb(s['cache_exact_bytes'])} ({s['cache_exact_bytes'] / s['obj_bytes']:.2f}×), Compact cache "
            f"{mb(s['cache_compact_bytes'])} ({s['cache_compact_bytes'] / s['obj_bytes']:.2f}×)."]
    return "\n".join(out)


TARGET_TEXT = {
    "obj_exact_vs_tinyobj": "OBJ → GPU-ready (Exact) / tinyobj `LoadObj`, wall median",
    "obj_compact_vs_tinyobj": "OBJ → GPU-ready (Compact) / tinyobj `LoadObj`, wall median",
    "cache_exact_vs_read_floor": "cache → GPU-ready (Exact) / read floor of the cache file",
    "cache_compact_vs_read_floor": "cache → GPU-ready (Compact) / read floor of the cache file",
    "cache_exact_size_vs_obj": "Exact cache size / OBJ size",
    "cache_compact_size_vs_obj": "Compact cache size / OBJ size",
    "peak_obj_exact": "peak while loading the OBJ (Exact) / GPU-ready size",
    "peak_obj_compact": "peak while loading the OBJ (Compact) / GPU-ready size",
    "peak_cache_exact": "peak while loading the cache (Exact) / GPU-ready size",
    "peak_cache_compact": "peak while loading the cache (Compact) / GPU-ready size",
}


def assets_targets(data):
    r = data.load(ASSETS)["results"]
    cpu = {"obj_exact_vs_tinyobj": r["obj_exact_vs_tinyobj_cpu"], "obj_compact_vs_tinyobj": r["obj_compact_vs_tinyobj_cpu"]}
    out = ["| Target | Measured | Limit | |", "|---|---:|---:|---|"]
    for t in r["targets"]:
        measured = f"{t['value']:.2f}" + (f" (CPU {cpu[t['name']]:.2f})" if t["name"] in cpu else "")
        verdict = "met" if t["met"] else "**missed**"
        if not t["met"] and t["name"] == "cache_exact_size_vs_obj":
            verdict += " (by design, below)"
        out.append(f"| {TARGET_TEXT.get(t['name'], t['rule'])} | {measured} | ≤ {t['limit']:g} | {verdict} |")
    return "\n".join(out)


STAGES = ["read", "parse", "normals", "chunks", "pack", "cache"]


def assets_stages(data):
    out = ["| Case | read (map) | parse | normals | chunks (Morton sort) | pack | cache (validate + checksum) | total |",
           "|---|---:|---:|---:|---:|---:|---:|---:|"]
    for name, c in cases(data).items():
        st = c.get("stages_ms_median")
        if not st:
            continue
        cells = [f"{st[k]:.0f}" if st[k] > 0 or k == "read" else "–" for k in STAGES]
        out.append(f"| `{name}` | " + " | ".join(cells) + f" | {c['wall_ms_median']:.0f} |")
    return "\n".join(out)


def assets_reading(data):
    c = cases(data)
    ex, noop = c["teardrop_obj_exact"], c["tinyobj_callback_noop"]
    parse_share = ex["stages_ms_median"]["parse"] / ex["wall_ms_median"]
    cache = c["teardrop_cache_exact"]
    cache_share = cache["stages_ms_median"]["cache"] / cache["wall_ms_median"]
    cache_rate = cache["file_bytes"] / 1e9 / (cache["stages_ms_median"]["cache"] / 1000)
    floor, huge = c["read_floor_obj"], c["read_floor_obj_hugepages"]
    first_touch = floor["file_bytes"] / 1e9 / (floor["wall_ms_median"] / 1000)
    huge_rate = huge["file_bytes"] / 1e9 / (huge["wall_ms_median"] / 1000)
    return "\n".join([
        f"- **Parse is {100 * parse_share:.0f}% of an OBJ load (Exact)**, and tinyobjloader's own tokenising "
        f"with no callbacks at all (`tinyobj_callback_noop`) takes {noop['wall_ms_min']:.0f}–"
        f"{noop['wall_ms_median']:.0f} ms of it: a loader on tinyobjloader's callback API cannot get below "
        "that for this file. The rest is Teardrop's per-corner work (index checks, per-position vertex "
        "de-duplication, `s` scanning, face areas).",
        f"- **Cache loads are {100 * cache_share:.0f}% validation and checksum** (Exact), at {cache_rate:.1f} GB/s.",
        f"- **First touch of fresh 4 KiB pages** runs at {first_touch:.2f} GB/s here (`read_floor_obj`), against "
        f"{huge_rate:.1f} GB/s into huge pages (`read_floor_obj_hugepages`): a large part of every number above.",
    ])


def assets_hugetlb(data):
    base, huge = cases(data), cases(data, ASSETS_HUGE)
    out = ["| Case | Wall median, default malloc | with `glibc.malloc.hugetlb=1` | ratio |", "|---|---:|---:|---:|"]
    for name in ["tinyobj_loadobj", "teardrop_obj_exact", "teardrop_obj_compact", "teardrop_cache_exact",
                 "read_floor_obj", "read_floor_cache_exact"]:
        a, b = base[name]["wall_ms_median"], huge[name]["wall_ms_median"]
        out.append(f"| `{name}` | {a:.0f} ms | {b:.0f} ms | {b / a:.2f} |")
    out += ["", measured_line(data.load(ASSETS_HUGE))]
    return "\n".join(out)


# ------------------------------------------------------------- the generated city (gen-city)

GEN_CITY = "docs/data/gen-city.json"
RUNGHOLT = {"positions": 3.3e6, "triangles": 5.8e6, "obj_mb": 262.9}  # the thesis's figures for McGuire's OBJ


def city_table(data):
    d = data.load(GEN_CITY)
    out = ["| scale | blocks | positions | triangles (quads × 2) | positions / triangle | OBJ | time | peak RSS |",
           "|---|---|---|---|---|---|---|---|"]
    for r in d["results"]["scales"]:
        t = r["wall_ms_median"]
        time_text = f"{t / 1000:.2f} s" if t >= 1000 else f"{t:.0f} ms"
        cells = [f"{r['scale']:g}", f"{r['blocks'][0]} × {r['blocks'][1]}", f"{r['positions']:,}",
                 f"{r['triangles']:,}", f"{r['positions'] / r['triangles']:.3f}", mb(r["obj_bytes"]), time_text,
                 f"{r['peak_rss_bytes'] / 1e6:.0f} MB"]
        if r["scale"] == 1:
            cells = [f"**{c}**" for c in cells]
        out.append("| " + " | ".join(cells) + " |")
    out += ["", f"Seed 1, medians of {d['results']['runs']} runs; {d['results']['method']}. " + measured_line(d)]
    return "\n".join(out)


def city_reading(data):
    res = data.load(GEN_CITY)["results"]
    by = {r["scale"]: r for r in res["scales"]}
    one = by[1]
    seeds = res["seeds_at_scale_1"]
    pos = [s["positions"] / 1e6 for s in seeds]
    tri = [s["triangles"] / 1e6 for s in seeds]
    return "\n".join([
        f"At scale 1 against Rungholt (≈{RUNGHOLT['positions'] / 1e6:.1f} M positions, ≈{RUNGHOLT['triangles'] / 1e6:.1f} M "
        f"triangles, {RUNGHOLT['obj_mb']} MB): {one['positions'] / 1e6:.2f} M positions, {one['triangles'] / 1e6:.2f} M "
        f"triangles, and a smaller OBJ ({mb(one['obj_bytes'])}) because its coordinates are short integers rather "
        f"than floats. Seeds {seeds[0]['seed']}–{seeds[-1]['seed']} at scale 1: {spread(pos)} M positions, "
        f"{spread(tri)} M triangles.",
        "",
        "The ratio of positions to triangles is higher at small scales because the map's edge (its stone and "
        f"water sides) has relatively more corners; triangles grow {by[0.016]['triangles'] / by[0.004]['triangles']:.1f}× "
        "from 0.004 to 0.016 (whole 24-block cells of houses fall in or out at those sizes) and "
        f"{by[1]['triangles'] / by[0.25]['triangles']:.2f}× from 0.25 to 1.",
    ])


def readme_city(data):
    s = data.load(ASSETS)["results"]["source"]
    return (f"  {s['positions']:,} positions, {s['triangles']:,} triangles, a {mb(s['obj_bytes'])} OBJ; its caches: "
            f"{mb(s['cache_exact_bytes'])} Exact, {mb(s['cache_compact_bytes'])} Compact (what the demo downloads).")


RENDERERS = {
    "city-table": city_table,
    "city-reading": city_reading,
    "readme-city": readme_city,
    "frame-forward": frame_forward,
    "frame-passes": frame_passes,
    "frame-reading": frame_reading,
    "occlusion-walk": occlusion_walk,
    "occlusion-walk-reading": occlusion_walk_reading,
    "occlusion-browser": occlusion_browser,
    "assets-machine": assets_machine,
    "assets-model": assets_model,
    "assets-results": assets_results,
    "assets-targets": assets_targets,
    "assets-stages": assets_stages,
    "assets-reading": assets_reading,
    "assets-hugetlb": assets_hugetlb,
}



# ------------------------------------------- the browser against its peers (bench/web/run.mjs)
# Regions "web-run FILE" render one run.mjs JSON: its engines, the ratios to the fastest peers
# and Teardrop's pass times (`tables.py web-run FILE` prints them for a run not in the docs).

WEB_LABEL = {
    "teardrop-forward": "**Teardrop forward**", "teardrop-deferred": "**Teardrop deferred**",
    "teardrop-ssao": "**Teardrop deferred + SSAO**", "three-forward": "three.js forward (Phong)",
    "three-ssaopass": "three.js + SSAOPass", "three-n8ao": "three.js + N8AOPass",
    "babylon-forward": "Babylon.js forward (Standard)", "babylon-ssao2": "Babylon.js + SSAO2RenderingPipeline",
    "playcanvas-forward": "PlayCanvas forward (Standard)", "playcanvas-ssao": "PlayCanvas + CameraFrame SSAO",
    "raw-webgl2": "raw WebGL2, one draw", "three-forward-pieces": "three.js forward, 576/72 pieces",
    "babylon-forward-pieces": "Babylon.js forward, pieces", "playcanvas-forward-pieces": "PlayCanvas forward, pieces",
    "teardrop-forward-2lights": "diagnostic: Teardrop forward, 2 constant-indexed lights",
    "teardrop-ssao-nogeterror": "diagnostic: Teardrop SSAO, getError() answered locally",
}


def js_round(x):
    """Half away from zero, as JavaScript's toLocaleString rounds (the committed tables were made so)."""
    import math
    return int(math.floor(abs(x) + 0.5)) * (1 if x >= 0 else -1)


def web_int(x):
    return "–" if x is None else f"{js_round(x):,}"


def web_run(data, path):
    j = data.load(path)

    def ok(engine):
        return [r for r in j["results"] if r["engine"] == engine and not r.get("failed")]

    def triangles(engine):
        rows = ok(engine)
        info = (rows[0].get("info") or {}) if rows else {}
        if engine.startswith("teardrop") or engine.startswith("three"):
            return info.get("triangles")
        if engine.startswith("raw"):
            return j["model"]["triangles"]
        return None

    m = j["model"]
    runs = j["runs"]
    out = [f"{m['triangles']:,} triangles, {m['vertices']:,} vertices, {m['pieces']} pieces — {runs} "
           f"run{'s' if runs != 1 else ''} × ({j['warmup']} warm-up + {j['frames']} frames); "
           f"{j['date'][:10]}, Chromium {j['browser']['chromium']}, {j['browser']['canvas']}; `{path}`", "",
           "| engine | time to first frame (ms) | of which load (ms) | first frame (ms) | steady median (ms) | "
           "steady p90 (ms) | triangles drawn |", "|---|---:|---:|---:|---:|---:|---:|"]
    for engine, s in j["summary"].items():
        partial = f" ({s['runs']}/{runs} runs)" if s["runs"] < runs else ""
        out.append(f"| {WEB_LABEL.get(engine, engine)} | {web_int(s['ttffMs'])} | {web_int(s['loadedMs'])} | "
                   f"{web_int(s['firstFrameOnlyMs'])} | {web_int(s['medianMs'])} | {web_int(s['p90Ms'])} | "
                   f"{web_int(triangles(engine))} |{partial}")
    r = j["ratios"]
    out += ["", "| ratio (median of per-run ratios) | value | target | per run (fastest peer) |", "|---|---:|---|---|"]

    def line(name, x, target=None):
        if not x or x.get("median") is None:
            return
        per = ", ".join(f"{p['ratio']:.2f} ({p['fastest']})" for p in x["perRun"])
        verdict = f"≤ {target:g}: **{'met' if x['median'] <= target else 'not met'}**" if target else ""
        out.append(f"| {name} | {x['median']:.2f} | {verdict} | {per} |")

    line("Teardrop forward ÷ fastest peer forward, steady", r["forward"]["steady"], r["forward"].get("target"))
    line("Teardrop forward ÷ fastest peer forward, first frame", r["forward"].get("ttff"))
    line("Teardrop forward ÷ fastest peer forward with pieces, steady", (r.get("forwardVsPieces") or {}).get("steady"))
    line("Teardrop forward ÷ raw WebGL2, steady", r["forwardVsRaw"]["steady"])
    line("Teardrop deferred ÷ fastest peer forward, steady", r["deferredVsForward"]["steady"])
    line("Teardrop deferred+SSAO ÷ fastest peer AO, steady", r["ssao"]["steady"], r["ssao"].get("target"))
    line("Teardrop deferred+SSAO ÷ fastest peer AO, first frame", r["ssao"].get("ttff"))
    line("diagnostic: forward with 2 constant lights ÷ fastest peer forward", (r.get("diagnostic2Lights") or {}).get("steady"))
    line("diagnostic: SSAO without getError ÷ fastest peer AO, steady", (r.get("diagnosticSsaoNoGetError") or {}).get("steady"))
    line("diagnostic: SSAO without getError ÷ fastest peer AO, first frame", (r.get("diagnosticSsaoNoGetError") or {}).get("ttff"))
    out += ["", "| Teardrop page | GPU pass times, last frame (ms, timer queries) | frames drawn while loading "
            "(main-thread ms in them) | model download done at (ms) |", "|---|---|---|---:|"]
    for engine in [e for e in j["summary"] if e.startswith("teardrop")]:
        rows = ok(engine)
        if not rows:
            continue

        def med(f):
            values = sorted(v for v in (f(x) for x in rows) if v is not None)
            return values[len(values) >> 1] if values else None
        passes = ", ".join(f"{p['pass']} {web_int(p['ms'])}" for p in ((rows[0].get("info") or {}).get("pass_ms") or []))
        before = lambda x, k: (x.get("beforeReady") or {}).get(k)  # noqa: E731
        out.append(f"| {engine} | {passes} | {web_int(med(lambda x: before(x, 'frames')))} "
                   f"({web_int(med(lambda x: before(x, 'ms')))}) | "
                   f"{web_int(med(lambda x: (x.get('marks') or {}).get('download_done')))} |")
    return "\n".join(out)


PARAMETRIC = {"web-run": web_run}


def ratio(j, kind, which="steady"):
    x = (j["ratios"].get(kind) or {}).get(which) or {}
    if x.get("median") is None:
        raise DataError(f"{j.get('_path', 'a run')}: no {kind} {which} ratio")
    return x["median"]


def verdict(value, target=0.8):
    return "met" if value <= target else "not met"


R3 = {"s1a": "bench/web/results/s1-street-round3.json", "s1b": "bench/web/results/s1-street-round3b.json",
      "s01a": "bench/web/results/s0.1-street-round3.json", "s01b": "bench/web/results/s0.1-street-round3b.json",
      "detail": "bench/web/results/s0.1-detail-round3.json"}
R2 = {"s1a": "bench/web/results/s1-street-run1.json", "s1b": "bench/web/results/s1-street-run2.json",
      "s01": "bench/web/results/s0.1-street.json"}


def web_summary(data):
    j = {k: data.load(v) for k, v in R3.items()}
    k = {k: data.load(v) for k, v in R2.items()}
    f = {n: ratio(x, "forward") for n, x in j.items()}
    s = {n: ratio(x, "ssao") for n, x in j.items()}
    ttff = [ratio(j[n], "forward", "ttff") for n in ("s1b", "s01b", "detail")]
    both = lambda a, b, d: f"{d[a]:.2f}× and {d[b]:.2f}×"  # noqa: E731
    met = all(v <= 0.8 for n, v in f.items() if n != "detail") and all(v <= 0.8 for n, v in s.items() if n != "detail")
    r2f = [ratio(k[n], "forward") for n in k]
    r2s = [ratio(k[n], "ssao") for n in k]
    return (
        f"**Round 3 ({j['s1a']['date'][:10]}), standing in a street** (the generator's `city.view.json`, below; "
        f"Teardrop culls what the street's walls hide, docs/occlusion.md): at full scale "
        f"({j['s1a']['model']['triangles'] / 1e6:.1f} M triangles) forward is **{both('s1a', 's1b', f)}** the fastest "
        f"peer forward and deferred + SSAO **{both('s1a', 's1b', s)}** the fastest peer AO, in two passes; at scale 0.1 "
        f"({j['s01a']['model']['triangles'] / 1e6:.1f} M) **{both('s01a', 's01b', f)}** forward and "
        f"**{both('s01a', 's01b', s)}** SSAO in two passes of {j['s01a']['runs']} runs each (targets ≤ 0.8×: "
        f"{'all met' if met else 'not all met'}). In the view down into the streets (`--view detail`, scale 0.1), "
        f"where less is hidden, forward is **{f['detail']:.2f}×** ({verdict(f['detail'])}) and SSAO "
        f"**{s['detail']:.2f}×** ({verdict(s['detail'])}); Teardrop's deferred renderer without AO is "
        f"{ratio(j['detail'], 'deferredVsForward'):.2f}× the fastest peer forward there. Time to first frame is "
        f"{spread(ttff)}× the fastest peer's (the runs without the first passes' camera-fetch artefact). "
        f"Round 2 ({k['s1a']['date'][:10]}, in the old street view, tables below): forward {spread(r2f)}× and SSAO "
        f"{spread(r2s)}×. Round 1 (`b949ee9`): its tables are in that commit's docs/web-peers.md; its runs' JSON "
        "was not kept.")


def occlusion_browser_reading(data):
    j = data.load(WEB_OCCLUSION)
    m = {e: j["summary"][e]["medianMs"] for e in j["summary"]}
    peers = {e: v for e, v in m.items() if not e.startswith("teardrop")}
    fastest = min(peers, key=peers.get)
    return (f"So in the browser, occlusion culling takes forward to "
            f"{m['teardrop-forward'] / m['teardrop-forward-noocclusion']:.2f}× and deferred + SSAO to "
            f"{m['teardrop-ssao'] / m['teardrop-ssao-noocclusion']:.2f}× of their time without it; without it "
            f"forward would be {m['teardrop-forward-noocclusion'] / peers[fastest]:.2f}× the fastest peer in this run "
            f"({WEB_LABEL.get(fastest, fastest)}, {peers[fastest]:,.0f} ms).")


RENDERERS.update({"web-summary": web_summary, "occlusion-browser-reading": occlusion_browser_reading})


# ----------------------------------------------------------- the browser soak (soak.mjs)

SOAK = "bench/web/results/soak-s1-2026-12-18.json"
SOAK_RUN1 = "bench/web/results/soak-s1-2026-12-18-run1.json"


def pct(x):
    return f"{100 * x:+.2f} %" if x else "0 %"


def soak_setting(data):
    j = data.load(SOAK)
    o, m, c = j["options"], j["machine"], j["city"]
    return (f"{j['date'][:10]}, {m['cpu']} ({m['cpus']} cores, {m['memoryBytes'] / 2**30:.1f} GiB; shared with other "
            f"work during the runs, so the frame rates are low), {m['browser']}; the city at scale {c['scale']} "
            f"({c['triangles']:,} triangles, loaded in {c['loadSeconds']:.0f} s), {o['size']}, {o['minutes']} minutes of "
            f"walking in {o['segmentSeconds']} s segments after {o['warmupSeconds']} s of warm-up, {o['losses']} losses, "
            f"{o['cycles']} create/destroy cycles; {j['seconds'] / 60:.0f} minutes in all. `{SOAK}`: "
            f"{'every target met' if j['pass'] else 'targets missed: ' + '; '.join(j['failures'])}.")


def soak_table(data):
    j = data.load(SOAK)
    p = j["phases"]
    w, l, c = p["walk"], p["loss"], p["cycles"]
    rows = [("walk", f"{w['samples']} samples after warm-up, {w['fps']:.1f} fps; {w['pathBetweenSamples']:.0f} units "
                     f"walked between samples; growth of the worst of {', '.join(w['comparedPerRenderer'])}", w["growth"]),
            ("context loss", f"{l['cycles']} loss/restore cycles; every restore {l['gpuBytes']:,} GPU bytes "
                             f"({l['cyclesWithOtherGpuBytes']} cycles with other)", l["growth"]),
            ("create/destroy", f"{c['cycles']} cycles, measured from the {c['warmupCycles']}th; destroyed engines alive "
                               f"after a collection: {c['destroyedEnginesStillAlive']} of {c['cycles']}", c["growth"])]
    out = ["| phase | what ran | JS heap | WebAssembly memory | GPU bytes |", "|---|---|---|---|---|"]
    for name, what, g in rows:
        out.append(f"| {name} | {what} | {pct(g['jsHeap'])} | {pct(g['wasm'])} | {pct(g['gpu'])} |")
    out += ["", f"Errors: {len(j['errors'])} ({j['warnings']:,} console warnings). The walking viewer kept drawing "
            f"through all of it ({c['walkingViewerFramesAfter']:,} frames at the end). Growth target: at most "
            f"{100 * j['targets']['growth']:.0f} % in every phase."]
    return "\n".join(out)


def soak_run1(data):
    j = data.load(SOAK_RUN1)
    p = j["phases"]
    return (f"- Run 1 (before the second change; `{SOAK_RUN1}`): walk {p['walk']['samples']} samples after warm-up at "
            f"{p['walk']['fps']:.1f} fps, growth JS heap {pct(p['walk']['growth']['jsHeap'])}, WebAssembly "
            f"{pct(p['walk']['growth']['wasm'])}, GPU {pct(p['walk']['growth']['gpu'])}; loss JS heap "
            f"{pct(p['loss']['growth']['jsHeap'])}, WebAssembly {pct(p['loss']['growth']['wasm'])}, GPU "
            f"{pct(p['loss']['growth']['gpu'])}; create/destroy JS heap {pct(p['cycles']['growth']['jsHeap'])}, "
            f"{p['cycles']['destroyedEnginesStillAlive']} of {p['cycles']['cycles']} destroyed engines alive; "
            f"{len(j['errors'])} errors.")


RENDERERS.update({"soak-setting": soak_setting, "soak-table": soak_table, "soak-run1": soak_run1})


if __name__ == "__main__":
    import sys
    if len(sys.argv) != 3 or sys.argv[1] not in PARAMETRIC:
        sys.exit(f"usage: tables.py {'|'.join(PARAMETRIC)} FILE.json")
    print(PARAMETRIC[sys.argv[1]](Data(os.getcwd()), sys.argv[2]))
