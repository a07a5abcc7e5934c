"""AUTO-07p, the second engine of the cross-check, driven through its Fortran core.

Modules
-------
fortran
    The equations and constants files, and the install check.
executable
    A model's executable, compiled once into the kernel cache, and one run of it.
fort7
    The parser of AUTO's ``fort.7``.
picture
    What the runs on one model give: equilibrium and cycle branches, failed runs.
runner
    Compile once per model, run equilibrium, cycle and two-parameter continuations.
"""
