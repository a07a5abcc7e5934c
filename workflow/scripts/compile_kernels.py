"""Snakemake adapter: compile (or load) the model-independent kernels into the kernel cache."""
import sys

sys.stderr = open(snakemake.log[0], "w")

from cutterdyn.adapters import one_line_errors
from cutterdyn.batch import compile_kernels
from cutterdyn.io import write_json

with one_line_errors():
    write_json(compile_kernels(), snakemake.output[0])
