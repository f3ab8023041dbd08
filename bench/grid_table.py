#!/usr/bin/env python3
"""Turns the output of mpct_solver_grid (one row per solver, Hessian option and cell) into the
README's side-by-side table: one row per cell, Ipopt's three Hessian options and the fast
solver next to each other at max_iter 5 and 20, with the per-iteration ratio and a count of
cells meeting 1/20; then the mean J_ol after 1, 2, 3, 5 and 20 iterations of Ipopt Gauss-Newton
and the fast solver, and a count of cells where the fast solver is within 5 %.
Given several runs, times are their medians and a cell's ratio is the median of its runs' ratios
(the solvers of a cell run back to back, so each run's ratio pairs measurements taken at the
same speed of the machine); costs and iteration counts are deterministic.
Usage: mpct_solver_grid > grid.md && python3 bench/grid_table.py grid.md [grid2.md ...]"""
import statistics
import sys

runs = []
for path in sys.argv[1:]:
    run = {}
    for line in open(path):
        f = [c.strip() for c in line.strip().strip('|').split('|')]
        if len(f) != 12 or not f[2].isdigit():
            continue
        solver, hess, N, nc, ns, it = f[:6]
        run[(solver, hess, N, nc, ns, it)] = dict(ms=float(f[6]), msIter=float(f[7]), iters=float(f[8]),
                                                  share=f[10], jol=float(f[11]))
    runs.append(run)
rows = {}
for key in {k for r in runs for k in r}:
    measured = [r[key] for r in runs if key in r]
    rows[key] = dict(measured[0], ms=statistics.median(m['ms'] for m in measured),
                     msIter=statistics.median(m['msIter'] for m in measured))


def ratioOf(gnKey, faKey):
    return statistics.median(r[gnKey]['msIter'] / r[faKey]['msIter'] for r in runs if gnKey in r and faKey in r)


cells = sorted({k[2:] for k in rows if k[5] in ('5', '20')}, key=lambda c: tuple(int(v) for v in c))
print('| N_pred | n_ctr | n_steps | max_iter | Ipopt GN ms/solve (iters) | Ipopt exact ms/solve (iters) '
      '| Ipopt LM ms/solve (iters) | fast ms/solve (iters) | Ipopt GN ms/iter | fast ms/iter | ratio '
      '| Ipopt GN share in our evaluations | J_ol Ipopt GN / fast |')
print('|' + '---:|' * 13)
met = 0
for c in cells:
    gn, ex, lm, fa = (rows.get((s, h) + c) for s, h in
                      [('ipopt', 'gauss-newton'), ('ipopt', 'exact'), ('ipopt', 'limited-memory'), ('fast', 'gauss-newton')])
    if not gn or not fa:
        continue
    cell = lambda r: '%.3f (%.1f)' % (r['ms'], r['iters']) if r else '-'
    ratio = ratioOf(('ipopt', 'gauss-newton') + c, ('fast', 'gauss-newton') + c)
    met += ratio >= 20
    print('| %s | %s | %s | %s | %s | %s | %s | %s | %.4f | %.4f | 1/%.0f | %s | %.1f / %.1f |' % (
        *c, cell(gn), cell(ex), cell(lm), cell(fa), gn['msIter'], fa['msIter'], ratio, gn['share'], gn['jol'], fa['jol']))
print('\n%d of %d cells at 1/20 or less%s' % (met, len(cells), ' (median of %d runs)' % len(runs) if len(runs) > 1 else ''))

print('\n| N_pred | n_ctr | n_steps | ' + ' | '.join('J_ol after %s (Ipopt GN / fast)' % it for it in ('1', '2', '3', '5', '20')) + ' |')
print('|' + '---:|' * 8)
within = {}
for c in sorted({k[2:5] for k in rows}, key=lambda c: tuple(int(v) for v in c)):
    out = []
    for it in ('1', '2', '3', '5', '20'):
        gn, fa = rows.get(('ipopt', 'gauss-newton') + c + (it,)), rows.get(('fast', 'gauss-newton') + c + (it,))
        if not gn or not fa:
            out.append('-')
            continue
        ok = fa['jol'] <= 1.05 * gn['jol']
        n, m = within.get(it, (0, 0))
        within[it] = (n + ok, m + 1)
        out.append('%.1f / %.1f%s' % (gn['jol'], fa['jol'], '' if ok else ' *'))
    print('| %s | %s | %s | ' % c + ' | '.join(out) + ' |')
print('\n* : fast more than 5 % above Ipopt. Within 5 % (or lower): ' +
      ', '.join('%s of %s cells after %s' % (n, m, it) for it, (n, m) in within.items()))
