"""Symbolic layer (sympy only).

Derives Coleman's equations of motion and characteristic determinant from the
energies.  Nothing here is imported by the numeric layer at run time: the
numeric code in :mod:`coleman._generated` is written by
``python -m coleman.symbolic.generate``.
"""
