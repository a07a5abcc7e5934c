"""Snakemake adapter: the calibrations side by side."""
import sys

sys.stderr = open(snakemake.log[0], "w")

from cutterdyn.io import read_json
from cutterdyn.stages import compare_calibrations

compare_calibrations([read_json(p) for p in snakemake.input.fits], snakemake.output[0])
