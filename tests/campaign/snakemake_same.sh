#!/usr/bin/env bash
# The Snakemake workflow and `acto_campaign run --jobs 2` give the same files: every run's output
# and every summary, byte for byte (the markers and logs, which hold timings, aside).
# usage: snakemake_same.sh ACTO_CAMPAIGN ACTO_PAPER_SCENE SOURCE_DIR WORK_DIR
set -euo pipefail
campaign=$1 scene=$2 source=$3 work=$4
tiny=$source/tests/campaign/fixtures/workflow/tiny.json
rm -rf "$work/by_snakemake" "$work/by_run"
mkdir -p "$work"
snakemake -j 2 -q --snakefile "$source/workflow/Snakefile" --directory "$work" \
  --config campaign="$tiny" out="$work/by_snakemake" acto_campaign="$campaign" > "$work/snakemake.log" 2>&1 ||
  { cat "$work/snakemake.log"; exit 1; }
"$campaign" plan "$tiny" --out "$work/by_run" > /dev/null
"$campaign" run "$work/by_run" --jobs 2 --program "$scene" > /dev/null
"$campaign" collect "$work/by_run" 2> /dev/null
diff -r -q -x log.txt -x done -x lock -x .snakemake "$work/by_snakemake" "$work/by_run"
test "$(ls "$work/by_run/runs" | wc -l)" -eq 4
test -s "$work/by_run/summary/timeseries.csv"
echo "same files: $(find "$work/by_run" -type f | wc -l) compared"
