"""Snakemake adapter: the scenario's stability boundaries as critical winding temperatures."""
import sys

sys.stderr = open(snakemake.log[0], "w")

from cutterdyn.io import read_csv, write_csv
from cutterdyn.temperature import TEMPERATURE_COLUMNS, CopperLaw, critical_temperatures

law = CopperLaw.from_config(snakemake.params.temperature)
rows = critical_temperatures(read_csv(snakemake.input.hopf), law)
write_csv(rows, TEMPERATURE_COLUMNS, snakemake.output[0])
