#!/usr/bin/env bash
# Where every bundled problem stands: cstab-certify on each of data/problems/*.yaml with the
# file's own rel_tol and time limit, on both cores, one quantity after the other. Writes each
# problem's table (stdout of cstab-certify) and JSON report to bench/results/status/, with the
# commit, date and machine in status/README.txt. README.md's "Where the bundled problems stand"
# is taken from these files. Takes about 25 minutes (the Panda's five 300 s limits).
# Extra arguments go to every cstab-certify call (e.g. --only alpha_M,alpha_JI).
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/build.sh >/dev/null
out=bench/results/status
mkdir -p "$out"
# before README.txt is rewritten below, and without this run's own outputs
dirty=$(git diff --quiet -- . ":(exclude)$out" 2>/dev/null || echo ' (with uncommitted changes)')
{
  echo "commit: $(git rev-parse --short HEAD 2>/dev/null || echo unknown)$dirty"
  echo "date:   $(date -u '+%Y-%m-%d %H:%M UTC')"
  echo "cpu:    $(grep -m1 'model name' /proc/cpuinfo | cut -d: -f2- | sed 's/^ *//') x $(nproc)"
  echo "cmd:    ./build/apps/cstab-certify data/problems/P.yaml --threads 2 --json $out/P.json $*"
} > "$out/README.txt"
for p in planar2r minnesota2 elbow3 puma560 panda; do
  echo "== $p" >&2
  ./build/apps/cstab-certify "data/problems/$p.yaml" --threads 2 --json "$out/$p.json" "$@" > "$out/$p.txt"
  cat "$out/$p.txt"
done
