# Snakemake's own Slurm executor (Snakemake 7.19 or later): every run is an sbatch job of one
# core, with the time limit and memory the Snakefile gives it (rule run: runtime, mem_mb).
#   snakemake --profile workflow/profiles/slurm --config campaign=campaigns/paper.json out=paper-campaign
# Your site's account and partition, if it needs them, on the command line:
#   --default-resources slurm_account=ACCOUNT slurm_partition=PARTITION
# Several runs in one allocation: --groups run=runs --group-components runs=16 (16 runs a job).
slurm: true
jobs: 200                  # runs queued or running at once
latency-wait: 60           # seconds for a shared file system to show a job's files
keep-going: true           # a failed run does not stop the others (acto_campaign status DIR tells why)
rerun-incomplete: true     # a job killed by the scheduler is run again; the run resumes from its checkpoint
rerun-triggers: mtime      # only files decide what reruns, not edits of the Snakefile
