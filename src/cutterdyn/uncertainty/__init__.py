"""How robust each verdict is to what the paper leaves out: sampled parameters, verdict
probabilities and global sensitivity.

Modules
-------
sampling
    Distributions of the unstated parameters and the scrambled Sobol' design (SALib's, on
    ``scipy.stats.qmc``).
measures
    The cheap measures of one sample: the Hopf points R0*(Kc), ω0, l1, the Kn threshold, the
    critical temperature.
analysis
    Samples in chunks, their verdicts, the verdict probabilities and the Sobol' indices.
"""
