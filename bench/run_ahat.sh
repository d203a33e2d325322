#!/usr/bin/env bash
# Medians of the certified A-hat norm benchmarks (10 repetitions). Builds Release first.
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/build.sh -DCSTAB_BUILD_BENCH=ON >/dev/null
./build/bench/bench_ahat --benchmark_repetitions=10 --benchmark_report_aggregates_only=true \
  --benchmark_filter="${1:-.}" 2>/dev/null | grep -E "^(BM_|Benchmark|-)" | grep -v -E "_(mean|stddev|cv) "
