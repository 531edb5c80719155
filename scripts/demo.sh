#!/usr/bin/env bash
# README's demo command: installs what is missing, builds, runs the paper's scene at a size that
# finishes in about a minute (250 filaments, 1:1:1:1, V = 6, 20 s), records the order
# parameters every second, draws the figures, and analyses the last frame with the CLI tool.
# Extra flags go to acto_paper_scene (e.g. --valency 2, or the full size: --filaments 1000 ...).
set -euo pipefail
cd "$(dirname "$0")/.."
scripts/install-deps.sh
cmake --preset dev >/dev/null
cmake --build --preset dev -j "$(nproc)" --target acto_paper_scene acto_order_parameters
out=${ACTO_DEMO_OUT:-demo-run}
build/dev/examples/acto_paper_scene --filaments 250 --motors 250 --crosslinkers 250 --multilinkers 250 \
  --time 20 --frame-interval 1 --record-interval 1 --graphml-at 10,20 --checkpoint "$out/final.ckpt" --out "$out" --overwrite "$@"
/usr/bin/python3 scripts/plot_run.py "$out"
last=$(ls "$out"/frames/*.csv | tail -n 1)
echo "order parameters of the last frame ($last):"
build/dev/tools/acto_order_parameters --links "$out/links.csv" "$last"
