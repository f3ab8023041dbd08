#!/usr/bin/env python3
"""Time of `mpctuner check` against the size of the document, up to 10 MB, for three kinds of
large document built from the PVTOL example: padded with comments (valid), with many `let`
helpers (valid), and with one huge sum in the stage cost (refused at the expression size limit).
Prints a Markdown table. Usage: bench/check_scaling.py [path/to/mpctuner]"""
import os
import re
import subprocess
import sys
import tempfile
import time

here = os.path.dirname(os.path.abspath(__file__))
exe = sys.argv[1] if len(sys.argv) > 1 else os.path.join(here, "..", "build", "app", "mpctuner")
pvtol = open(os.path.join(here, "..", "resources", "examples", "pvtol.toml")).read()


def comments(size):
    line = "# " + "c" * 97 + "\n"
    return pvtol + line * max(0, (size - len(pvtol)) // len(line))


def helpers(size):
    lets, n, total = [], 0, len(pvtol)
    while total < size:
        h = 'h%d = "y + %d*z - sin(theta)"\n' % (n, n)
        lets.append(h)
        total += len(h)
        n += 1
    return pvtol.replace("[let]\n", "[let]\n" + "".join(lets), 1)


def long_sum(size):
    terms = max(1, (size - len(pvtol)) // 2)
    return re.sub(r"(?m)^stage = .*$", 'stage = "' + "y" + "+y" * terms + '"', pvtol)


def main():
    sizes = [100_000, 1_000_000, 2_000_000, 5_000_000, 10_000_000]
    kinds = [("comments (valid)", comments), ("let helpers (valid)", helpers), ("one sum (refused)", long_sum)]
    print("| document | " + " | ".join("%g MB" % (s / 1e6) for s in sizes) + " |")
    print("|---|" + "---:|" * len(sizes))
    env = dict(os.environ, MPCT_NATIVE="0")  # the reader and the compiler, not the C compiler's cache
    with tempfile.TemporaryDirectory() as d:
        for name, make in kinds:
            cells = []
            for s in sizes:
                path = os.path.join(d, "doc.toml")
                with open(path, "w") as f:
                    f.write(make(s))
                t0 = time.monotonic()
                r = subprocess.run([exe, "check", path], capture_output=True, text=True, env=env)
                cells.append("%.2f s%s" % (time.monotonic() - t0, "" if r.returncode == 0 else " (refused)"))
            print("| %s | %s |" % (name, " | ".join(cells)))


if __name__ == "__main__":
    main()
