"""cutterdyn: re-derive, audit and extend a Hopf-bifurcation analysis of a PMSM
semidirect-drive coal-cutter transmission.

The package never imports snakemake: every stage is usable as a library.
"""

__version__ = "0.1.0"

__all__ = ["__version__"]
