#!/usr/bin/env bash
# The workbench's event-loop latency while a study runs with 2 jobs, alone and beside two busy
# processes (a user's laptop is never idle): bench/gui_latency.sh [build] [trials] [horizon]
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
build=${1:-$root/build}
trials=${2:-30}
horizon=${3:-long}
run() { QT_QPA_PLATFORM=offscreen "$build/bench/mpct_gui_latency" --trials "$trials" --jobs 2 --horizon "$horizon" 2>/dev/null | tail -1; }
echo "alone:             $(run)"
busy=()
for _ in 1 2; do (while :; do :; done) & busy+=($!); done
trap 'kill "${busy[@]}" 2>/dev/null || true' EXIT
echo "2 busy processes:  $(run)"
