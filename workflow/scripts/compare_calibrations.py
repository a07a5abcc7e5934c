"""Snakemake adapter: the calibrations side by side."""
import sys

sys.stderr = open(snakemake.log[0], "w")

from cutterdyn.adapters import one_line_errors
from cutterdyn.intermediates import read_document
from cutterdyn.stages import compare_calibrations

with one_line_errors():
    compare_calibrations([read_document(p, "fit") for p in snakemake.input.fits], snakemake.output[0])
