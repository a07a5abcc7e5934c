"""Compiled kernels: the generator and cache (``compiled``), and the templates of the
model-independent integrators (``_integrators.py``) and shooting kernel (``_shooting.py``),
read as text and compiled once in the kernel cache, never imported as modules."""
