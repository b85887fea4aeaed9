# The PROM generator and the accuracy summary.
