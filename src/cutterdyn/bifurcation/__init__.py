"""The bifurcation picture in R: equilibrium branches with their Hopf, fold and branch
points, the cycle branches born at every Hopf point with their folds, period doublings,
torus and branch points, and the AUTO-07p cross-check."""

from .points import CYCLE_TYPES, EQUILIBRIUM_TYPES, SPECIAL_POINT_COLUMNS, SpecialPoint, locate_zero
from .equilibria import EquilibriumBranch, EquilibriumSettings, equilibrium_picture
from .cycles import (CycleBranch, CycleSettings, OrbitPoint, ShootingProblem, branch_from_hopf, continue_cycles,
                     orbit_at)
from .picture import BRANCH_COLUMNS, Picture, bifurcation_picture, bistable_intervals

__all__ = ["CYCLE_TYPES", "EQUILIBRIUM_TYPES", "SPECIAL_POINT_COLUMNS", "SpecialPoint", "locate_zero",
           "EquilibriumBranch", "EquilibriumSettings", "equilibrium_picture", "CycleBranch", "CycleSettings",
           "OrbitPoint", "ShootingProblem", "branch_from_hopf", "continue_cycles", "orbit_at", "BRANCH_COLUMNS",
           "Picture", "bifurcation_picture", "bistable_intervals"]
