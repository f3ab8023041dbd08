#!/usr/bin/env bash
# The digest of model-clock studies: small studies of every shipped example, under the model
# clock (deterministic), their JSON results and their reports with the wall-clock lines taken
# out, hashed. A refactoring that changes no verdict leaves every line of its output as it was:
#   bash bench/study_digest.sh [path/to/mpctuner] > before.txt   ... change ...   > after.txt
#   diff before.txt after.txt
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
cli=${1:-$root/build/app/mpctuner}
ex=$root/resources/examples
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
small="--trials 8 --batches 3 --batch-size 4 --clock model --seed 5"
runs=(
  "pvtol.toml $small"
  "pvtol.toml $small --alpha-search admissible"
  "pvtol.toml $small --horizon window --delay none --signals off"
  "pvtol.toml $small --solver ipopt --trials 4"
  "pvtol_deployed.toml --trials 6 --batches 2 --batch-size 3 --clock model --seed 2"
  "cstr.toml $small"
  "cstr_hours.toml $small"
  "cartpole.toml $small --jobs 2"
  "car.toml $small"
  "thermal.toml $small"
)
all=""
for r in "${runs[@]}"; do
  # shellcheck disable=SC2086
  "$cli" study $ex/$r --json "$work/r.json" > "$work/r.txt" 2>&1 || echo "exit $? " >> "$work/r.txt"
  python3 - "$work/r.json" > "$work/r.norm" <<'PY'
import json, sys
j = json.load(open(sys.argv[1]))
j.pop("wall_seconds", None)
print(json.dumps(j, sort_keys=True))
PY
  grep -v -E '^(time: |results written|phase 1, batch|batch [0-9]+/[0-9]+ done)' "$work/r.txt" >> "$work/r.norm"
  h=$(sha256sum < "$work/r.norm" | cut -c1-16)
  all+="$h"
  echo "$h  study $r"
done
echo "$(printf %s "$all" | sha256sum | cut -c1-16)  all"
