#!/usr/bin/env bash
# The tightness suite: grid vs global search vs certified brackets for every bundled problem,
# and certification cost against rel_tol. Results: bench/results/tightness.csv, cost.csv and a
# Markdown table on stdout. Extra arguments go to the driver (--quick, --time-limit S).
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/build.sh >/dev/null
mkdir -p bench/results
./build/bench/tightness bench/results "$@"
