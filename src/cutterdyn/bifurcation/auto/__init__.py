"""AUTO-07p, the second engine of the cross-check, driven through its Fortran core.

Modules
-------
fortran
    The equations and constants files, and the install check.
fort7
    The parser of AUTO's ``fort.7``.
runner
    Compile once per model, run equilibrium, cycle and two-parameter continuations.
"""
