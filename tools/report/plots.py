"""The report's plots, drawn with matplotlib as SVG text (no timestamps, fixed ids, so a rerun
on the same numbers writes the same file)."""

import io
import math

import matplotlib

matplotlib.use("svg")
import matplotlib.pyplot as plt  # noqa: E402  (the backend must be chosen first)

from knee import usable  # noqa: E402

API_BROWSER = "webgl2"

matplotlib.rcParams["svg.hashsalt"] = "teardrop-report"
matplotlib.rcParams["svg.fonttype"] = "none"  # text stays text: smaller, searchable
matplotlib.rcParams["font.size"] = 9

API_STYLE = {"gl": ("#1f77b4", "o"), "gles": ("#ff7f0e", "s"), "webgl2": ("#9467bd", "D")}
# The browser peers' AO (the ao section): a line at each one's error, its marker at the right.
PEER_STYLE = [("#8c564b", "v"), ("#e377c2", "^"), ("#7f7f7f", "P"), ("#bcbd22", "X")]


def _svg(fig):
    buf = io.StringIO()
    fig.savefig(buf, format="svg", metadata={"Date": None}, bbox_inches="tight")
    plt.close(fig)
    text = buf.getvalue()
    return text[text.index("<svg"):]  # drop the XML prologue: the SVG is inlined in HTML


def _scale(ax, axis, values):
    positive = [v for v in values if math.isfinite(v) and v > 0]
    if len(positive) < 2 or max(positive) / min(positive) < 30:
        return
    if any(math.isfinite(v) and v <= 0 for v in values):
        getattr(ax, "set_%sscale" % axis)("symlog", linthresh=min(positive))
    else:
        getattr(ax, "set_%sscale" % axis)("log")


def error_vs_cost(section, apis=None):
    """Primary error against ms for the given APIs (default all), each one's Pareto front; the
    knee and default of the primary API, or of the only API drawn; the browser peers (ao) as
    labelled lines at their error, since their AO has no cost on this axis."""
    metric = section["metric"]
    apis = apis or list(section["by_api"])
    named_api = section["primary_api"] if section["primary_api"] in apis else apis[0]
    fig, ax = plt.subplots(figsize=(8.0, 4.8))
    xs, ys = [], []
    for api in apis:
        data = section["by_api"][api]
        colour, marker = API_STYLE.get(api, ("#555555", "^"))
        pts = [p for p in data["points"] if usable(p, metric)]
        x = [p["ms"] for p in pts]
        y = [p["error"][metric] for p in pts]
        xs += x
        ys += y
        ax.scatter(x, y, c=colour, marker=marker, s=22, label="%s points" % api, zorder=3)
        front = data["front"]
        ax.plot([p["ms"] for p in front], [p["error"][metric] for p in front], c=colour,
                lw=1, alpha=0.7, drawstyle="steps-post", label="%s Pareto front" % api, zorder=2)
        by_label = {p["label"]: p for p in pts}
        if api == named_api:
            # Labels on the front, the knee and the default only: the rest are in the table.
            named = {p["label"] for p in front} | {data["knee"], section["default"]}
            for p in pts:
                if p["label"] not in named:
                    continue
                ax.annotate(p["label"], (p["ms"], p["error"][metric]), fontsize=7,
                            xytext=(3, 3), textcoords="offset points", color="#333333")
            if data["knee"] in by_label:
                k = by_label[data["knee"]]
                ax.scatter([k["ms"]], [k["error"][metric]], marker="*", s=220, c="#d62728",
                           label="knee (%s)" % k["label"], zorder=4)
            if section["default"] in by_label:
                d = by_label[section["default"]]
                ax.scatter([d["ms"]], [d["error"][metric]], marker="o", s=150, facecolors="none",
                           edgecolors="#2ca02c", linewidths=2, label="default (%s)" % d["label"],
                           zorder=5)
    peers = [p for p in section.get("peers", []) if isinstance(p["error"].get(metric), (int, float))]
    ys += [p["error"][metric] for p in peers]
    _scale(ax, "x", xs)
    _scale(ax, "y", ys)
    finite = [x for x in xs if math.isfinite(x)]
    if peers and finite:
        # Right of every point, so a peer's marker never hides one of the section's.
        left, right = min(finite), max(finite)
        at = right * 1.25 if ax.get_xscale() != "linear" else right + 0.08 * max(right - left, right * 0.1)
        for i, p in enumerate(peers):
            colour, marker = PEER_STYLE[i % len(PEER_STYLE)]
            e = p["error"][metric]
            ax.axhline(e, c=colour, lw=1, ls="--", alpha=0.8, zorder=1)
            ax.scatter([at], [e], c=colour, marker=marker, s=60, zorder=4,
                       label="%s (browser peer)" % p["label"])
    ax.set_xlabel("cost, ms (what is timed: the section's Cost line%s)" % (
        "" if apis != [API_BROWSER] else " for webgl2"))
    ax.set_ylabel(section["metric_text"])
    ax.set_title(section["title"] + ": error against cost" + (
        " (%s)" % ", ".join(apis) if set(apis) != set(section["by_api"]) else ""))
    ax.grid(True, alpha=0.3)
    ax.legend(fontsize=7, loc="best")
    return _svg(fig)


def curve(c):
    fig, ax = plt.subplots(figsize=(8.0, 4.0))
    values_x, values_y = [], []
    for s in c["series"]:
        pairs = [(x, y) for x, y in zip(s["x"], s["y"])
                 if x is not None and y is not None and math.isfinite(x) and math.isfinite(y)]
        ax.plot([p[0] for p in pairs], [p[1] for p in pairs], lw=1.2, label=s["name"],
                marker="." if len(pairs) < 40 else None)
        values_x += [p[0] for p in pairs]
        values_y += [p[1] for p in pairs]
    if c.get("log_x"):
        _scale(ax, "x", values_x)
    if c.get("log_y"):
        _scale(ax, "y", values_y)
    ax.set_xlabel(c["x_label"])
    ax.set_ylabel(c["y_label"])
    ax.set_title(c["title"])
    ax.grid(True, alpha=0.3)
    if len(c["series"]) > 1:
        ax.legend(fontsize=7, loc="best")
    return _svg(fig)
