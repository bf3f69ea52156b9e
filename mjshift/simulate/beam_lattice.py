"""Deprecated module: the bond graph is :mod:`mjshift.structure.bonds` (``Bonds``, ``bonds``); these old names
keep working."""

from mjshift.structure.bonds import NEARBY_HOPS, Bonds, bonds

Lattice = Bonds
lattice = bonds

__all__ = ["NEARBY_HOPS", "Lattice", "lattice"]
