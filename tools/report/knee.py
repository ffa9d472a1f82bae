"""The Pareto front of a section's points and its knee under the section's stated rule.

A point is (ms, error): cost and the section's primary error. The front holds every point
that no other point beats on both (cheaper or equal and no less accurate, one strictly).
The knee is the cheapest front point whose error is acceptable under the rule:

  {"kind": "relative", "tolerance": 0.1}   error <= best * (1 + tolerance) + floor
  {"kind": "absolute", "bound": 0.002}     error <= bound

`floor` (optional, default 0) keeps a relative rule meaningful where the best error is 0 or
below what the metric resolves (an exact reference point). `limits` (optional) bounds other
metrics a knee must also keep: {"temporal": 0.002} leaves out points that flicker more.

Costs within `tie` (default 5 %) of the cheapest acceptable point are a tie, which the more
accurate point wins: timing noise must not pick between settings that cost the same. Among
those, errors within `tie` of the most accurate one are equivalent too, and the shipped
default, when it is one of them, stays the knee: a default is not moved for noise.
"""

import math

DEFAULT_TIE = 0.05


def value(point, metric):
    """The point's error under `metric` as a float; NaN where missing or null (non-finite)."""
    v = point["error"].get(metric)
    return float(v) if isinstance(v, (int, float)) else math.nan


def usable(point, metric):
    return isinstance(point.get("ms"), (int, float)) and math.isfinite(point["ms"]) and \
        math.isfinite(value(point, metric))


def pareto_front(points, metric):
    """Points on the front, cheapest first. Points without a finite error or cost are left out."""
    usable_points = [p for p in points if usable(p, metric)]
    usable_points.sort(key=lambda p: (p["ms"], p["error"][metric]))
    front, best = [], math.inf
    for p in usable_points:
        e = p["error"][metric]
        if e < best:
            front.append(p)
            best = e
    return front


def acceptable_error(points, metric, rule):
    errors = [p["error"][metric] for p in points if usable(p, metric)]
    if not errors:
        return math.nan
    if rule["kind"] == "absolute":
        return rule["bound"]
    if rule["kind"] == "relative":
        return min(errors) * (1.0 + rule["tolerance"]) + rule.get("floor", 0.0)
    raise ValueError("unknown knee rule kind: %r" % rule["kind"])


def within_limits(point, rule):
    return all(value(point, m) <= bound for m, bound in rule.get("limits", {}).items())


def knee(points, metric, rule, default=None):
    """The label of the knee point, or None when no point qualifies. With `limits`, the front
    and the best error are taken over the points within them."""
    allowed = [p for p in points if within_limits(p, rule)]
    limit = acceptable_error(allowed, metric, rule)
    acceptable = [p for p in pareto_front(allowed, metric) if p["error"][metric] <= limit]
    if not acceptable:
        return None
    cheapest = acceptable[0]["ms"]
    tie = rule.get("tie", DEFAULT_TIE)
    # The tie is judged among all allowed points, not only the front: a default a hair slower
    # or a hair less accurate than a front point is still its equal.
    tied = [p for p in allowed if usable(p, metric) and p["error"][metric] <= limit and
            p["ms"] <= cheapest * (1.0 + tie)]
    best = min(tied, key=lambda p: (p["error"][metric], p["ms"]))
    for p in tied:
        if p["label"] == default and p["error"][metric] <= best["error"][metric] * (1.0 + tie):
            return default
    return best["label"]


def describe_rule(metric, rule):
    if rule["kind"] == "absolute":
        text = "the cheapest point whose %s error is at most %g" % (metric, rule["bound"])
    else:
        text = "the cheapest point whose %s error is within %g %% of the best point's" % (
            metric, 100.0 * rule["tolerance"])
    if rule.get("floor"):
        text += " (plus %g, below which the metric does not resolve)" % rule["floor"]
    for m, bound in rule.get("limits", {}).items():
        text += ", among the points whose %s error is at most %g" % (m, bound)
    text += ("; costs within %g %% of it count as a tie, won by the more accurate point, and the "
             "default stands among points that tie on cost and on error") % (
        100.0 * rule.get("tie", DEFAULT_TIE))
    return text
