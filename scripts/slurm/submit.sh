#!/bin/bash
# Plans a campaign, submits its runs as Slurm array jobs and its collection after them.
#   scripts/slurm/submit.sh CAMPAIGN.json DIR [sbatch options for every job, e.g. --account=X --partition=Y]
# Environment: ACTO_CAMPAIGN (the program; default acto_campaign on PATH), ACTO_MAX_ARRAY (the
# site's MaxArraySize, default 1000: longer campaigns go in several arrays), ACTO_ARRAY_LIMIT
# (at most this many runs at once, sbatch's --array=...%L; default none), ACTO_FIGURES=1 (collect
# also draws the figures). Run it again after a failure or a time-out: planning is idempotent,
# finished runs return at once, the others resume from their checkpoints.
set -euo pipefail
here=$(cd "$(dirname "$0")" && pwd)
campaign=${1:?usage: submit.sh CAMPAIGN.json DIR [sbatch options]}
dir=${2:?usage: submit.sh CAMPAIGN.json DIR [sbatch options]}
shift 2
program=${ACTO_CAMPAIGN:-acto_campaign}
export ACTO_PLOT=${ACTO_PLOT:-$(cd "$here/.." && pwd)/plot_campaign.py}  # Slurm runs a copy of collect.sbatch
"$program" plan "$campaign" --out "$dir"
runs=$(($(wc -l < "$dir/runs.csv") - 1))
(( runs > 0 )) || { echo "submit.sh: $dir/runs.csv lists no run" >&2; exit 2; }
chunk=${ACTO_MAX_ARRAY:-1000}
limit=${ACTO_ARRAY_LIMIT:+%$ACTO_ARRAY_LIMIT}
ids=()
for ((offset = 0; offset < runs; offset += chunk)); do
  last=$(( (runs - offset < chunk ? runs - offset : chunk) - 1 ))
  ids+=("$(sbatch --parsable --export=ALL,ACTO_TASK_OFFSET=$offset "$@" \
           --array="0-$last$limit" "$here/run_array.sbatch" "$dir")")
done
after=$(IFS=:; echo "${ids[*]%%;*}")  # --parsable prints "id" or "id;cluster"
collect=$(sbatch --parsable "$@" --dependency="afterany:$after" "$here/collect.sbatch" "$dir")
echo "$dir: $runs runs in array job(s) ${ids[*]}; collect: job $collect"
