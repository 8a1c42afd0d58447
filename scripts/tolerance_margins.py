#!/usr/bin/env python3
"""Which checks of the test suite pass close to their tolerance.

Reads the output of a Catch2 binary run with `-s` (every assertion, passed or not, with its
expansion) and lists each comparison whose measured side is within FRACTION (default 5 %) of
its bound: `a < b`, `a <= b`, `a > b`, `a >= b` with numbers on both sides, and
`a == Approx( b )` whose epsilon or margin is read from the source line. The developers' rule:
a test whose result sits within 5 % of its tolerance says so in its comment; this lists the
candidates, the comments are written by hand.

  build/tests/csph_case_tests "~[long]" -s > cases.txt; python3 scripts/tolerance_margins.py cases.txt
"""
import re
import sys

FRACTION = float(sys.argv[2]) if len(sys.argv) > 2 else 0.05
NUM = r"[-+]?(?:\d+\.?\d*|\.\d+)(?:[eE][-+]?\d+)?f?"
cmp_re = re.compile(rf"^\s*({NUM})\s*(<=|>=|<|>)\s*({NUM})\s*$")
approx_re = re.compile(rf"^\s*({NUM})\s*==\s*Approx\(\s*({NUM})\s*\)\s*$")
loc_re = re.compile(r"^(/\S+?):(\d+): (PASSED|FAILED)")


def num(s):
    return float(s.rstrip("f"))


def source_line(path, line):
    try:
        with open(path, encoding="utf-8") as f:
            return f.readlines()[line - 1]
    except OSError:
        return ""


def main(path):
    lines = open(path, encoding="utf-8", errors="replace").read().splitlines()
    seen = {}
    loc = None
    for k, text in enumerate(lines):
        m = loc_re.match(text)
        if m:
            loc = (m.group(1), int(m.group(2)), m.group(3))
            continue
        if loc is None or text.strip() != "with expansion:" or k + 1 >= len(lines):
            continue
        exp = lines[k + 1]
        margin = None
        c = cmp_re.match(exp)
        if c:
            a, op, b = num(c.group(1)), c.group(2), num(c.group(3))
            if b != 0.0:
                margin = (b - a) / abs(b) if op in ("<", "<=") else (a - b) / abs(b)
        else:
            ap = approx_re.match(exp)
            if ap:
                a, b = num(ap.group(1)), num(ap.group(2))
                src = source_line(loc[0], loc[1])
                eps = re.search(rf"\.epsilon\(\s*({NUM})\s*\)", src)
                mar = re.search(rf"\.margin\(\s*({NUM})\s*\)", src)
                tol = (num(eps.group(1)) * abs(b) if eps else 0.0) + (num(mar.group(1)) if mar else 0.0)
                if tol > 0.0:
                    margin = (tol - abs(a - b)) / tol
        if margin is None:
            continue
        key = (loc[0], loc[1])
        seen[key] = min(margin, seen.get(key, margin))
    close = sorted((m, f, l) for (f, l), m in seen.items() if m < FRACTION)
    for m, f, l in close:
        print(f"{f}:{l}: {100 * m:.1f} % of its tolerance left")
    print(f"{len(close)} of {len(seen)} numeric checks within {100 * FRACTION:.0f} % of their bound",
          file=sys.stderr)


if __name__ == "__main__":
    main(sys.argv[1])
