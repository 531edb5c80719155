# Slurm through Snakemake's generic cluster support (any Snakemake 7): each run an sbatch job
# of one core; status.py asks sacct how a job ended, so that a job the scheduler killed
# (time limit, node failure) counts as failed and is submitted again on the next invocation.
#   snakemake --profile workflow/profiles/slurm-sbatch --config campaign=campaigns/paper.json out=paper-campaign
# Add your site's options (--account, --partition, --qos) to the sbatch line below.
cluster: "mkdir -p slurm-logs && sbatch --parsable --job-name=acto-{rule}-{jobid} --cpus-per-task={threads} --mem={resources.mem_mb} --time={resources.runtime} --output=slurm-logs/%j.log"
cluster-status: status.py
cluster-cancel: scancel
jobs: 200
latency-wait: 60
keep-going: true
rerun-incomplete: true
rerun-triggers: mtime
max-status-checks-per-second: 1
