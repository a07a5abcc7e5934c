"""Snakemake adapter: the scenario's stability boundaries as critical winding temperatures."""
import sys

sys.stderr = open(snakemake.log[0], "w")

from cutterdyn.adapters import one_line_errors
from cutterdyn.intermediates import read_table
from cutterdyn.io import write_csv
from cutterdyn.temperature import TEMPERATURE_COLUMNS, CopperLaw, critical_temperatures

with one_line_errors():
    law = CopperLaw.from_config(snakemake.params.temperature)
    rows = critical_temperatures(read_table(snakemake.input.hopf, "hopf_points"), law)
    write_csv(rows, TEMPERATURE_COLUMNS, snakemake.output[0])
