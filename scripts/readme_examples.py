#!/usr/bin/env python3
"""The README's examples, run: every command of a README.md code block that begins with
``$ ktc-...`` is run from the build's apps and its output replaces the one shown, cut at 110
characters (the README says so) with the blanks at the ends of lines removed.

    scripts/readme_examples.py [--apps build/apps] [--readme README.md]           # rewrite the README
    scripts/readme_examples.py --check [--apps build/apps] [--readme README.md]   # the ctest readme_examples

--check writes nothing: it prints the difference between the README and a fresh run and exits 1
when there is one. A command's stdout and stderr are shown together, as a terminal shows them (the
warnings and errors of the fault examples are part of the output); each runs in a scratch folder,
so files it writes (--output) go nowhere. What a command prints must not depend on the time or on
the thread count (it does not: ktc's results are bit-for-bit independent of --threads, and no app
prints a time); an example that takes more than about 10 s should be shortened in the README, and
the run says how long each took on stderr.
"""
import argparse
import difflib
import os
import subprocess
import sys
import tempfile
import time

WIDTH = 110      # the README: "columns cut at 110 characters"
PROMPT = "$ "
SLOW = 10.0      # seconds: an example slower than this is reported (shorten it in the README)


def code_blocks(lines):
    """(first, last) line indices of the inside of every fenced code block."""
    blocks, start = [], None
    for i, line in enumerate(lines):
        if line.startswith("```"):
            if start is None:
                start = i + 1
            else:
                blocks.append((start, i))
                start = None
    return blocks


def is_example(lines):
    """A block of ktc commands: its first line is a prompt and a ktc app."""
    return bool(lines) and lines[0].startswith(PROMPT + "ktc-")


def commands(lines):
    """The block as [(command lines, output lines)]: a command is a prompt line and the lines it
    continues with a trailing backslash; its output is everything up to the next prompt."""
    out, i = [], 0
    while i < len(lines):
        cmd = [lines[i]]
        while cmd[-1].endswith("\\") and i + 1 < len(lines):
            i += 1
            cmd.append(lines[i])
        i += 1
        shown = []
        while i < len(lines) and not lines[i].startswith(PROMPT):
            shown.append(lines[i])
            i += 1
        out.append((cmd, shown))
    return out


def trailing_blanks(lines):
    n = 0
    while n < len(lines) and lines[len(lines) - 1 - n] == "":
        n += 1
    return n


def run(cmd, apps, scratch):
    """The command's output as the README shows it (stdout and stderr together, each line cut)."""
    text = "\n".join(cmd)[len(PROMPT):]
    env = dict(os.environ, PATH=apps + os.pathsep + os.environ.get("PATH", ""))
    start = time.monotonic()
    p = subprocess.run(["bash", "-c", text], cwd=scratch, env=env, stdout=subprocess.PIPE, stderr=subprocess.STDOUT,
                       text=True, timeout=600)
    seconds = time.monotonic() - start
    if p.returncode in (126, 127):
        raise SystemExit(f"readme_examples: cannot run {text!r}:\n{p.stdout}")
    note = "  (slow: shorten it)" if seconds > SLOW else ""
    print(f"readme_examples: {seconds:5.1f} s  exit {p.returncode}  {text.splitlines()[0][:80]}{note}", file=sys.stderr)
    return [line[:WIDTH].rstrip() for line in p.stdout.splitlines()]


def refreshed(lines, apps):
    """The README with every example's output replaced by a fresh run's."""
    out, done = [], 0
    with tempfile.TemporaryDirectory(prefix="ktc-readme-") as scratch:
        for first, last in code_blocks(lines):
            block = lines[first:last]
            if not is_example(block):
                continue
            out += lines[done:first]
            for cmd, shown in commands(block):
                out += cmd + run(cmd, apps, scratch) + [""] * trailing_blanks(shown)
            done = last
    return out + lines[done:]


def main():
    here = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--apps", default=os.path.join(here, "build", "apps"), help="the folder of the built apps")
    ap.add_argument("--readme", default=os.path.join(here, "README.md"))
    ap.add_argument("--check", action="store_true", help="print the difference and exit 1 when there is one; write nothing")
    a = ap.parse_args()
    apps = os.path.abspath(a.apps)
    with open(a.readme, encoding="utf-8") as f:
        old = f.read().split("\n")
    new = refreshed(old, apps)
    if new == old:
        print("readme_examples: the README's examples are what the apps print", file=sys.stderr)
        return 0
    if a.check:
        sys.stdout.writelines(difflib.unified_diff([x + "\n" for x in old], [x + "\n" for x in new], "README.md",
                                                   "README.md (a fresh run)"))
        print("readme_examples: the README differs from a fresh run (scripts/readme_examples.py rewrites it)",
              file=sys.stderr)
        return 1
    with open(a.readme, "w", encoding="utf-8") as f:
        f.write("\n".join(new))
    print(f"readme_examples: rewrote {a.readme}", file=sys.stderr)
    return 0


if __name__ == "__main__":
    sys.exit(main())
