"""Front end of rule ``critical_temperatures``: every stability boundary as a winding temperature."""

from __future__ import annotations

from pathlib import Path
from typing import Mapping, Sequence

from ..files import write_csv
from ..intermediates import read_table
from ..linear.temperature import TEMPERATURE_COLUMNS, CopperLaw, critical_temperatures

__all__ = ["run_critical_temperatures"]


def run_critical_temperatures(temperature: Mapping, hopf_paths: Sequence[str | Path],
                              out_paths: Sequence[str | Path]) -> None:
    """Each scenario's ``hopf_points.csv`` as ``critical_temperatures.csv`` by the copper law
    (the config's ``temperature`` section), path by path."""
    law = CopperLaw.from_config(temperature)
    for hopf, out in zip(hopf_paths, out_paths):
        write_csv(critical_temperatures(read_table(hopf, "hopf_points"), law), TEMPERATURE_COLUMNS, out)
