#!/usr/bin/python3
"""Unit tests of the Pareto front and the knee rules (python3 -m unittest, from this folder)."""

import math
import unittest

import knee


def pt(label, ms, err):
    return {"label": label, "ms": ms, "error": {"e": err}}


class KneeTest(unittest.TestCase):
    def test_front_drops_dominated_points(self):
        pts = [pt("a", 1, 0.5), pt("b", 2, 0.6), pt("c", 3, 0.1), pt("d", 4, 0.1)]
        self.assertEqual([p["label"] for p in knee.pareto_front(pts, "e")], ["a", "c"])

    def test_relative_rule_takes_the_cheapest_within_tolerance(self):
        pts = [pt("s1", 1, 0.30), pt("s4", 2, 0.105), pt("s16", 4, 0.101), pt("s64", 16, 0.100)]
        self.assertEqual(knee.knee(pts, "e", {"kind": "relative", "tolerance": 0.1}), "s4")
        self.assertEqual(knee.knee(pts, "e", {"kind": "relative", "tolerance": 0.0}), "s64")

    def test_absolute_rule(self):
        pts = [pt("fast", 1, 0.25), pt("exact", 2, 0.0)]
        self.assertEqual(knee.knee(pts, "e", {"kind": "absolute", "bound": 0.5}), "fast")
        self.assertEqual(knee.knee(pts, "e", {"kind": "absolute", "bound": 0.1}), "exact")

    def test_floor_makes_an_exact_best_point_usable(self):
        pts = [pt("cheap", 1, 1e-4), pt("exact", 5, 0.0)]
        rule = {"kind": "relative", "tolerance": 0.1, "floor": 1e-3}
        self.assertEqual(knee.knee(pts, "e", rule), "cheap")

    def test_limits_leave_out_points_over_another_bound(self):
        pts = [{"label": "s2", "ms": 1, "error": {"e": 0.10, "t": 0.005}},
               {"label": "s4", "ms": 2, "error": {"e": 0.10, "t": 0.001}},
               {"label": "s16", "ms": 4, "error": {"e": 0.09, "t": 0.001}}]
        rule = {"kind": "relative", "tolerance": 0.2}
        self.assertEqual(knee.knee(pts, "e", rule), "s2")
        self.assertEqual(knee.knee(pts, "e", dict(rule, limits={"t": 0.002})), "s4")

    def test_a_cost_tie_goes_to_the_more_accurate_point(self):
        pts = [pt("noisy-cheap", 10.0, 0.105), pt("accurate", 10.3, 0.100), pt("slow", 20, 0.099)]
        rule = {"kind": "relative", "tolerance": 0.1}
        self.assertEqual(knee.knee(pts, "e", rule), "accurate")
        self.assertEqual(knee.knee(pts, "e", dict(rule, tie=0.0)), "noisy-cheap")

    def test_the_default_stands_among_equals(self):
        pts = [pt("s4 bias 0.005", 36.6, 0.0298), pt("s4", 35.6, 0.0299), pt("s16", 55, 0.0304)]
        rule = {"kind": "relative", "tolerance": 0.1}
        self.assertEqual(knee.knee(pts, "e", rule), "s4 bias 0.005")
        self.assertEqual(knee.knee(pts, "e", rule, default="s4"), "s4")
        self.assertEqual(knee.knee(pts, "e", rule, default="s16"), "s4 bias 0.005")

    def test_non_finite_points_are_left_out(self):
        pts = [pt("nan", 0.5, math.nan), {"label": "null", "ms": 0.1, "error": {"e": None}},
               pt("ok", 1, 0.2)]
        self.assertEqual(knee.knee(pts, "e", {"kind": "relative", "tolerance": 0.1}), "ok")


if __name__ == "__main__":
    unittest.main()
