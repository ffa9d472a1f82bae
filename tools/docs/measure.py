#!/usr/bin/python3
"""`teardrop docs-data`: runs the benchmarks whose results docs/ shows as tables, and writes
each one's JSON, wrapped with the command, date, commit and machine, into docs/data/. The
tables are then rendered from those files by generated.py; nothing in them is typed by hand.

    measure.py --root ROOT --teardrop BIN [--only frame,assets,occlusion] [--city DIR]

Each measurement runs alone (nothing else should run on the machine meanwhile: the load
average before and after is recorded beside the results). What each one runs is in MEASUREMENTS;
README.md beside this file lists which doc shows which."""

import argparse
import datetime
import json
import os
import subprocess
import sys
import tempfile
import time

HERE = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, os.path.join(HERE, "..", "report"))
from report import machine  # noqa: E402  (the report's machine block: CPU, GL renderer, commit)


def bench(root, name):
    return os.path.join(root, "build", "native", "bin", name)


# name -> (data file, command builder(root, city dir) -> (argv, env additions)). The benches write
# their own JSON to the path passed as {json}.
MEASUREMENTS = {
    "frame-1280x720": ("frame-1280x720.json", lambda root, city: (
        [bench(root, "teardrop-bench"), "--runs", "5", "--frames", "20", "--size", "1280x720"], {})),
    "frame-320x180": ("frame-320x180.json", lambda root, city: (
        [bench(root, "teardrop-bench"), "--runs", "5", "--frames", "30", "--size", "320x180"], {})),
    "assets": ("asset-loading-s1.json", lambda root, city: (
        [bench(root, "teardrop-asset-bench"), "--obj", os.path.join(city, "city.obj"), "--runs", "3"], {})),
    "assets-hugetlb": ("asset-loading-s1-hugetlb.json", lambda root, city: (
        [bench(root, "teardrop-asset-bench"), "--obj", os.path.join(city, "city.obj"), "--runs", "3"],
        {"GLIBC_TUNABLES": "glibc.malloc.hugetlb=1"})),
    "occlusion": ("occlusion-walk-s1.json", lambda root, city: (
        [bench(root, "teardrop-occlusion-bench"), city, "--runs", "3", "--frames", "40"], {})),
}
GROUPS = {"frame": ["frame-1280x720", "frame-320x180"], "assets": ["assets", "assets-hugetlb"],
          "occlusion": ["occlusion"], "city": ["gen-city"]}

CITY_SCALES = [0.001, 0.004, 0.01, 0.016, 0.05, 0.1, 0.25, 1]
CITY_RUNS = 3
CITY_SEEDS = [1, 2, 3, 4]  # at scale 1, once each: how much the counts vary with the seed


def measure_gen_city(teardrop):
    """gen-city per scale (seed 1), CITY_RUNS times: wall time around the process and its own
    peak RSS (wait4), with the counts it prints; then the other seeds' counts at scale 1."""
    import re
    line = re.compile(r"(\d+) positions, (\d+) triangles \((\d+) quads\), ([0-9.]+) MB, (\d+) x (\d+) blocks")

    def once(scale, seed, folder):
        started = time.monotonic()
        p = subprocess.Popen([teardrop, "gen-city", "--scale", str(scale), "--seed", str(seed), "--out", folder],
                             stdout=subprocess.PIPE, stderr=subprocess.DEVNULL, text=True)
        out = p.stdout.read()
        _, status, usage = os.wait4(p.pid, 0)
        wall = (time.monotonic() - started) * 1000
        m = line.search(out)
        if status != 0 or not m:
            raise SystemExit(f"docs-data: gen-city --scale {scale} failed: {out.strip()}")
        return {"wall_ms": wall, "peak_rss_bytes": usage.ru_maxrss * 1024, "positions": int(m.group(1)),
                "triangles": int(m.group(2)), "quads": int(m.group(3)), "obj_bytes": os.path.getsize(
                    os.path.join(folder, "city.obj")), "blocks": [int(m.group(5)), int(m.group(6))]}

    rows = []
    with tempfile.TemporaryDirectory() as tmp:
        runs = {s: [] for s in CITY_SCALES}
        for _ in range(CITY_RUNS):  # run by run across the scales, as the benches interleave
            for scale in CITY_SCALES:
                runs[scale].append(once(scale, 1, os.path.join(tmp, f"s{scale}")))
        for scale in CITY_SCALES:
            r = runs[scale]
            walls = sorted(x["wall_ms"] for x in r)
            rows.append(dict(r[0], scale=scale, seed=1, wall_ms=walls, wall_ms_median=walls[len(walls) // 2],
                             peak_rss_bytes=max(x["peak_rss_bytes"] for x in r)))
        seeds = [dict(once(1, seed, os.path.join(tmp, f"seed{seed}")), seed=seed) for seed in CITY_SEEDS]
    return {"runs": CITY_RUNS, "scales": rows, "seeds_at_scale_1": seeds,
            "method": "wall time around the gen-city process (start and exit included), output under /tmp; "
                      "peak RSS from wait4; medians of the runs, interleaved across scales"}


CUSTOM = {"gen-city": ("gen-city.json", measure_gen_city,
                       "teardrop gen-city --scale S --seed N --out /tmp/... per scale, "
                       f"{CITY_RUNS} runs; seeds {CITY_SEEDS[0]}-{CITY_SEEDS[-1]} at scale 1")}
NEEDS_CITY = {"assets", "assets-hugetlb", "occlusion"}


def make_city(teardrop, folder):
    """The full-scale generated city (seed 1) and its exact cache, as the docs' tables use."""
    if not os.path.exists(os.path.join(folder, "city.obj")):
        subprocess.run([teardrop, "gen-city", "--quiet", "--scale", "1", "--out", folder], check=True,
                       stdout=subprocess.DEVNULL)
    if not os.path.exists(os.path.join(folder, "city.tdmesh")):
        subprocess.run([teardrop, "convert", "--quiet", os.path.join(folder, "city.obj"),
                        os.path.join(folder, "city.tdmesh")], check=True)


def run_one(root, teardrop, name, city):
    out_dir = os.path.join(root, "docs", "data")
    os.makedirs(out_dir, exist_ok=True)
    if name in CUSTOM:
        data_file, measure, command = CUSTOM[name]
        load_before = list(os.getloadavg())
        started = datetime.datetime.now(datetime.timezone.utc)
        print(f"docs-data: {name}: {command}", file=sys.stderr)
        write(root, teardrop, out_dir, data_file, name, command, None, started, load_before, measure(teardrop))
        return
    data_file, build = MEASUREMENTS[name]
    argv, env_extra = build(root, city)
    with tempfile.TemporaryDirectory() as tmp:
        raw = os.path.join(tmp, "raw.json")
        env = dict(os.environ, **env_extra)
        print(f"docs-data: {name}: {' '.join(argv)}", file=sys.stderr)
        load_before = list(os.getloadavg())
        started = datetime.datetime.now(datetime.timezone.utc)
        subprocess.run(argv + ["--json", raw], check=True, env=env, cwd=root)
        with open(raw) as f:
            results = json.load(f)
    shown = [os.path.relpath(a, root) if a.startswith(root) else a for a in argv]
    if city:
        shown = ["CITY" + a[len(city):] if a.startswith(city) else a for a in shown]
    command = " ".join([f"{k}={v}" for k, v in env_extra.items()] + shown)
    write(root, teardrop, out_dir, data_file, name, command, city, started, load_before, results)


def write(root, teardrop, out_dir, data_file, name, command, city, started, load_before, results):
    wrapped = {
        "name": name,
        "command": command,
        "city": "teardrop gen-city --scale 1 (seed 1) into CITY, convert to CITY/city.tdmesh" if city else None,
        "date": started.strftime("%Y-%m-%d"),
        "seconds": round((datetime.datetime.now(datetime.timezone.utc) - started).total_seconds(), 1),
        "machine": machine(root, teardrop),
        "load_average_before": load_before,
        "load_average_after": list(os.getloadavg()),
        "results": results,
    }
    path = os.path.join(out_dir, data_file)
    with open(path + ".tmp", "w") as f:  # never a half-written data file
        json.dump(wrapped, f, indent=1, sort_keys=True)
        f.write("\n")
    os.replace(path + ".tmp", path)
    print(f"docs-data: wrote {os.path.relpath(path, root)}", file=sys.stderr)


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--root", required=True)
    ap.add_argument("--teardrop", required=True)
    ap.add_argument("--only", default=",".join(GROUPS), help="groups or measurements: " +
                    ", ".join(list(GROUPS) + list(MEASUREMENTS) + list(CUSTOM)))
    ap.add_argument("--city", help="a folder for the generated city (kept; default a temporary one)")
    args = ap.parse_args()
    names = []
    for item in args.only.split(","):
        item = item.strip()
        if item in GROUPS:
            names += GROUPS[item]
        elif item in MEASUREMENTS or item in CUSTOM:
            names.append(item)
        else:
            ap.error(f"--only: unknown measurement '{item}' (known: {', '.join(list(GROUPS) + list(MEASUREMENTS) + list(CUSTOM))})")
    root = os.path.abspath(args.root)
    with tempfile.TemporaryDirectory() as tmp:
        city = os.path.abspath(args.city) if args.city else os.path.join(tmp, "city")
        if any(n in NEEDS_CITY for n in names):
            os.makedirs(city, exist_ok=True)
            make_city(args.teardrop, city)
        for name in names:
            run_one(root, args.teardrop, name, city if name in NEEDS_CITY else None)


if __name__ == "__main__":
    main()
