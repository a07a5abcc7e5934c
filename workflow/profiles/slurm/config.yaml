# Run the same workflow on a SLURM cluster through the Snakemake SLURM executor plugin
# (pip install snakemake-executor-plugin-slurm), without a code change:
#   snakemake --workflow-profile workflow/profiles/slurm
# Every sweep and scenario is its own job (wildcards), so the cluster runs them side by side.
executor: slurm
jobs: 100
latency-wait: 60
retries: 1
printshellcmds: true
default-resources:
  slurm_partition: "compute"
  runtime: 30          # minutes
  mem_mb: 4000
  cpus_per_task: 1
set-resources:
  chi_sweep:
    cpus_per_task: 4   # the batched integrator runs its trajectories in parallel threads
    runtime: 30
  simulate:
    runtime: 60
