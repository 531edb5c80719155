#!/bin/bash
# One run of a planned campaign per array task, for Slurm sites without Snakemake
# (docs/campaigns.md). Plan first, then one array over runs.csv's rows, then collect:
#   acto_campaign plan campaigns/paper.json --out paper-campaign
#   N=$(($(wc -l < paper-campaign/runs.csv) - 1))
#   sbatch --array=0-$((N - 1)) scripts/slurm/run_array.sbatch paper-campaign
#   sbatch --dependency=afterany:<the array's job id> scripts/slurm/collect.sbatch paper-campaign
# or all three with scripts/slurm/submit.sh campaigns/paper.json paper-campaign.
# Environment: ACTO_CAMPAIGN, the program (default: acto_campaign on PATH); ACTO_TASK_OFFSET,
# added to the array index (for campaigns longer than the site's MaxArraySize; submit.sh sets it).
# A task whose run is already done returns at once; one killed (time limit, preemption) resumes
# from its last checkpoint when submitted again: resubmitting the whole array is always safe.
#SBATCH --job-name=acto-run
#SBATCH --cpus-per-task=1
#SBATCH --ntasks=1
#SBATCH --mem=1G
#SBATCH --time=01:00:00
#SBATCH --output=slurm-acto-run-%A_%a.log
set -euo pipefail
dir=${1:?usage: sbatch --array=0-N-1 run_array.sbatch CAMPAIGN_DIR}
task=$(( ${ACTO_TASK_OFFSET:-0} + ${SLURM_ARRAY_TASK_ID:?not an array task: submit with sbatch --array} ))
exec "${ACTO_CAMPAIGN:-acto_campaign}" run "$dir" --task "$task"
