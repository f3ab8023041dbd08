#!/usr/bin/env bash
# Per-step time of the exported controller against the in-process fast solver, same setting, same
# closed loops (a measurement, not a test; `bash bench/controller_vs_solver.sh`). Prints one table row
# per build: the mean time per step, and the controller's code size (text + data of its object).
set -euo pipefail
BUILD=${BUILD:-build}
MPCT=$BUILD/app/mpctuner
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
$MPCT study resources/examples/pvtol.toml --trials 6 --batches 3 --batch-size 2 --dev-acc 0.005 --clock model \
  --solver fast --seed 3 --project "$work/p.mpcproj" > /dev/null 2>&1
$MPCT export "$work/p.mpcproj" --format controller --out "$work/c" 2> /dev/null
setting=$($MPCT export "$work/p.mpcproj" --format json | python3 -c '
import json, sys
s = json.load(sys.stdin)["setting"]
print(",".join(f"{k}={s[k]!r}" for k in ["kappa", "mu_d", "N_pred", "n_ctr", "rho_f", "rho_cstr", "max_iter"]))')
T=48 # 400 updates per scenario; each figure is the best of 3 runs
scenarios=("1,0.5,0,0,0,0.1" "-1.5,1,1,0,0,0" "0.5,-1.8,-2,0.1,0,-0.1")
p="0.04,1"; q="0.5,-0.5,1,3.141592653589793"

# in process: the study's solver on the study's native sweeps, thread CPU time per solve
best=1e9
for rep in 1 2 3; do
  total=0; n=0
  for x0 in "${scenarios[@]}"; do
    out=$($MPCT simulate resources/examples/pvtol.toml --setting "$setting" --solver fast --clock cpu --T $T \
          --x0 ${x0//,/ } --p ${p//,/ } --q ${q//,/ } --dev-acc 1000)
    mean=$(sed -n 's/^solver: mean \([0-9.e+-]*\) ms.*/\1/p' <<< "$out")
    m=$(sed -n 's/.* m = \([0-9]*\) updates.*/\1/p' <<< "$out")
    total=$(python3 -c "print($total + $mean * $m)"); n=$((n + m))
  done
  best=$(python3 -c "print(min($best, $total / $n))")
done
printf "| in-process fast solver (native sweeps, -O3 -march=native) | %.3f ms | |\n" "$best"

for flags in "-O2 -ffp-contract=off" "-O3 -march=native -ffp-contract=off -fno-tree-slp-vectorize" \
  "-O3 -march=native -ffp-contract=off -fno-tree-slp-vectorize -fno-math-errno -fno-trapping-math"; do
  cc -std=c99 $flags -o "$work/c/replay" "$work/c/replay.c" "$work/c/mpct_controller.c" -lm
  cc -std=c99 $flags -c -o "$work/c/ctrl.o" "$work/c/mpct_controller.c"
  text=$(size -B "$work/c/ctrl.o" | awk 'NR==2 {print $1}')
  best=1e9
  for rep in 1 2 3; do
    sum=0; rows=0
    for x0 in "${scenarios[@]}"; do
      read -r s r < <("$work/c/replay" --x0 "$x0" --p "$p" --q "$q" --T $T | python3 -c '
import csv, sys
rows = list(csv.DictReader(sys.stdin))
print(sum(float(r["seconds"]) for r in rows) * 1e3, len(rows))')
      sum=$(python3 -c "print($sum + $s)"); rows=$((rows + r))
    done
    best=$(python3 -c "print(min($best, $sum / $rows))")
  done
  printf "| exported controller, cc %s | %.3f ms | %s bytes |\n" "$flags" "$best" "$text"
done
