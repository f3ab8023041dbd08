#!/usr/bin/env python3
"""Whether the settings a study certified work as a real-time target runs them.

For every distinct admissible setting of a project's study, exports the controller as C
(`mpctuner export --format controller`), builds it with tests/app/deployed/independent_loop.c (a
plant integrated apart from the tool, the state measured at each updating instant, optionally
with Gaussian noise, and the control a step returns applied one updating period later, as a
real-time target applies it), and runs it on SCENARIOS scenarios this script draws itself from the
document's [scenario] distributions with Python's generator (none of them a study's), with the
document's measurement noise (as Gaussian noise of the same standard deviation), disturbance steps
and set-point steps drawn here too. For each loop it reports the distance to the settle band over
the last second, in band widths (max over the banded states of |x - set-point| / tolerance, the
set-points of the last q; below 1: inside the band).

Usage: deployed_loop.py MPCTUNER PROJECT.mpcproj [--study ID] [--scenarios 20] [--duration S]
       [--noise REL] [--seed 7]
--duration: how long each loop runs (default: the last step the document can draw + 2 T_max).
--noise REL adds measurement noise of REL times each state's x0 spread (the document's x0
distribution: its width, or 4 standard deviations) as a standard deviation, beyond the document's.
--noise-from DOC.toml takes the [scenario.noise] of another document (a study certified without
noise, run with it).
Prints one line per setting and a summary line: settings settling on every scenario.
"""
import argparse
import json
import math
import os
import random
import sqlite3
import subprocess
import sys
import tempfile
import tomllib

HERE = os.path.dirname(os.path.abspath(__file__))
LOOP = os.path.join(HERE, "..", "tests", "app", "deployed", "independent_loop.c")
ENV = {"__builtins__": {}, "pi": math.pi, "sqrt": math.sqrt, "sin": math.sin, "cos": math.cos, "exp": math.exp}


def value(text, names=None):
    return float(eval(str(text).replace("^", "**"), ENV, names or {}))


def draw(spec, rng):
    """One value of a [scenario] entry: uniform, normal, relative_normal, constant or a number."""
    s = str(spec).strip()
    for kind in ("relative_normal", "uniform", "normal", "constant"):
        if s.startswith(kind + "("):
            args = [value(a) for a in s[len(kind) + 1:-1].split(",")]
            if kind == "uniform":
                return rng.uniform(args[0], args[1])
            if kind == "normal":
                return rng.gauss(args[0], args[1])
            if kind == "relative_normal":
                return args[0] * (1 + args[1] * rng.gauss(0, 1))
            return args[0]
    return value(s)


def std_of(spec):
    """The standard deviation of a noise distribution."""
    s = str(spec).strip()
    if s.startswith("normal("):
        return value(s[7:-1].split(",")[1])
    if s.startswith("uniform("):
        a, b = (value(v) for v in s[8:-1].split(","))
        return (b - a) / math.sqrt(12)
    return 0.0


def highest(spec):
    s = str(spec).strip()
    if s.startswith("uniform("):
        return value(s[8:-1].split(",")[1])
    if s.startswith("constant("):
        return value(s[9:-1])
    return value(s)


def spread(spec):
    s = str(spec).strip()
    if s.startswith("uniform("):
        a, b = (value(v) for v in s[8:-1].split(","))
        return b - a
    if s.startswith("normal("):
        return 4 * value(s[7:-1].split(",")[1])
    if s.startswith("relative_normal("):
        n, r = (value(v) for v in s[16:-1].split(","))
        return 4 * abs(n * r)
    return 0.0


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("mpctuner")
    ap.add_argument("project")
    ap.add_argument("--study", type=int)
    ap.add_argument("--scenarios", type=int, default=20)
    ap.add_argument("--duration", type=float)
    ap.add_argument("--noise", type=float, default=0.0)
    ap.add_argument("--seed", type=int, default=7)
    ap.add_argument("--noise-from")
    a = ap.parse_args()
    db = sqlite3.connect(f"file:{a.project}?mode=ro", uri=True)
    study = a.study or db.execute("SELECT max(id) FROM studies").fetchone()[0]
    options = json.loads(db.execute("SELECT options FROM studies WHERE id = ?", (study,)).fetchone()[0])
    text = db.execute("SELECT p.text FROM problems p JOIN studies s ON s.problem_id = p.id WHERE s.id = ?",
                      (study,)).fetchone()[0]
    cands = [json.loads(r[0]) for r in db.execute("SELECT data FROM candidates WHERE study_id = ?", (study,))]
    doc = tomllib.loads(text)
    v = doc["variables"]
    xs, ps, qs = v["x"], v.get("p", []), v.get("q", [])
    sc = doc["scenario"]
    tol = doc.get("settle", {}).get("tolerance", {})
    if not tol:
        sys.exit("the document declares no settle band: this script measures distances to it")
    t_max = float(doc.get("settle", {}).get("T_max", 500 * float(doc["tau"])))
    ds = v.get("d", [])
    dist, steps = sc.get("d", {}), sc.get("q_steps", {})
    last = max([highest(dist[n]["at"]) for n in ds if dist[n]["signal"] == "step"] +
               [int(steps.get("count", 1)) * highest(steps["at"]) if steps else 0.0])
    duration = a.duration or last + 2 * t_max
    rng = random.Random(a.seed)
    scenarios = []
    for _ in range(a.scenarios):
        x0 = [draw(sc["x0"][n], rng) for n in xs]
        p = [draw(sc["p"][n], rng) for n in ps]
        q = [draw(sc["q"][n], rng) for n in qs]
        events, q_last = [], list(q)
        for j, n in enumerate(ds):
            s = dist[n]
            nominal = float(s.get("nominal", 0.0))
            events.append((0.0, 0, j, nominal if s["signal"] == "step" else draw(s["value"], rng)))
            if s["signal"] == "step":
                events.append((draw(s["at"], rng), 0, j, nominal + draw(s["size"], rng)))
            elif s["signal"] == "piecewise":
                period, t = draw(s["period"], rng), 0.0
                while t < duration:
                    events.append((t, 0, j, draw(s["value"], rng)))
                    t += period
        t = 0.0
        for _ in range(int(steps.get("count", 1)) if steps else 0):
            t += draw(steps["at"], rng)
            for i, n in enumerate(qs):
                if n in steps:
                    q_last[i] = draw(steps[n], rng)
                    events.append((t, 1, i, q_last[i]))
        scenarios.append((x0, p, q, events, q_last))
    declared = tomllib.load(open(a.noise_from, "rb"))["scenario"] if a.noise_from else sc
    noise = [a.noise * spread(sc["x0"][n]) + std_of(declared.get("noise", {}).get(n, "0")) for n in xs]
    admissible = [c for c in cands if c["status"] == "admissible"]
    admissible.sort(key=lambda c: (c["cumulated_cost"] / max(1, c["scenarios_passed"]), c["index"]))
    seen, distinct = set(), []
    for c in admissible:
        key = json.dumps(c["pi"], sort_keys=True)
        if key not in seen:
            seen.add(key)
            distinct.append(c)
    print(f"study {study} (delay {options['evaluation'].get('delay', 'none')}): {len(distinct)} distinct certified "
          f"settings, each exported and run {duration:g} s on {a.scenarios} fresh scenarios, the control applied one "
          f"updating period late{', noise ' + str(a.noise) + ' of the x0 spread' if a.noise else ''}"
          f"{', the document noise, disturbances and set-point steps' if sc.get('noise') or ds or steps else ''}"
          f"{', the noise of ' + a.noise_from if a.noise_from else ''}; "
          f"distance to the "
          f"band over the last second, in band widths")
    settled_all = 0
    with tempfile.TemporaryDirectory() as work:
        path = os.path.join(work, "scenarios.csv")
        with open(path, "w") as f:
            for x0, p, q, events, _ in scenarios:
                f.write(",".join(repr(float(t)) for t in x0 + p + q) +
                        "".join(f";{t!r},{k},{i},{val!r}" for t, k, i, val in events) + "\n")
        for c in distinct:
            d = os.path.join(work, f"c{c['index']}")
            r = subprocess.run([a.mpctuner, "export", a.project, "--study", str(study), "--candidate", str(c["index"]),
                                "--format", "controller", "--out", d], capture_output=True, text=True)
            if r.returncode:
                sys.exit(r.stdout + r.stderr)
            exe = os.path.join(d, "loop")
            subprocess.run(["cc", "-std=c99", "-O2", "-ffp-contract=off", "-I", d, "-o", exe, LOOP,
                            os.path.join(d, "mpct_controller.c"), "-lm"], check=True)
            out = subprocess.run([exe, path, str(duration), ",".join(repr(n) for n in noise)],
                                 capture_output=True, text=True, check=True).stdout.splitlines()
            rows = [line.split(",") for line in out[1:]]
            worst, settled = [], 0
            tau_u = c["pi"]["kappa"] * float(doc["tau"])
            end = round(duration / tau_u) * tau_u  # the loop runs round(duration / tau_u) updates
            for i, (x0, p, q, _, q_last) in enumerate(scenarios):
                names = dict(zip(ps, p)) | dict(zip(qs, q_last))
                mine = [r for r in rows if int(r[0]) == i]
                reached = mine and float(mine[-1][1]) >= end - 1e-9 * end
                tail = [r for r in mine if float(r[1]) >= end - 1.0]
                dist = math.inf
                if reached and tail:
                    dist = 0.0
                    for n, w in tol.items():
                        target = value(doc["setpoints"][n], names)
                        j = xs.index(n)
                        dist = max(dist, max(abs(float(r[2 + j]) - target) for r in tail) / w)
                    if not math.isfinite(dist):
                        dist = math.inf
                worst.append(dist)
                settled += dist <= 1.0
            settled_all += settled == len(scenarios)
            finite = [w for w in worst if math.isfinite(w)]
            print(f"candidate {c['index']:4d}  tau_u {tau_u:.3g}  settles {settled:2d} "
                  f"of {len(scenarios)}  band widths: median {sorted(worst)[len(worst) // 2]:.3g}, worst "
                  f"{max(worst):.3g}{'' if len(finite) == len(worst) else ' (a loop failed numerically)'}",
                  flush=True)
    print(f"settings settling on all {a.scenarios} scenarios: {settled_all} of {len(distinct)}")


if __name__ == "__main__":
    main()
