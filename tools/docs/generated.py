#!/usr/bin/python3
"""The generated parts of docs/: every region between

    <!-- generated: NAME -->              or   <!-- generated: KIND FILE -->
    ...                                        ...
    <!-- end generated: NAME -->               <!-- end generated: KIND FILE -->

in a Markdown file under docs/ (and README.md) is rendered by tables.RENDERERS[NAME] (or
tables.PARAMETRIC[KIND] with FILE) from the benchmark data its function reads (docs/data/*.json written by measure.py, or a committed
bench/web/results file). Nothing between the markers is edited by hand.

    generated.py --root ROOT            rewrite every region from its data
    generated.py --root ROOT --check    fail, naming each region, where a file differs from
                                        what its data renders (the test docs.generated runs)"""

import argparse
import difflib
import os
import re
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import tables  # noqa: E402

REGION = re.compile(r"^(<!-- generated: ([a-z0-9-]+(?: [A-Za-z0-9_./-]+)?) -->\n)(.*?)(<!-- end generated: \2 -->)", re.S | re.M)


def documents(root):
    paths = [os.path.join(root, "README.md")]
    docs = os.path.join(root, "docs")
    for name in sorted(os.listdir(docs)):
        if name.endswith(".md"):
            paths.append(os.path.join(docs, name))
    return paths


def render_file(root, text, path, problems):
    """The file's text with each region rendered; unknown names and unreadable data go to
    problems (the region is then left as it was)."""
    def one(m):
        name = m.group(2)
        kind, _, argument = name.partition(" ")
        render = tables.RENDERERS.get(name)
        if render is None and argument and kind in tables.PARAMETRIC:
            render = lambda data: tables.PARAMETRIC[kind](data, argument)  # noqa: E731
        if render is None:
            problems.append(f"{os.path.relpath(path, root)}: region '{name}' has no renderer in tools/docs/tables.py")
            return m.group(0)
        try:
            body = render(tables.Data(root)).rstrip("\n") + "\n"
        except tables.DataError as e:
            problems.append(f"{os.path.relpath(path, root)}: region '{name}': {e}")
            return m.group(0)
        return m.group(1) + body + m.group(4)
    return REGION.sub(one, text)


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--root", required=True)
    ap.add_argument("--check", action="store_true")
    args = ap.parse_args()
    root = os.path.abspath(args.root)
    problems, stale, regions = [], [], 0
    for path in documents(root):
        with open(path, encoding="utf-8") as f:
            text = f.read()
        found = REGION.findall(text)
        if not found:
            continue
        regions += len(found)
        opened = len(re.findall(r"^<!-- generated: ", text, re.M))
        if opened != len(found):
            problems.append(f"{os.path.relpath(path, root)}: {opened - len(found)} region(s) without a matching end marker")
        new = render_file(root, text, path, problems)
        if new == text:
            continue
        if args.check:
            diff = difflib.unified_diff(text.splitlines(), new.splitlines(), os.path.relpath(path, root),
                                        "rendered from its data", lineterm="", n=0)
            stale.append("\n".join(list(diff)[:40]))
        else:
            with open(path + ".tmp", "w", encoding="utf-8") as f:
                f.write(new)
            os.replace(path + ".tmp", path)
            print(f"generated: rewrote {os.path.relpath(path, root)}", file=sys.stderr)
    for p in problems:
        print(f"generated: {p}", file=sys.stderr)
    for s in stale:
        print(f"generated: differs from its data (run ./teardrop docs-tables):\n{s}", file=sys.stderr)
    if not problems and not stale:
        print(f"generated: {regions} regions match their data", file=sys.stderr)
    return 1 if problems or stale else 0


if __name__ == "__main__":
    sys.exit(main())
