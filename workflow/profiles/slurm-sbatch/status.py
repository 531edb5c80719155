#!/usr/bin/python3
"""Snakemake's --cluster-status for Slurm: prints running, success or failed for a job id."""
import subprocess
import sys

RUNNING = {"PENDING", "RUNNING", "REQUEUED", "RESIZING", "SUSPENDED", "CONFIGURING", "COMPLETING"}


def state(job):
    """The job's state from sacct (its first line: the job, not its steps); scontrol while sacct lags."""
    out = subprocess.run(["sacct", "-j", job, "-X", "-n", "-P", "-o", "State"], capture_output=True, text=True).stdout
    if out.strip():
        return out.split()[0].rstrip("+")
    out = subprocess.run(["scontrol", "show", "job", job], capture_output=True, text=True).stdout
    for word in out.split():
        if word.startswith("JobState="):
            return word.split("=", 1)[1]
    return "PENDING"  # just submitted: not known to either yet


s = state(sys.argv[1])
print("running" if s in RUNNING else "success" if s == "COMPLETED" else "failed")
