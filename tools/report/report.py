#!/usr/bin/python3
"""`teardrop report`: runs every section of teardrop-report-bench through GL 4.2 and GLES 3.0,
and the sections whose browser path differs through WebGL2 in headless Chromium (webgl2.py,
web/), finds each section's Pareto front and knee, and writes index.html, report.json, a CSV
per section and the SVG plots into --out. README.md beside this file has the contract."""

import argparse
import csv
import datetime
import json
import math
import os
import platform
import subprocess
import sys
import time

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import knee  # noqa: E402
import page  # noqa: E402
import plots  # noqa: E402
import webgl2  # noqa: E402
from text import fmt  # noqa: E402

APIS = ["gl", "gles"]
PRIMARY_API = "gl"


def machine(root, teardrop):
    cpu = "unknown"
    try:
        with open("/proc/cpuinfo") as f:
            for line in f:
                if line.startswith("model name"):
                    cpu = line.split(":", 1)[1].strip()
                    break
    except OSError:
        pass
    info = {}
    try:
        info = json.loads(subprocess.run([teardrop, "info"], capture_output=True, text=True,
                                         check=True).stdout)
    except (OSError, subprocess.CalledProcessError, json.JSONDecodeError):
        pass

    def git(*args):
        try:
            return subprocess.run(["git", "-C", root] + list(args), capture_output=True,
                                  text=True, check=True).stdout.strip()
        except (OSError, subprocess.CalledProcessError):
            return ""
    return {
        "cpu": cpu,
        "cores": os.cpu_count(),
        "os": platform.platform(),
        "gl_renderer": info.get("renderer", "unknown"),
        "gl_version": info.get("version", "unknown"),
        "commit": git("rev-parse", "--short", "HEAD") or "unknown",
        "dirty": bool(git("status", "--porcelain", "--untracked-files=no")),
    }


def run_bench(bench, name, api, quick, data_dir, out_json):
    cmd = [bench, name, "--api", api, "--data", data_dir, "--out", out_json]
    if quick:
        cmd.append("--quick")
    started = time.monotonic()
    result = subprocess.run(cmd, capture_output=True, text=True)
    seconds = time.monotonic() - started
    if result.returncode != 0:
        raise RuntimeError("section %s (%s) failed (exit %d): %s" % (
            name, api, result.returncode, (result.stderr or result.stdout).strip()[-2000:]))
    with open(out_json) as f:
        return json.load(f), seconds


def reading(section):
    """One sentence written from the numbers."""
    if section["skipped"]:
        return "Not measured here: %s." % section["skipped"]
    data = section["by_api"][PRIMARY_API]
    metric = section["metric"]
    pts = {p["label"]: p for p in data["points"]}
    k, d = pts.get(data["knee"]), pts.get(section["default"])
    if k is None:
        return "No point meets the rule (%s)." % section["rule_text"]
    text = "The knee is %s (%s %s at %s ms)" % (k["label"], metric, fmt(k["error"][metric]),
                                                fmt(k["ms"]))
    if d is None:
        return text + "; the default %r is not among the measured points." % section["default"]
    if d["label"] == k["label"]:
        return text + ", which is the default."
    cost = d["ms"] / k["ms"] if k["ms"] > 0 else math.nan
    text += "; the default %s has %s %s at %s ms (%s× the knee's cost)" % (
        d["label"], metric, fmt(d["error"][metric]), fmt(d["ms"]), fmt(cost))
    if section["default_reason"]:
        text += ". It stays off the knee on purpose: " + section["default_reason"]
    return text + "."


def check_monotone(section):
    """The section's `checks`, on the primary API: results as a list of failures (strings)."""
    failures = []
    for api, data in section["by_api"].items():
        for c in section["checks"]:
            groups = {}
            for p in data["points"]:
                if c["param"] not in p["params"]:
                    continue
                rest = tuple(sorted((k, str(v)) for k, v in p["params"].items() if k != c["param"]))
                groups.setdefault(rest, []).append(p)
            for pts in groups.values():
                pts.sort(key=lambda p: p["params"][c["param"]])
                for a, b in zip(pts, pts[1:]):
                    ea, eb = a["error"].get(c["metric"]), b["error"].get(c["metric"])
                    if ea is None or eb is None:
                        continue
                    if eb > ea + c["slack"]:
                        failures.append("%s %s: %s grows from %s (%s) to %s (%s)" % (
                            api, section["name"], c["metric"], fmt(ea), a["label"], fmt(eb),
                            b["label"]))
    return failures


def merge(name, per_api, web=None, web_failure=""):
    """The section from each native API's JSON and, for the browser sections, the webgl2 JSON
    (measured, or skipped with its reason) or the reason it failed."""
    first = per_api[PRIMARY_API]
    section = {k: first[k] for k in ("title", "question", "workload", "cost", "metric",
                                     "metric_text", "rule", "default", "default_reason",
                                     "skipped", "curves", "checks", "notes")}
    section["name"] = name
    section["primary_api"] = PRIMARY_API
    section["rule_text"] = knee.describe_rule(first["metric"], first["rule"])
    section["run"] = {k: first[k] for k in ("quick", "width", "height", "runs", "frames")}
    section["by_api"] = {}
    for api, s in per_api.items():
        front = knee.pareto_front(s["points"], s["metric"])
        section["by_api"][api] = {
            "points": s["points"],
            "front": front,
            "knee": knee.knee(s["points"], s["metric"], s["rule"], s["default"]),
            "seconds": s["_seconds"],
        }
    section["skipped_apis"] = {}
    if web_failure:
        section["skipped_apis"][webgl2.API] = "the measurement failed: " + web_failure
    elif web is not None and web.get("skipped"):
        section["skipped_apis"][webgl2.API] = web["skipped"]
    elif web is not None:
        section["by_api"][webgl2.API] = {
            "points": web["points"],
            "front": knee.pareto_front(web["points"], web["metric"]),
            "knee": knee.knee(web["points"], web["metric"], web["rule"], web["default"]),
            "seconds": web["_seconds"],
            # The browser's own workload, cost and run: its cameras and size are the native
            # ones, how it renders and times is not.
            "workload": web["workload"], "cost": web["cost"], "notes": web["notes"],
            "run": {k: web[k] for k in ("quick", "width", "height", "runs", "frames")},
            "ao_readback": web.get("ao_readback", ""), "browser": web.get("browser", {}),
        }
        if "peers" in web:
            section["peers"] = web["peers"]
            section["peers_skipped"] = web.get("peers_skipped", "")
    section["points"] = first["points"]
    section["knee"] = section["by_api"][PRIMARY_API]["knee"]
    section["default_at_knee"] = section["knee"] == section["default"]
    section["reading"] = reading(section)
    section["reading_webgl2"] = webgl2.reading(section)
    section["reading_peers"] = webgl2.peers_reading(section)
    section["check_failures"] = check_monotone(section)
    return section


def write_csv(path, section):
    params, errors = [], []
    for data in section["by_api"].values():
        for p in data["points"]:
            params += [k for k in p["params"] if k not in params]
            errors += [k for k in p["error"] if k not in errors]
    with open(path, "w", newline="") as f:
        w = csv.writer(f)
        w.writerow(["api", "label"] + params + ["error." + e for e in errors] +
                   ["ms", "knee", "default"])
        for api, data in section["by_api"].items():
            for p in data["points"]:
                w.writerow([api, p["label"]] + [p["params"].get(k, "") for k in params] +
                           [p["error"].get(e, "") for e in errors] +
                           [p["ms"], int(p["label"] == data["knee"]),
                            int(p["label"] == section["default"])])
        for p in section.get("peers", []):  # measured in the browser; no cost on the axis
            w.writerow(["webgl2 peer", p["label"]] + [""] * len(params) +
                       [p["error"].get(e, "") for e in errors] + ["", 0, 0])


def main():
    ap = argparse.ArgumentParser(description=__doc__)
    ap.add_argument("--quick", action="store_true")
    ap.add_argument("--out", default="out/report")
    ap.add_argument("--sections", default="")
    ap.add_argument("--bench", required=True, help="teardrop-report-bench")
    ap.add_argument("--teardrop", required=True, help="the teardrop CLI (for `info`)")
    ap.add_argument("--data", required=True, help="where generated inputs are kept")
    ap.add_argument("--root", default=os.getcwd())
    ap.add_argument("--web-site", default=None,
                    help="the web build for the browser sections (default ROOT/build/web/site)")
    ap.add_argument("--reuse-raw", action="store_true",
                    help="redraw from OUT/raw/*.json where present instead of measuring again")
    args = ap.parse_args()

    known = subprocess.run([args.bench, "--list"], capture_output=True, text=True,
                           check=True).stdout.split()
    wanted = [s for s in args.sections.split(",") if s] or known
    unknown = [s for s in wanted if s not in known]
    if unknown:
        print("report: unknown section(s) %s (known: %s)" % (", ".join(unknown), ", ".join(known)),
              file=sys.stderr)
        return 2
    os.makedirs(args.out, exist_ok=True)
    os.makedirs(args.data, exist_ok=True)
    raw_dir = os.path.join(args.out, "raw")
    os.makedirs(raw_dir, exist_ok=True)
    web_site = args.web_site or os.path.join(args.root, "build", "web", "site")
    bin_dir = os.path.dirname(os.path.abspath(args.bench))

    report = {
        "generator": "teardrop report",
        "quick": args.quick,
        "date": datetime.datetime.now(datetime.timezone.utc).strftime("%Y-%m-%d %H:%M UTC"),
        "machine": machine(args.root, args.teardrop),
        "load_average_before": list(os.getloadavg()),
        "method": ("Every section runs natively through GL 4.2 core and GLES 3.0 (headless EGL on "
                   "the machine's driver). Timed configurations run several times, interleaved "
                   "run by run so drift on the machine hits all alike; the first frames of a run "
                   "(shader compiles, uploads) are dropped; figures are medians. The knee is the "
                   "cheapest point on the Pareto front (no other point both cheaper and more "
                   "accurate) whose primary error passes the section's rule; the primary API ("
                   + PRIMARY_API + ") decides it. The sections whose browser path differs ("
                   + ", ".join(webgl2.SECTIONS) + ") also run through Teardrop's web build in headless "
                   "Chromium (WebGL2 on SwiftShader, the CPU), on the native section's cameras and size, "
                   "for the native points the browser can set (the same labels); there the cost is "
                   "what the timer queries of EXT_disjoint_timer_query_webgl2 measure, and the ao "
                   "section adds the browser peers' AO against the same reference."),
        "sections": {},
        "skipped": {},
    }
    started = time.monotonic()
    failed = False
    # How long each section took to measure, kept beside the raw data so that a redraw
    # (--reuse-raw) still states it.
    timing_path = os.path.join(raw_dir, "timing.json")
    timing = {}
    if args.reuse_raw and os.path.isfile(timing_path):
        with open(timing_path) as f:
            timing = json.load(f)
    reused = False
    for name in wanted:
        per_api = {}
        try:
            for api in APIS:
                raw = os.path.join(raw_dir, "%s-%s.json" % (name, api))
                key = "%s-%s" % (name, api)
                if args.reuse_raw and os.path.isfile(raw):
                    with open(raw) as f:
                        s = json.load(f)
                    seconds = timing.get(key, math.nan)
                    reused = True
                else:
                    s, seconds = run_bench(args.bench, name, api, args.quick, args.data, raw)
                    timing[key] = round(seconds, 1)
                s["_seconds"] = seconds
                per_api[api] = s
                print("report: %s (%s) %.1f s" % (name, api, seconds), file=sys.stderr)
        except RuntimeError as e:
            print("report: %s" % e, file=sys.stderr)
            failed = True
            continue
        web, web_failure = None, ""
        if name in webgl2.SECTIONS and not per_api[PRIMARY_API]["skipped"]:
            raw = os.path.join(raw_dir, "%s-%s.json" % (name, webgl2.API))
            key = "%s-%s" % (name, webgl2.API)
            try:
                if args.reuse_raw and os.path.isfile(raw):
                    with open(raw) as f:
                        web = json.load(f)
                    seconds = timing.get(key, math.nan)
                    reused = True
                else:
                    web, seconds = webgl2.run(args.root, name, os.path.join(raw_dir, "%s-%s.json" % (
                        name, PRIMARY_API)), raw, args.data, web_site, bin_dir, args.quick)
                    timing[key] = round(seconds, 1)
                web["_seconds"] = seconds
                print("report: %s (%s) %.1f s%s" % (name, webgl2.API, seconds, (
                    ": skipped: " + web["skipped"]) if web.get("skipped") else ""), file=sys.stderr)
            except RuntimeError as e:
                print("report: %s" % e, file=sys.stderr)
                web_failure = str(e)[-600:]
                failed = True
        section = merge(name, per_api, web, web_failure)
        if section["skipped"]:
            report["skipped"][name] = section["skipped"]
            if args.sections:  # asked for by name: a skip is a failure, with its reason
                print("report: section %s is skipped here: %s" % (name, section["skipped"]),
                      file=sys.stderr)
                failed = True
        else:
            section["csv"] = "%s.csv" % name
            write_csv(os.path.join(args.out, section["csv"]), section)
            section["plots"] = ["%s.svg" % name]
            with open(os.path.join(args.out, section["plots"][0]), "w") as f:
                f.write(plots.error_vs_cost(section, [a for a in APIS if a in section["by_api"]]))
            if webgl2.API in section["by_api"]:  # its own axes: SwiftShader's ms are not llvmpipe's
                svg = "%s-%s.svg" % (name, webgl2.API)
                with open(os.path.join(args.out, svg), "w") as f:
                    f.write(plots.error_vs_cost(section, [webgl2.API]))
                section["plots"].append(svg)
            for i, c in enumerate(section["curves"]):
                svg = "%s-curve%d.svg" % (name, i + 1)
                with open(os.path.join(args.out, svg), "w") as f:
                    f.write(plots.curve(c))
                section["plots"].append(svg)
        report["sections"][name] = section
    with open(timing_path, "w") as f:
        json.dump(timing, f, indent=1, sort_keys=True)
    report["seconds"] = round(sum(v for v in timing.values() if math.isfinite(v)), 1) if reused \
        else round(time.monotonic() - started, 1)
    report["redrawn_from_raw"] = reused
    report["load_average_after"] = list(os.getloadavg())
    # The measuring run's date, machine and load: what a redraw must keep stating.
    run_path = os.path.join(raw_dir, "run.json")
    run_keys = ("date", "machine", "load_average_before", "load_average_after")
    if reused and os.path.isfile(run_path):
        redraw_commit = report["machine"]["commit"]
        with open(run_path) as f:
            report.update(json.load(f))
        report["redrawn_at_commit"] = redraw_commit
    else:
        with open(run_path, "w") as f:
            json.dump({k: report[k] for k in run_keys}, f, indent=1)

    with open(os.path.join(args.out, "report.json"), "w") as f:
        json.dump(report, f, indent=1, sort_keys=False, allow_nan=False,
                  default=lambda o: None)
        f.write("\n")
    with open(os.path.join(args.out, "index.html"), "w") as f:
        f.write(page.render(report, args.out))
    print("report: wrote %s (%.0f s)" % (os.path.join(args.out, "index.html"), report["seconds"]),
          file=sys.stderr)
    return 1 if failed else 0


if __name__ == "__main__":
    sys.exit(main())
