#!/usr/bin/python3
"""Unit tests of the report's browser half on the Python side (python3 -m unittest, from this
folder): merging a webgl2 section, its readings (the default against every peer), its checks,
and drawing the peers."""

import copy
import math
import unittest
import xml.etree.ElementTree as ET

import check_report
import plots
import report
import webgl2


def pt(label, ms, mean, fitted, **params):
    return {"label": label, "params": params, "ms": ms,
            "error": {"mean": mean, "p95": 3 * mean, "fitted": fitted, "ssim": 0.2, "temporal": 0.001}}


def native(points):
    return {"title": "Ambient occlusion", "question": "q", "workload": "w", "cost": "c", "metric": "mean",
            "metric_text": "mean |AO - ref|", "rule": {"kind": "relative", "tolerance": 0.1},
            "default": "s4", "default_reason": "", "skipped": "", "curves": [], "checks": [], "notes": [],
            "quick": True, "width": 160, "height": 90, "runs": 1, "frames": 3, "points": points,
            "_seconds": 1.0}


def web(points, peers=None, skipped=""):
    s = native(points)
    s.update(api="webgl2", workload="browser workload", cost="GPU time", notes=["a browser note"],
             skipped=skipped, ao_readback="RGBA32F", browser={"chromium": "x"})
    if peers is not None:
        s.update(peers=peers, peers_skipped="")
    return s


POINTS = [pt("s1", 1.0, 0.040, 0.045, samples=1), pt("s4", 2.0, 0.030, 0.035, samples=4),
          pt("s16", 4.0, 0.029, 0.034, samples=16)]


def peer(label, mean, fitted):
    return {"label": label, "engine": label, "frame_ms": 500.0,
            "error": {"mean": mean, "p95": 0.2, "fitted": fitted, "ssim": 0.3, "temporal": 0.002,
                      "fit_strength": 2.0}}


def section(peers=None, skipped="", failure=""):
    per_api = {"gl": native(copy.deepcopy(POINTS)), "gles": native(copy.deepcopy(POINTS))}
    w = None if failure else web(copy.deepcopy(POINTS), peers, skipped)
    return report.merge("ao", per_api, w, failure)


class MergeTest(unittest.TestCase):
    def test_a_measured_browser_part_is_an_api_with_its_own_knee_and_peers(self):
        s = section([peer("three.js N8AO", 0.037, 0.028)])
        self.assertIn("webgl2", s["by_api"])
        self.assertEqual(s["by_api"]["webgl2"]["knee"], "s4")
        self.assertEqual(s["by_api"]["webgl2"]["cost"], "GPU time")
        self.assertEqual(s["skipped_apis"], {})
        self.assertEqual([p["label"] for p in s["peers"]], ["three.js N8AO"])

    def test_a_skipped_browser_part_keeps_its_reason_and_no_points(self):
        s = section(skipped="Chromium is missing")
        self.assertNotIn("webgl2", s["by_api"])
        self.assertEqual(s["skipped_apis"], {"webgl2": "Chromium is missing"})
        self.assertEqual(s["reading_webgl2"], "")
        problems = []
        webgl2.check(s, problems)
        self.assertEqual(problems, [])

    def test_a_failed_browser_part_says_so(self):
        s = section(failure="exit 1: boom")
        self.assertIn("boom", s["skipped_apis"]["webgl2"])


class ReadingTest(unittest.TestCase):
    def test_the_default_below_every_peer(self):
        s = section([peer("three.js SSAOPass", 0.062, 0.047), peer("Babylon.js SSAO2", 0.054, 0.036)])
        text = s["reading_peers"]
        self.assertIn("below every peer's on both", text)
        self.assertIn("webgl2", text)
        self.assertIn("In the browser (WebGL2, SwiftShader) the knee is s4", s["reading_webgl2"])

    def test_names_the_peers_the_default_does_not_beat(self):
        # N8AO's fitted error (0.028) is below the default's (0.035); its mean is not.
        s = section([peer("three.js N8AO", 0.037, 0.028), peer("PlayCanvas SSAO", 0.056, 0.065)])
        text = s["reading_peers"]
        self.assertIn("not below every peer's: fitted not below three.js N8AO", text)
        self.assertNotIn("mean not below", text)
        self.assertIn("closest fitted three.js N8AO 0.028", text)

    def test_no_peers_no_sentence(self):
        self.assertEqual(section([])["reading_peers"], "")


class CheckTest(unittest.TestCase):
    def problems(self, s):
        out = []
        webgl2.check(s, out)
        check_report.finite_numbers(s.get("peers", []), "peers", out)
        return out

    def test_a_good_section_passes(self):
        self.assertEqual(self.problems(section([peer("three.js N8AO", 0.037, 0.028)])), [])

    def test_neither_measured_nor_skipped_is_a_problem(self):
        s = section(skipped="x")
        s["skipped_apis"] = {}
        self.assertTrue(any("neither measured nor skipped" in p for p in self.problems(s)))

    def test_a_label_the_native_section_lacks_is_a_problem(self):
        s = section([peer("p", 0.04, 0.03)])
        s["by_api"]["webgl2"]["points"][0]["label"] = "s1 browser-only"
        self.assertTrue(any("not a native point's label" in p for p in self.problems(s)))

    def test_peers_need_the_points_keys_and_finite_numbers(self):
        bad = peer("three.js SSAOPass", 0.062, 0.047)
        del bad["error"]["temporal"]
        worse = peer("Babylon.js SSAO2", math.nan, 0.036)
        problems = self.problems(section([bad, worse]))
        self.assertTrue(any("lacks temporal" in p for p in problems), problems)
        self.assertTrue(any("Babylon.js SSAO2 error mean is not a finite number" in p for p in problems), problems)

    def test_peers_missing_without_a_reason_is_a_problem(self):
        self.assertTrue(any("no browser peers" in p for p in self.problems(section([]))))

    def test_other_sections_need_nothing(self):
        s = section(skipped="x")
        s["name"], s["skipped_apis"] = "gbuffer", {}
        self.assertEqual(self.problems(s), [])


class PlotTest(unittest.TestCase):
    def test_the_browser_plot_draws_its_points_and_the_peers(self):
        s = section([peer("three.js N8AO", 0.037, 0.028)])
        svg = plots.error_vs_cost(s, ["webgl2"])
        ET.fromstring(svg)  # well-formed
        self.assertIn("three.js N8AO (browser peer)", svg)
        self.assertIn("webgl2 points", svg)
        self.assertNotIn("gles points", svg)
        native_svg = plots.error_vs_cost(s, ["gl", "gles"])
        self.assertIn("gles points", native_svg)
        self.assertNotIn("webgl2 points", native_svg)


if __name__ == "__main__":
    unittest.main()
