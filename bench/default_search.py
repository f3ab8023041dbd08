#!/usr/bin/env python3
"""The admissible and the front alpha searches side by side on problems of different kinds: how
many settings each certifies, how many of them are distinct, and how long it takes.

Usage: default_search.py MPCTUNER [--jobs 2]
Runs the paper-scale study (100 candidates, 30 x 10 scenarios) of each problem with each search,
the rest of the defaults (fast solver, long run, this machine's cached profile), and prints a
Markdown table.
"""
import argparse
import json
import os
import subprocess
import sys
import tempfile
import time

HERE = os.path.dirname(os.path.abspath(__file__))
EXAMPLES = os.path.join(HERE, "..", "resources", "examples")

# (label, document, extra options): fast and slow dynamics, real time binding or not, an
# unstable open loop, a cheapest setting that fails numerically.
PROBLEMS = [
    ("PVTOL (paper), dev_acc 1", "pvtol.toml", []),
    ("PVTOL, a target 100 times slower (dev_acc 0.01: real time binds)", "pvtol.toml", ["--dev-acc", "0.01"]),
    ("cart-pole (unstable open loop)", "cartpole.toml", []),
    ("CSTR (slow, at rest away from its targets)", "cstr.toml", []),
    ("stiff scalar (alpha = 0 fails numerically)", None, []),
]

STIFF = """name = "stiff"
tau = 0.005
[variables]
x = ["x"]
u = ["u"]
[controls]
min = [-1]
max = [1]
[ode]
x = "-100*x^3 + u"
[cost]
stage = "x^2 + 0.1*u^2"
terminal = "x^2"
[scenario.x0]
x = "uniform(0.5, 1)"
"""


def distinct(cands):
    keys = set()
    for c in cands:
        p = c["pi"]
        keys.add((p["kappa"], c["n_steps"], p["N_pred"], p["n_ctr"], p["max_iter"], p["rho_f"], p["rho_cstr"]))
    return len(keys)


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("mpctuner")
    ap.add_argument("--jobs", default="2")
    a = ap.parse_args()
    print("| problem | search | admissible | distinct | wall |")
    print("|---|---|---:|---:|---:|")
    with tempfile.TemporaryDirectory() as tmp:
        stiff = os.path.join(tmp, "stiff.toml")
        with open(stiff, "w") as f:
            f.write(STIFF)
        for label, doc, extra in PROBLEMS:
            path = os.path.join(EXAMPLES, doc) if doc else stiff
            for search in ("admissible", "front"):
                out = os.path.join(tmp, "r.json")
                t0 = time.time()
                r = subprocess.run([a.mpctuner, "study", path, "--jobs", a.jobs, "--alpha-search", search,
                                    "--json", out] + extra, capture_output=True, text=True)
                wall = time.time() - t0
                if r.returncode != 0:
                    sys.exit(r.stderr)
                j = json.load(open(out))
                adm = [c for c in j["candidates"] if c["status"] == "admissible"]
                print(f"| {label} | {search} | {len(adm)} of {len(j['candidates'])} | {distinct(adm)} | {wall:.1f} s |",
                      flush=True)


if __name__ == "__main__":
    main()
