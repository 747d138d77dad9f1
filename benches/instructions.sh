#!/usr/bin/env bash
# Instruction counts (callgrind) of the exact workloads, which do not vary with the machine's load.
#
#   bash benches/instructions.sh            # builds the `speed` bench, prints one line per workload
#
# For each workload the bench binary runs it N times and 0 times under
# `valgrind --tool=callgrind`; the count for one run is (Ir(N) − Ir(0)) / N, so the setup
# (loading and building the motions) is not counted. `exactdq run` on the generated chain
# scripts is counted as a whole process (start to exit). Needs valgrind.
set -euo pipefail
cd "$(dirname "$0")/.."
cargo bench --bench speed --no-run 2>/dev/null
bin=$(ls -t target/release/deps/speed-* | grep -v '\.d$' | head -n 1)
out=$(mktemp -d)
count() { # the total instruction count of a command
  valgrind --tool=callgrind --callgrind-out-file="$out/cg" "$@" 2>&1 >/dev/null |
    sed -n 's/.*Collected : \([0-9]*\).*/\1/p'
}
per_run() { # WHAT N
  local zero many
  zero=$(count "$bin" --instructions "$1" 0)
  many=$(count "$bin" --instructions "$1" "$2")
  echo "$1: $(((many - zero) / $2)) instructions per run (N = $2)"
}
per_run product-q3 1000
per_run product-real 1000
for n in 10 100 1000; do
  reps=$((n == 1000 ? 1 : 10))
  per_run "chain-$n-q3" "$reps"
  per_run "chain-$n-real" "$reps"
  per_run "run-chain-$n-q3" "$reps"
  per_run "run-chain-$n-real" "$reps"
done
# the generated scripts are written by `cargo bench --bench speed` (they live in target/tmp;
# `cargo bench --bench speed -- none` writes and checks them without timing anything)
for n in 10 100 1000; do
  for script in target/tmp/chain-$n.dq target/tmp/chain-$n-expression.dq; do
    if [ -f "$script" ]; then
      echo "exactdq run $(basename "$script") --format json: $(count target/release/exactdq run "$script" --format json) instructions (whole process)"
    fi
  done
done
rm -rf "$out"
