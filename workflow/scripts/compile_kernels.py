"""Snakemake adapter: compile (or load) the model-independent kernels into the kernel cache."""
import sys

sys.stderr = open(snakemake.log[0], "w")

from cutterdyn.pipeline.adapters import one_line_errors
from cutterdyn.stages.compile_kernels import run_compile_kernels

with one_line_errors():
    run_compile_kernels(snakemake.output[0])
