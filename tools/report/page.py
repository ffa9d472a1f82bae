"""The report as one self-contained HTML page: the plots inlined as SVG, tables, method and
machine. Everything on it comes from report.json's numbers."""

import html
import os

from text import fmt

STYLE = """
body{font:14px/1.45 system-ui,sans-serif;max-width:1100px;margin:2em auto;padding:0 1em;color:#222}
h1{font-size:1.6em}h2{margin-top:2.2em;border-bottom:1px solid #ddd;padding-bottom:.2em}
table{border-collapse:collapse;font-size:12px;margin:.6em 0}td,th{border:1px solid #ddd;padding:2px 6px;text-align:right}
th{background:#f4f4f4}td.l,th.l{text-align:left}tr.knee td{background:#fdecea}tr.default td{font-weight:bold}
.reading{background:#f0f6ff;border-left:4px solid #1f77b4;padding:.5em .8em}
.skipped{background:#fff4e5;border-left:4px solid #ff7f0e;padding:.5em .8em}
.fail{color:#b00020}.plots{display:flex;flex-wrap:wrap;gap:1em}.plots svg{max-width:100%;height:auto}
code{background:#f4f4f4;padding:0 3px}
"""


def esc(s):
    return html.escape(str(s))


def points_table(section, api):
    data = section["by_api"][api]
    pts = data["points"]
    params, errors = [], []
    for p in pts:
        params += [k for k in p["params"] if k not in params]
        errors += [k for k in p["error"] if k not in errors]
    out = ["<table><tr><th class=l>%s point</th>" % esc(api)]
    out += ["<th>%s</th>" % esc(k) for k in params]
    out += ["<th>%s%s</th>" % (esc(k), " ★" if k == section["metric"] else "") for k in errors]
    out += ["<th>ms</th></tr>"]
    for p in pts:
        cls = []
        if p["label"] == data["knee"]:
            cls.append("knee")
        if p["label"] == section["default"]:
            cls.append("default")
        tags = (" (knee)" if "knee" in cls else "") + (" (default)" if "default" in cls else "")
        out.append("<tr class='%s'><td class=l>%s%s</td>" % (" ".join(cls), esc(p["label"]), tags))
        out += ["<td>%s</td>" % esc(fmt(p["params"].get(k, ""))) for k in params]
        out += ["<td>%s</td>" % esc(fmt(p["error"].get(k))) for k in errors]
        out.append("<td>%s</td></tr>" % esc(fmt(p["ms"])))
    out.append("</table>")
    return "".join(out)


def peers_table(section):
    """The browser peers' AO errors (ao), with the keys the section's points have."""
    peers = section.get("peers", [])
    if not peers:
        return ""
    keys = []
    for p in peers:
        keys += [k for k in p["error"] if k not in keys]
    out = ["<table><tr><th class=l>browser peer</th>"]
    out += ["<th>%s%s</th>" % (esc(k), " ★" if k == section["metric"] else "") for k in keys]
    out += ["<th>frame ms (whole frame, context only)</th></tr>"]
    for p in peers:
        out.append("<tr><td class=l>%s</td>" % esc(p["label"]))
        out += ["<td>%s</td>" % esc(fmt(p["error"].get(k))) for k in keys]
        out.append("<td>%s</td></tr>" % esc(fmt(p.get("frame_ms"))))
    out.append("</table>")
    return "".join(out)


def browser_html(s):
    """What the browser half measured on, or why it did not run."""
    h = []
    for api, why in s.get("skipped_apis", {}).items():
        h.append("<p class=skipped>Not measured through %s: %s</p>" % (esc(api), esc(why)))
    data = s["by_api"].get("webgl2")
    if data:
        h.append("<p><b>Through webgl2:</b> %s. <b>Cost:</b> %s.%s</p>" % (
            esc(data["workload"]), esc(data["cost"]),
            " <b>AO read back as</b> %s." % esc(data["ao_readback"]) if data.get("ao_readback") else ""))
    if s.get("peers_skipped"):
        h.append("<p class=skipped>The browser peers were not measured: %s</p>" % esc(s["peers_skipped"]))
    return "".join(h)


def section_html(name, s, out_dir):
    h = ["<h2 id='%s'>%s <small>(<code>%s</code>)</small></h2>" % (esc(name), esc(s["title"]),
                                                                 esc(name))]
    h.append("<p>%s</p>" % esc(s["question"]))
    if s["skipped"]:
        h.append("<p class=skipped>Skipped: %s</p>" % esc(s["skipped"]))
        return "".join(h)
    h.append("<p class=reading>%s</p>" % esc(" ".join(
        t for t in (s["reading"], s.get("reading_webgl2", ""), s.get("reading_peers", "")) if t)))
    h.append("<p><b>Rule:</b> the knee is %s. <b>Default:</b> <code>%s</code>%s.</p>" % (
        esc(s["rule_text"]), esc(s["default"]),
        " (at the knee)" if s["default_at_knee"] else " (not the knee)"))
    h.append("<p><b>Workload:</b> %s. <b>Cost:</b> %s. <b>Primary error</b> (★): %s.</p>" % (
        esc(s["workload"]), esc(s["cost"]), esc(s["metric_text"])))
    h.append(browser_html(s))
    h.append("<div class=plots>")
    for svg in s.get("plots", []):
        with open(os.path.join(out_dir, svg)) as f:
            h.append("<figure>%s<figcaption><a href='%s'>%s</a></figcaption></figure>" % (
                f.read(), esc(svg), esc(svg)))
    h.append("</div>")
    for api in s["by_api"]:
        h.append(points_table(s, api))
    h.append(peers_table(s))
    for n in s["notes"]:
        h.append("<p>%s</p>" % esc(n))
    for n in s["by_api"].get("webgl2", {}).get("notes", []):
        h.append("<p><b>webgl2:</b> %s</p>" % esc(n))
    if s["check_failures"]:
        h.append("<p class=fail>Checks that failed: %s</p>" % esc("; ".join(s["check_failures"])))
    h.append("<p>Data: <a href='%s'>%s</a>, <code>report.json</code> → <code>sections.%s</code>."
             " Measured in %s.</p>" % (
                 esc(s["csv"]), esc(s["csv"]), esc(name),
                 " and ".join("%s s (%s)" % (fmt(d["seconds"]), esc(api)) for api, d in s["by_api"].items())))
    return "".join(h)


def render(report, out_dir):
    m = report["machine"]
    h = ["<!doctype html><html lang=en><meta charset=utf-8><title>Teardrop: what accuracy costs"
         " in time</title><style>%s</style><body>" % STYLE]
    h.append("<h1>Teardrop: what accuracy costs in time%s</h1>" % (
        " (quick run: small sizes, few points)" if report["quick"] else ""))
    h.append("<p>Generated by <code>./teardrop report%s</code> on %s from commit <code>%s</code>%s"
             "; measuring took %s s%s. Regenerate it; never edit it.</p>" % (
                 " --quick" if report["quick"] else "", esc(report["date"]), esc(m["commit"]),
                 " (with uncommitted changes)" if m["dirty"] else "", fmt(report["seconds"]),
                 " (this page was redrawn from that run's raw data at commit <code>%s</code>: "
                 "<code>--reuse-raw</code>)" % esc(report.get("redrawn_at_commit", "?"))
                 if report.get("redrawn_from_raw") else ""))
    h.append("<p><b>Machine:</b> %s, %s cores, %s; %s (%s). Load average before %s, after %s.</p>"
             % (esc(m["cpu"]), esc(m["cores"]), esc(m["os"]), esc(m["gl_renderer"]),
                esc(m["gl_version"]),
                " ".join("%.2f" % v for v in report["load_average_before"]),
                " ".join("%.2f" % v for v in report["load_average_after"])))
    h.append("<p><b>Method:</b> %s</p>" % esc(report["method"]))
    h.append("<ul>")
    for name, s in report["sections"].items():
        h.append("<li><a href='#%s'>%s</a>: %s</li>" % (
            esc(name), esc(s["title"]),
            esc(("skipped: " + s["skipped"]) if s["skipped"] else s["reading"])))
    h.append("</ul>")
    for name, s in report["sections"].items():
        h.append(section_html(name, s, out_dir))
    h.append("</body></html>\n")
    return "".join(h)
