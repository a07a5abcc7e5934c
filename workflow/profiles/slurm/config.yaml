# Run the same workflow on a SLURM cluster through the Snakemake SLURM executor plugin
# (snakemake-executor-plugin-slurm), without a code change. Start it with the script beside
# this file, which fits the profile to the cluster it runs on:
#   workflow/profiles/slurm/run [snakemake options...]
# (partition and account from CUTTERDYN_SLURM_PARTITION / CUTTERDYN_SLURM_ACCOUNT, default the
# cluster's default partition; job status by sacct, or squeue where accounting is off).
# Every sweep and scenario is its own job (wildcards), so the cluster runs them side by side.
executor: slurm
jobs: 100
latency-wait: 60
retries: 1
printshellcmds: true
# Each job's SLURM log stays in .snakemake/slurm_logs/rule_<rule>/ (the report's provenance
# lists the job ids from there).
slurm-keep-successful-logs: true
default-resources:
  runtime: 30          # minutes
  mem_mb: 4000
  cpus_per_task: 1
set-resources:
  simulate:
    runtime: 60
