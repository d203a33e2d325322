#!/usr/bin/env bash
# The README's first command: install, build, and run the main job on the bundled default
# problem (section VII of Waibel & Kazerooni 1991).
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/setup.sh >&2
bash scripts/build.sh >&2
./build/apps/cstab-synth data/paper/section7.yaml --json build/section7-report.json
