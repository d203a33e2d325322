#!/usr/bin/env bash
# Medians (10 repetitions) of the model benchmarks, cstab beside KDL, and the ratios.
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/build.sh -DCSTAB_BUILD_BENCH=ON >/dev/null
./build/bench/bench_model --benchmark_repetitions=10 --benchmark_report_aggregates_only=true 2>/dev/null \
  | grep "_median" | awk '{print $1, $2, $3}' | tee /tmp/cstab-bench-model.txt
echo "ratios (cstab / KDL):"
for what in M J C; do for r in puma6 panda7; do
  a=$(grep "^cstab$what/$r" /tmp/cstab-bench-model.txt | awk '{print $2}')
  b=$(grep "^kdl$what/$r" /tmp/cstab-bench-model.txt | awk '{print $2}')
  awk -v a="$a" -v b="$b" -v w="$what" -v r="$r" 'BEGIN{printf "  %s %s: %.2f\n", w, r, a/b}'
done; done
