"""generated.py's check fails where a region differs from its data, names what is wrong, and
rewrites regions without touching the hand-written text around them."""

import io
import json
import os
import sys
import tempfile
import unittest
from contextlib import redirect_stderr
from unittest import mock

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import generated  # noqa: E402
import tables  # noqa: E402


def speed(data):
    return f"| case | ms |\n|---|---|\n| a | {data.load('docs/data/speed.json')['ms']:.1f} |"


class GeneratedRegions(unittest.TestCase):
    def setUp(self):
        self.tmp = tempfile.TemporaryDirectory()
        self.root = self.tmp.name
        os.makedirs(os.path.join(self.root, "docs", "data"))
        with open(os.path.join(self.root, "README.md"), "w") as f:
            f.write("# readme\n")
        self.write_data(12.34)
        self.patch = mock.patch.dict(tables.RENDERERS, {"speed": speed}, clear=True)
        self.patch.start()

    def tearDown(self):
        self.patch.stop()
        self.tmp.cleanup()

    def write_data(self, ms):
        with open(os.path.join(self.root, "docs", "data", "speed.json"), "w") as f:
            json.dump({"ms": ms}, f)

    def doc(self, text=None):
        path = os.path.join(self.root, "docs", "page.md")
        if text is not None:
            with open(path, "w") as f:
                f.write(text)
        with open(path) as f:
            return f.read()

    def run_tool(self, *extra):
        err = io.StringIO()
        with redirect_stderr(err), mock.patch.object(sys, "argv", ["generated.py", "--root", self.root, *extra]):
            code = generated.main()
        return code, err.getvalue()

    def test_rewrite_fills_the_region_and_keeps_the_text_around_it(self):
        self.doc("before\n<!-- generated: speed -->\nstale\n<!-- end generated: speed -->\nafter\n")
        self.assertEqual(self.run_tool()[0], 0)
        text = self.doc()
        self.assertIn("| a | 12.3 |", text)
        self.assertNotIn("stale", text)
        self.assertTrue(text.startswith("before\n") and text.endswith("after\n"))
        self.assertEqual(self.run_tool("--check")[0], 0)

    def test_a_figure_edited_by_hand_fails_the_check(self):
        self.doc("<!-- generated: speed -->\n<!-- end generated: speed -->\n")
        self.run_tool()
        self.doc(self.doc().replace("12.3", "9.9"))
        code, err = self.run_tool("--check")
        self.assertEqual(code, 1)
        self.assertIn("docs/page.md", err)
        self.assertIn("-| a | 9.9 |", err)

    def test_new_data_makes_the_committed_page_stale(self):
        self.doc("<!-- generated: speed -->\n<!-- end generated: speed -->\n")
        self.run_tool()
        self.write_data(20.0)
        self.assertEqual(self.run_tool("--check")[0], 1)

    def test_unknown_names_missing_data_and_unclosed_regions_are_named(self):
        self.doc("<!-- generated: nosuch -->\nx\n<!-- end generated: nosuch -->\n")
        code, err = self.run_tool("--check")
        self.assertEqual(code, 1)
        self.assertIn("'nosuch' has no renderer", err)
        os.remove(os.path.join(self.root, "docs", "data", "speed.json"))
        self.doc("<!-- generated: speed -->\n<!-- end generated: speed -->\n")
        code, err = self.run_tool("--check")
        self.assertEqual(code, 1)
        self.assertIn("docs/data/speed.json: cannot read it", err)
        self.write_data(1.0)
        self.doc("<!-- generated: speed -->\n<!-- end generated: speed -->\n<!-- generated: speed -->\n")
        code, err = self.run_tool("--check")
        self.assertEqual(code, 1)
        self.assertIn("without a matching end marker", err)


class EveryRendererHasItsData(unittest.TestCase):
    def test_the_repositorys_regions_render(self):
        root = os.path.abspath(os.path.join(os.path.dirname(__file__), "..", ".."))
        data = tables.Data(root)
        for name, render in tables.RENDERERS.items():
            with self.subTest(name):
                text = render(data)
                self.assertTrue(text.strip())
                self.assertNotIn("nan", text.lower().replace("nanosecond", ""))


if __name__ == "__main__":
    unittest.main()
