"""Helpers of tools/plot_figures.py: reading bench documents, writing figures and tables."""
