#!/usr/bin/env python3
"""Whether the settings a study certified stay settled long past what the study simulated.

For every admissible setting of a project's study (best first), simulates it on scenarios the
study never drew (`mpctuner simulate --scenario-seed S`, S from 101 on: the study draws its
batches from one stream of its own scenario seed) for FACTOR times its certified horizon (T_max
in the long run, T in the paper's window), and looks at the last T_max (or T) of that loop:
- with a declared settle band ([settle] tolerance), the largest excursion outside the band of
  any declared state, as a share of its tolerance (0: inside the band all along);
- at rest (no band), the largest motion of a state over that stretch as a share of its range.
A setting fails a scenario when the loop fails numerically or leaves the band (at rest: moves by
more than ten times the at-rest share) in that last stretch.

Usage: long_run.py MPCTUNER PROJECT.mpcproj [--study ID] [--scenarios 10] [--factor 10]
       [--horizon SECONDS] [--only K,K,...]
--horizon replaces the certified horizon (to hold a study of the paper's window to the long run's
T_max, say).
Prints one line per setting and a summary line; exits 1 if any certified setting fails.
"""
import argparse
import csv
import json
import math
import re
import sqlite3
import subprocess
import sys
import tempfile
import tomllib


def study_of(path, study):
    db = sqlite3.connect(f"file:{path}?mode=ro", uri=True)
    if study is None:
        study = db.execute("SELECT max(id) FROM studies").fetchone()[0]
    options = json.loads(db.execute("SELECT options FROM studies WHERE id = ?", (study,)).fetchone()[0])
    problem = db.execute(
        "SELECT p.text FROM problems p JOIN studies s ON s.problem_id = p.id WHERE s.id = ?", (study,)
    ).fetchone()[0]
    cands = [json.loads(r[0]) for r in db.execute("SELECT data FROM candidates WHERE study_id = ?", (study,))]
    return study, options, problem, cands


def setpoint(expr, names):
    return eval(expr.replace("^", "**"), {"__builtins__": {}, "pi": math.pi, "sqrt": math.sqrt}, names)


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("mpctuner")
    ap.add_argument("project")
    ap.add_argument("--study", type=int)
    ap.add_argument("--scenarios", type=int, default=10)
    ap.add_argument("--factor", type=float, default=10)
    ap.add_argument("--only", default="")
    ap.add_argument("--horizon", type=float)
    a = ap.parse_args()
    study, options, text, cands = study_of(a.project, a.study)
    doc = tomllib.loads(text)
    tau = float(doc["tau"])
    settle = doc.get("settle", {})
    tolerance = settle.get("tolerance", {})
    rest = float(settle.get("rest", 1e-3))
    window = options["evaluation"]["T"]
    long_run = options["evaluation"].get("horizon", "window") == "long-run"
    t_max = float(settle.get("T_max", 500 * tau))
    horizon = a.horizon or (t_max if long_run else window)
    duration = a.factor * horizon
    xs = doc["variables"]["x"]
    admissible = [c for c in cands if c["status"] == "admissible"]
    admissible.sort(key=lambda c: (c["cumulated_cost"] / max(1, c["scenarios_passed"]), c["index"]))
    only = {int(k) for k in a.only.split(",") if k}
    if only:
        admissible = [c for c in admissible if c["index"] in only]
    print(f"study {study}: {len(admissible)} admissible settings, {'long run' if long_run else 'window'}, "
          f"certified horizon {horizon:g} s, simulated {duration:g} s on {a.scenarios} fresh scenarios; "
          f"{'band ' + str(tolerance) if tolerance else 'at rest'} on the last {horizon:g} s")
    failing_settings = 0
    with tempfile.NamedTemporaryFile(suffix=".csv") as out:
        for rank, c in enumerate(admissible, 1):
            bad, worst = 0, 0.0
            for s in range(101, 101 + a.scenarios):
                run = subprocess.run(
                    [a.mpctuner, "simulate", "--from", a.project, "--study", str(study), "--candidate",
                     str(c["index"]), "--scenario-seed", str(s), "--duration", str(duration), "--out", out.name],
                    capture_output=True, text=True)
                if run.returncode != 0:
                    sys.exit(f"simulate failed: {run.stderr}")
                p = [float(v) for v in re.search(r"p = \(([^)]*)\)", run.stdout).group(1).split(",")]
                q = [float(v) for v in re.search(r"q = \(([^)]*)\)", run.stdout).group(1).split(",")]
                names = dict(zip(doc["variables"].get("p", []), p)) | dict(zip(doc["variables"].get("q", []), q))
                rows = [r for r in csv.DictReader(open(out.name)) if r["t"]]
                tail = [r for r in rows if float(r["t"]) >= duration - horizon - 1e-9]
                tau_u = c["pi"]["kappa"] * tau  # simulate runs round(duration / tau_u) updates
                reached = rows and float(rows[-1]["t"]) >= duration - tau_u
                if not reached:
                    bad += 1
                    worst = math.inf
                    continue
                score = 0.0
                if tolerance:
                    for name, tol in tolerance.items():
                        target = setpoint(doc["setpoints"][name], names)
                        off = max(abs(float(r[name]) - target) for r in tail)
                        score = max(score, max(0.0, off - tol) / tol)
                    failed = score > 0
                else:
                    ranges = {n: max(float(r[n]) for r in rows) - min(float(r[n]) for r in rows) for n in xs}
                    for n in xs:
                        moved = max(float(r[n]) for r in tail) - min(float(r[n]) for r in tail)
                        score = max(score, moved / max(ranges[n], 1e-300))
                    failed = score > 10 * rest
                bad += failed
                worst = max(worst, score)
            failing_settings += bad > 0
            print(f"{rank:3d}  candidate {c['index']:4d}  failing {bad:2d} of {a.scenarios}  worst {worst:.3g}",
                  flush=True)
    print(f"settings failing a scenario: {failing_settings} of {len(admissible)}")
    sys.exit(1 if failing_settings else 0)


if __name__ == "__main__":
    main()
