#!/usr/bin/env python3
"""Time of `mpctuner check` against the size of the document, up to 10 MB, for three kinds of
large document built from the PVTOL example: padded with comments (valid), with many `let`
helpers (valid), and with one huge sum in the stage cost (refused at the expression size limit).
Then the compiled model's own size: chains of helpers, each the sine of the one before (their
derivatives share every factor), and a discretised heat equation of n states (a sparse model:
three non-zeros per row), with time and peak memory. Prints Markdown tables.
Usage: bench/check_scaling.py [path/to/mpctuner]"""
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


def sine_chain(n):
    lets = "".join('h%d = "sin(h%d)"\n' % (i, i - 1) for i in range(1, n))
    return pvtol.replace("[let]\n", '[let]\nh0 = "sin(theta)"\n' + lets, 1).replace(
        'stage = "tracking', 'stage = "h%d + tracking' % (n - 1), 1)


def heat(n):
    x = ", ".join('"x%d"' % i for i in range(n))
    ode = []
    for i in range(n):
        left = "x%d" % (i - 1) if i > 0 else "u"
        right = "x%d" % (i + 1) if i < n - 1 else "0"
        ode.append('x%d = "%s - 2*x%d + %s"' % (i, left, i, right))
    x0 = "\n".join('x%d = "uniform(-1, 1)"' % i for i in range(n))
    stage = " + ".join("x%d^2" % i for i in range(n))
    return ('name = "heat"\ntau = 0.1\n[variables]\nx = [%s]\nu = ["u"]\n[controls]\nmin = [-1]\nmax = [1]\n'
            '[ode]\n%s\n[cost]\nstage = "%s + u^2"\nterminal = "%s"\n[scenario.x0]\n%s\n'
            % (x, "\n".join(ode), stage, stage, x0))


def timed(path, env):
    """Wall time, exit status and peak resident memory (MB, by GNU time when it is installed:
    the Debian package `time`) of `mpctuner check path`."""
    gnu_time = "/usr/bin/time"
    with tempfile.NamedTemporaryFile("r") as peak:
        cmd = [exe, "check", path]
        if os.path.exists(gnu_time):
            cmd = [gnu_time, "-f", "%M", "-o", peak.name] + cmd
        t0 = time.monotonic()
        code = subprocess.run(cmd, stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL, env=env).returncode
        wall = time.monotonic() - t0
        text = peak.read().strip().splitlines()
        mb = float(text[-1]) / 1024.0 if text and text[-1].isdigit() else float("nan")
    return wall, code, mb


def model_sizes(d, env):
    print()
    print("| model | size | check | peak memory |")
    print("|---|---:|---:|---:|")
    for name, make, sizes in [("helpers h_i = sin(h_{i-1})", sine_chain, [200, 1000, 10_000, 100_000]),
                              ("heat equation, states", heat, [100, 400, 1000, 3000])]:
        for n in sizes:
            path = os.path.join(d, "model.toml")
            with open(path, "w") as f:
                f.write(make(n))
            wall, code, mb = timed(path, env)
            print("| %s | %d | %.2f s%s | %.0f MB |" % (name, n, wall, "" if code == 0 else " (refused)", mb))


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
        model_sizes(d, env)


if __name__ == "__main__":
    main()
