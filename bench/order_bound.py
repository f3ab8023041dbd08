#!/usr/bin/env python3
"""How much closed-loop work a different order of a finished study's evaluations could save.

Reads a project file (.mpcproj) and its latest study, and prints:
- the closed loops run, by phase;
- the bound for any order that keeps the answer: only the work of settings that fail can be saved,
  at best all of it but their failing scenario;
- what an oracle that knew each scenario's mean constraint violation over all settings would save,
  ordering each setting's phase-2 scenarios, or whole batches, by it. It counts the scenarios a
  setting never ran as passing (the file has no outcome for them), so its savings are lower
  bounds;
- how strongly a scenario's mean violation follows the magnitude of one of its initial states.
Usage: order_bound.py PROJECT.mpcproj
"""
import collections
import json
import sqlite3
import sys


def ok(s):
    return s["rt"] and s["cstr"] and s["contr"] and not s["failed"]


def main(path):
    db = sqlite3.connect(path)
    study = db.execute("SELECT max(id) FROM studies").fetchone()[0]
    rows = db.execute(
        "SELECT pi, batch, mode, outcomes FROM evaluations WHERE study_id = ? ORDER BY seq", (study,)
    ).fetchall()
    n_batches = 1 + max(r[1] for r in rows)
    size = db.execute("SELECT count(*) FROM scenarios WHERE study_id = ? AND batch = 0", (study,)).fetchone()[0]
    total = phase1 = before = 0
    runs = collections.defaultdict(dict)  # setting -> batch -> outcomes (phase 2)
    violation = collections.defaultdict(list)  # (batch, scenario) -> C_cstr of every run
    for pi, batch, mode, text in rows:
        outcomes = json.loads(text)
        total += len(outcomes)
        good = [(s["rt"] and not s["failed"]) if mode == "rt" else ok(s) for s in outcomes]
        if False in good:
            before += good.index(False)
        for i, s in enumerate(outcomes):
            violation[(batch, i)].append(s["cCstr"])
        if batch == 0:
            phase1 += len(outcomes)
            continue
        runs[pi][batch] = outcomes

    failing = {}  # setting -> (batch, scenario) of its failure
    for pi, batches in runs.items():
        for b in sorted(batches):
            bad = [i for i, s in enumerate(batches[b]) if not ok(s)]
            if bad:
                failing[pi] = (b, bad[0])
                break
    spent = sum(len(o) for pi in failing for o in runs[pi].values())
    print(f"closed loops {total}: phase 1 {phase1}, phase 2 {total - phase1}")
    print(f"reordering the scenarios of each failing evaluation saves at most {before} ({100 * before / total:.1f} %)")
    print(
        f"{len(failing)} settings excluded in phase 2 ran {spent} closed loops there; any order saves at most "
        f"{spent - len(failing)} of them ({100 * (spent - len(failing)) / total:.1f} %)"
    )

    mean = {k: sum(v) / len(v) for k, v in violation.items()}
    scenario_order = sorted((k for k in mean if k[0] > 0), key=lambda k: (-mean[k], k))
    batch_risk = {b: max(mean.get((b, i), 0.0) for i in range(size)) for b in range(1, n_batches)}
    batch_order = sorted(range(1, n_batches), key=lambda b: (-batch_risk[b], b))
    natural = by_scenario = by_batch = 0
    for pi, (b, i) in failing.items():
        natural += sum(len(runs[pi][c]) for c in runs[pi] if c <= b)
        by_scenario += scenario_order.index((b, i)) + 1
        by_batch += size * batch_order.index(b) + len(runs[pi][b])
    print(
        f"oracle order of scenarios saves {natural - by_scenario} ({100 * (natural - by_scenario) / total:.1f} %), "
        f"of batches {natural - by_batch} ({100 * (natural - by_batch) / total:.1f} %)"
    )

    # How well a scenario's own data (its initial state, in magnitude) tell its difficulty.
    x0 = {
        (b, i): json.loads(t)
        for b, i, t in db.execute("SELECT batch, idx, x0 FROM scenarios WHERE study_id = ?", (study,))
    }
    keys = [k for k in mean if k in x0]
    y = [mean[k] for k in keys]
    best = max(
        ((correlation([abs(x0[k][j]) for k in keys], y), j) for j in range(len(x0[keys[0]]))), key=lambda c: abs(c[0])
    )
    print(f"strongest link of a scenario's mean C_cstr to its |x0[j]|: j = {best[1]}, correlation {best[0]:.2f}")


def correlation(a, b):
    ma, mb = sum(a) / len(a), sum(b) / len(b)
    cov = sum((x - ma) * (y - mb) for x, y in zip(a, b))
    va, vb = sum((x - ma) ** 2 for x in a), sum((y - mb) ** 2 for y in b)
    return cov / (va * vb) ** 0.5 if va > 0 and vb > 0 else 0.0


if __name__ == "__main__":
    if len(sys.argv) != 2:
        sys.exit(__doc__)
    main(sys.argv[1])
