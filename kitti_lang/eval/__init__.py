"""Evaluation: the Table VI perturbation sweep, the Tables IV/V route benchmark, and their reports."""
