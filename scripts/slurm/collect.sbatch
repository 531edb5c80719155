#!/bin/bash
# The campaign's summaries once its array has ended (docs/campaigns.md): submit with
#   sbatch --dependency=afterany:<array job id> scripts/slurm/collect.sbatch CAMPAIGN_DIR
# afterany, not afterok: collect works on a partial campaign and says how many runs each group
# has; `acto_campaign status CAMPAIGN_DIR` lists the failed ones, and resubmitting the array reruns
# only those. With ACTO_FIGURES=1 it also draws the figures (scripts/plot_campaign.py).
#SBATCH --job-name=acto-collect
#SBATCH --cpus-per-task=1
#SBATCH --ntasks=1
#SBATCH --mem=4G
#SBATCH --time=01:00:00
#SBATCH --output=slurm-acto-collect-%j.log
set -euo pipefail
dir=${1:?usage: sbatch collect.sbatch CAMPAIGN_DIR}
program=${ACTO_CAMPAIGN:-acto_campaign}
"$program" status "$dir" || true  # a report, not a gate
"$program" collect "$dir"
if [[ ${ACTO_FIGURES:-0} == 1 ]]; then
  "${ACTO_PYTHON:-/usr/bin/python3}" "${ACTO_PLOT:-scripts/plot_campaign.py}" "$dir" ${ACTO_DRAW_GRAPH:+--draw-graph "$ACTO_DRAW_GRAPH"}
fi
