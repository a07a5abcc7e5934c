"""Simulation of the figure cases, Figs 3–12 of the paper.

Modules
-------
trajectories
    One trajectory by ``solve_ivp``, and the stage's settings.
outcomes
    The automatic classification of an outcome.
cases
    The figure cases from the config, simulated and classified.
batch
    Batched integration, each trajectory reduced to its classification statistics.
kernels
    The compiled right-hand sides and the model-independent integration and shooting kernels.
chi_sweep
    A figure case over a grid of χ.
"""
