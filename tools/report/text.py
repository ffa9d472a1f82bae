"""Numbers as the page and the readings print them."""

import math


def fmt(v):
    if v is None or (isinstance(v, float) and not math.isfinite(v)):
        return "n/a"
    if isinstance(v, bool) or not isinstance(v, (int, float)):
        return str(v)
    if v == 0:
        return "0"
    if abs(v) >= 100:
        return "%.0f" % v
    return "%.3g" % v
