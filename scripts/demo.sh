#!/usr/bin/env bash
# README's demo command: installs what is missing, builds the examples, runs the paper's scene
# at a size that finishes in about a minute (pass flags to override, e.g. --filaments 1000).
set -euo pipefail
cd "$(dirname "$0")/.."
scripts/install-deps.sh
cmake --preset dev >/dev/null
cmake --build --preset dev -j "$(nproc)" --target acto_paper_scene acto_order_parameters
out=${ACTO_DEMO_OUT:-demo-run}
build/dev/examples/acto_paper_scene --filaments 250 --motors 250 --crosslinkers 250 --multilinkers 250 \
  --time 20 --frame-interval 1 --out "$out" "$@"
last=$(ls "$out"/frames/*.csv | tail -n 1)
echo "order parameters of the last frame ($last):"
build/dev/tools/acto_order_parameters "$last"
