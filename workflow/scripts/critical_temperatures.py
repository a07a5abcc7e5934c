"""Snakemake adapter: each scenario's stability boundaries as critical winding temperatures."""
import sys

sys.stderr = open(snakemake.log[0], "w")

from cutterdyn.adapters import one_line_errors
from cutterdyn.intermediates import read_table
from cutterdyn.io import write_csv
from cutterdyn.temperature import TEMPERATURE_COLUMNS, CopperLaw, critical_temperatures

with one_line_errors():
    law = CopperLaw.from_config(snakemake.params.temperature)
    for hopf, out in zip(snakemake.input.hopf, snakemake.output):
        write_csv(critical_temperatures(read_table(hopf, "hopf_points"), law), TEMPERATURE_COLUMNS, out)
