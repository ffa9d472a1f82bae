"""The report's browser half (WebGL2 in headless Chromium, tools/report/web/): which sections
have it, running it, and the sentences the page reads from its numbers, including the ao
section's comparison of the shipped default with every browser peer."""

import json
import math
import os
import shutil
import subprocess
import sys
import time

from text import fmt

# The sections whose browser path differs from the native one (issue 12): AO (its targets and
# precision in WebGL2), the sRGB encode (pow() in SwiftShader), occlusion culling (query
# results only after the browser has had a frame).
SECTIONS = ("ao", "srgb", "occlusion")
API = "webgl2"
# The keys a peer's error has, as the ao section's points have them.
PEER_KEYS = ("mean", "p95", "fitted", "ssim", "temporal")


def run(root, name, native_json, out_json, data, site, bin_dir, quick):
    """Measures `name` in the browser; returns (section JSON, seconds). A part that cannot run
    here comes back with "skipped" set; a failure raises RuntimeError."""
    node = shutil.which("node")
    started = time.monotonic()
    if not node:
        with open(native_json) as f:
            native = json.load(f)
        section = {k: native[k] for k in ("section", "title", "metric", "default")}
        section.update(api=API, skipped="node is missing (apt-get install nodejs)", points=[])
        with open(out_json, "w") as f:
            json.dump(section, f)
        return section, 0.0
    cmd = [node, os.path.join(root, "tools/report/web/sections.mjs"), name, "--native", native_json,
           "--out", out_json, "--data", data, "--site", site, "--bin", bin_dir]
    if quick:
        cmd.append("--quick")
    result = subprocess.run(cmd, capture_output=True, text=True)
    seconds = time.monotonic() - started
    if result.returncode != 0:
        raise RuntimeError("section %s (%s) failed (exit %d): %s" % (
            name, API, result.returncode, (result.stderr or result.stdout).strip()[-2000:]))
    for line in result.stderr.splitlines():  # where its time went ("web ao: ... s")
        if line.startswith("web "):
            print("report:   %s" % line, file=sys.stderr)
    with open(out_json) as f:
        return json.load(f), seconds


def _point(data, label):
    return next((p for p in data["points"] if p["label"] == label), None)


def reading(section):
    """One sentence on the browser's points: its knee and the default there."""
    data = section["by_api"].get(API)
    if not data:
        return ""
    metric = section["metric"]
    k, d = _point(data, data["knee"]), _point(data, section["default"])
    if k is None:
        return "In the browser no point meets the rule."
    text = "In the browser (WebGL2, SwiftShader) the knee is %s (%s %s at %s ms)" % (
        k["label"], metric, fmt(k["error"][metric]), fmt(k["ms"]))
    if d is None:
        return text + "; the default was not measured there."
    if d["label"] == k["label"]:
        return text + ", which is the default."
    return text + "; the default %s has %s %s at %s ms." % (d["label"], metric, fmt(d["error"][metric]),
                                                           fmt(d["ms"]))


def _below_all(value, peers, key):
    """Peers whose `key` error the value does not beat, and whether it beats them all."""
    worse = [p["label"] for p in peers if not value < p["error"][key]]
    return not worse, worse


def peers_reading(section):
    """The horizon goal's browser half: is the shipped default's AO closer to the reference than
    every browser peer's, by mean and by fitted error? Judged on the browser's own measurement
    of the default (same browser, cameras, size and reference as the peers), and stated for the
    native measurement too. "" without peers."""
    peers = [p for p in section.get("peers", []) if all(
        isinstance(p["error"].get(k), (int, float)) for k in ("mean", "fitted"))]
    if not peers:
        return ""
    parts = []
    for api in (API, section["primary_api"]):
        data = section["by_api"].get(api)
        d = data and _point(data, section["default"])
        if d is None:
            continue
        mean_ok, mean_not = _below_all(d["error"]["mean"], peers, "mean")
        fit_ok, fit_not = _below_all(d["error"]["fitted"], peers, "fitted")
        verdict = "below every peer's on both" if mean_ok and fit_ok else "not below every peer's: %s" % "; ".join(
            s for s in ("mean not below %s" % ", ".join(mean_not) if mean_not else "",
                        "fitted not below %s" % ", ".join(fit_not) if fit_not else "") if s)
        parts.append("the default %s measured through %s has mean %s and fitted %s: %s" % (
            d["label"], api, fmt(d["error"]["mean"]), fmt(d["error"]["fitted"]), verdict))
    if not parts:
        return ""
    best_mean = min(peers, key=lambda p: p["error"]["mean"])
    best_fit = min(peers, key=lambda p: p["error"]["fitted"])
    return ("Against the browser peers (same cameras, size and reference; closest mean %s %s, closest fitted "
            "%s %s): " % (best_mean["label"], fmt(best_mean["error"]["mean"]), best_fit["label"],
                          fmt(best_fit["error"]["fitted"])) + "; ".join(parts) + ".")


def check(section, problems):
    """check_report's part for the browser half of a section (structure and finite numbers,
    never timings): either measured or skipped with a reason; its labels are native labels."""
    name = section["name"]
    if name not in SECTIONS:
        return
    skipped = section.get("skipped_apis", {}).get(API)
    data = section["by_api"].get(API)
    if data is None:
        if not (isinstance(skipped, str) and skipped):
            problems.append("section %s: the %s part is neither measured nor skipped with a reason" % (name, API))
        return
    native = {p["label"] for p in section["by_api"][section["primary_api"]]["points"]}
    labels = [p["label"] for p in data["points"]]
    if len(labels) < 2:
        problems.append("section %s has fewer than 2 points through %s" % (name, API))
    if len(set(labels)) != len(labels):
        problems.append("section %s (%s) repeats a label" % (name, API))
    for label in labels:
        if label not in native:
            problems.append("section %s (%s): point %s is not a native point's label" % (name, API, label))
    if section["default"] not in labels:
        problems.append("section %s (%s): the default %r is not a measured point" % (name, API, section["default"]))
    if data["knee"] not in labels:
        problems.append("section %s (%s): no knee among the points" % (name, API))
    for p in data["points"]:
        e = p["error"].get(section["metric"])
        if not isinstance(e, (int, float)) or not math.isfinite(e):
            problems.append("section %s (%s) point %s lacks the metric %s" % (name, API, p["label"], section["metric"]))
        if not isinstance(p["ms"], (int, float)) or p["ms"] < 0:
            problems.append("section %s (%s) point %s has no cost" % (name, API, p["label"]))
    if name == "ao":
        check_peers(section, problems)


def check_peers(section, problems):
    if section.get("peers_skipped"):
        return
    peers = section.get("peers", [])
    if not peers:
        problems.append("section ao: no browser peers and no reason why")
    keys = set(section["by_api"][API]["points"][0]["error"]) & set(PEER_KEYS)
    for p in peers:
        if not p.get("label"):
            problems.append("section ao: a peer has no label")
        missing = keys - set(p.get("error", {}))
        if missing:
            problems.append("section ao: peer %s lacks %s" % (p.get("label"), ", ".join(sorted(missing))))
        for k, v in p.get("error", {}).items():
            if not isinstance(v, (int, float)) or not math.isfinite(v):
                problems.append("section ao: peer %s error %s is not a finite number" % (p.get("label"), k))
