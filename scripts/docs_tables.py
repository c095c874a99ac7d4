#!/usr/bin/python3
"""The docs' plugin tables are `lithe plugins --markdown`: check them, or write them.

  scripts/docs_tables.py --lithe build/release/bin/lithe          # check (the ctest docs:plugin_tables)
  scripts/docs_tables.py --lithe build/release/bin/lithe --fix    # rewrite docs/*.md

`lithe plugins --markdown` prints, for every plugin it loads, blocks between markers
(`<!-- lithe plugins: learner ppo parameters -->` ... `<!-- end -->`): its version, its parameter
table, a learner's init_from options. Each such block in docs/*.md must equal lithe's, and each
block lithe prints must be in some page, so a new plugin or parameter fails the check until the
docs show it. Blocks of plugins this build did not load (simbody without Simbody) are left alone.
"""
import argparse
import pathlib
import re
import subprocess
import sys

BLOCK = re.compile(r"<!-- lithe plugins: (?P<key>[^>]*?) -->(?P<body>.*?)<!-- end -->", re.S)


def blocks(text):
    return {m.group("key"): m.group("body").strip() for m in BLOCK.finditer(text)}


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawTextHelpFormatter)
    ap.add_argument("--lithe", required=True, help="the lithe binary")
    ap.add_argument("--docs", default=str(pathlib.Path(__file__).resolve().parent.parent / "docs"))
    ap.add_argument("--fix", action="store_true", help="rewrite the blocks in docs/*.md")
    args = ap.parse_args()
    out = subprocess.run([args.lithe, "plugins", "--markdown"], check=True, capture_output=True,
                         text=True).stdout
    wanted = blocks(out)
    if not wanted:
        sys.exit("docs_tables: `lithe plugins --markdown` printed no blocks")
    found, problems = set(), []
    for page in sorted(pathlib.Path(args.docs).glob("*.md")):
        text = page.read_text()

        def replace(m, page=page):
            key, body = m.group("key"), m.group("body")
            if key not in wanted:
                return m.group(0)  # a plugin this build does not have
            found.add(key)
            if body.strip() == wanted[key]:
                return m.group(0)
            problems.append(f"{page.name}: '{key}' differs from `lithe plugins --markdown`")
            inline = "\n" not in body.strip() and "\n" not in wanted[key]
            sep = "" if inline else "\n"
            return f"<!-- lithe plugins: {key} -->{sep}{wanted[key]}{sep}<!-- end -->"

        new = BLOCK.sub(replace, text)
        if args.fix and new != text:
            page.write_text(new)
    for key in sorted(set(wanted) - found):
        problems.append(f"no page shows '{key}' (add `<!-- lithe plugins: {key} --><!-- end -->`)")
    if problems and not args.fix:
        print("\n".join(problems), file=sys.stderr)
        print("docs_tables: run scripts/docs_tables.py --lithe build/release/bin/lithe --fix",
              file=sys.stderr)
        sys.exit(1)
    if args.fix:
        print("\n".join(problems) or "docs_tables: the docs already agree")


if __name__ == "__main__":
    main()
