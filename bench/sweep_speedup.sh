#!/usr/bin/env bash
# Sweep speed-up on N cores: runs one sweep with -j 1 and with -j N (default 2) in
# fresh folders, prints both wall times and the speed-up, and checks the accuracy
# gate: the two CSV tables are identical byte for byte (the cases are independent
# child processes, so parallelism must not change a digit). Exit 1 if they differ.
# Usage: bench/sweep_speedup.sh [raildyn binary] [sweep.yaml] [N]
#   default: build/release/scenarios/raildyn, scenarios/data/sweep/hs_emu_speeds_time_domain.yaml, 2
# Run it on an otherwise idle machine: the figure is a wall-time ratio.
set -euo pipefail
here="$(cd "$(dirname "$0")/.." && pwd)"
raildyn="$(realpath "${1:-$here/build/release/scenarios/raildyn}")"
sweep="$(realpath "${2:-$here/scenarios/data/sweep/hs_emu_speeds_time_domain.yaml}")"
jobs="${3:-2}"
work="$(mktemp -d)"
trap 'rm -rf "$work"' EXIT
name="$(basename "$sweep" .yaml)"

wall_of() {  # wall seconds of one sweep run with -j $1 in $work/j$1
  mkdir -p "$work/j$1"
  local start end
  start=$(date +%s.%N)
  (cd "$work/j$1" && "$raildyn" run "$sweep" -j "$1" > log 2>&1) || { cat "$work/j$1/log"; exit 1; }
  end=$(date +%s.%N)
  awk -v a="$start" -v b="$end" 'BEGIN { print b - a }'
}

serial=$(wall_of 1)
parallel=$(wall_of "$jobs")
cases=$(($(wc -l < "$work/j1/$name.csv") - 1))
printf '%s: %d cases\n' "$name" "$cases"
printf '  -j 1: %.2f s wall (%.2f s per case)\n' "$serial" "$(awk -v a="$serial" -v n="$cases" 'BEGIN { print a / n }')"
printf '  -j %d: %.2f s wall\n' "$jobs" "$parallel"
printf '  speed-up on %d processes: %.2f (ideal %d)\n' "$jobs" "$(awk -v a="$serial" -v b="$parallel" 'BEGIN { print a / b }')" "$jobs"
if cmp -s "$work/j1/$name.csv" "$work/j$jobs/$name.csv"; then
  echo "  accuracy gate: the -j 1 and -j $jobs tables are identical"
else
  echo "  accuracy gate FAILED: the -j 1 and -j $jobs tables differ"
  diff "$work/j1/$name.csv" "$work/j$jobs/$name.csv" | head -5
  exit 1
fi
