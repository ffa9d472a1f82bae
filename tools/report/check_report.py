#!/usr/bin/python3
"""The quick report's test: every section the bench knows is on the page, measured or skipped
with a reason; every number is finite; each measured section has points through both APIs, a
knee, a default among its points, a rule, its CSV and plots; the sections' own checks (error
not growing with a parameter) pass; the browser sections (webgl2.py) have their WebGL2 part
measured (the same checks, native labels, the ao section's peers with the points' error keys)
or skipped with a reason. Never timings.
  check_report.py REPORT_DIR BENCH"""

import json
import math
import os
import subprocess
import sys
import xml.etree.ElementTree as ET

import webgl2


def finite_numbers(value, where, problems):
    if isinstance(value, bool) or value is None or isinstance(value, str):
        return
    if isinstance(value, (int, float)):
        if not math.isfinite(value):
            problems.append("%s is not finite" % where)
        return
    if isinstance(value, dict):
        for k, v in value.items():
            finite_numbers(v, "%s.%s" % (where, k), problems)
    elif isinstance(value, list):
        for i, v in enumerate(value):
            finite_numbers(v, "%s[%d]" % (where, i), problems)


def check(out_dir, bench):
    problems = []
    with open(os.path.join(out_dir, "report.json")) as f:
        report = json.load(f)
    with open(os.path.join(out_dir, "index.html")) as f:
        page = f.read()
    known = subprocess.run([bench, "--list"], capture_output=True, text=True, check=True).stdout.split()
    for key in ("date", "machine", "method", "load_average_before", "load_average_after"):
        if key not in report:
            problems.append("report.json lacks %s" % key)
    for name in known:
        s = report["sections"].get(name)
        if s is None:
            problems.append("section %s is missing" % name)
            continue
        if "id='%s'" % name not in page:
            problems.append("section %s is not on the page" % name)
        if s["skipped"]:
            if name not in report["skipped"]:
                problems.append("section %s is skipped but not listed under skipped" % name)
            continue
        for field in ("metric", "rule", "rule_text", "default", "reading", "question", "workload", "cost"):
            if not s.get(field):
                problems.append("section %s has no %s" % (name, field))
        for api in ("gl", "gles"):
            data = s["by_api"].get(api)
            if not data or len(data["points"]) < 2:
                problems.append("section %s has fewer than 2 points through %s" % (name, api))
                continue
            labels = [p["label"] for p in data["points"]]
            if len(set(labels)) != len(labels):
                problems.append("section %s (%s) repeats a label" % (name, api))
            if data["knee"] not in labels:
                problems.append("section %s (%s): no knee among the points" % (name, api))
            if s["default"] not in labels:
                problems.append("section %s (%s): the default %r is not a measured point" % (
                    name, api, s["default"]))
            for p in data["points"]:
                if s["metric"] not in p["error"]:
                    problems.append("section %s point %s lacks the metric %s" % (name, p["label"], s["metric"]))
                if not isinstance(p["ms"], (int, float)) or p["ms"] < 0:
                    problems.append("section %s point %s has no cost" % (name, p["label"]))
        finite_numbers(s["by_api"], "sections.%s" % name, problems)
        finite_numbers(s.get("peers", []), "sections.%s.peers" % name, problems)
        webgl2.check(s, problems)
        for failure in s["check_failures"]:
            problems.append("section %s: %s" % (name, failure))
        files = [s["csv"]] + s["plots"]
        for fname in files:
            path = os.path.join(out_dir, fname)
            if not os.path.isfile(path) or os.path.getsize(path) == 0:
                problems.append("section %s: %s is missing or empty" % (name, fname))
        for svg in s["plots"]:
            try:
                root = ET.parse(os.path.join(out_dir, svg)).getroot()
                if not root.tag.endswith("svg"):
                    problems.append("%s is not an SVG" % svg)
            except (ET.ParseError, OSError) as e:
                problems.append("%s: %s" % (svg, e))
    return problems


def main():
    if len(sys.argv) != 3:
        print(__doc__, file=sys.stderr)
        return 2
    problems = check(sys.argv[1], sys.argv[2])
    for p in problems:
        print("check_report: %s" % p, file=sys.stderr)
    if problems:
        return 1
    print("check_report: %s passes" % sys.argv[1])
    return 0


if __name__ == "__main__":
    sys.exit(main())
