"""symgeom: exact symbolic computation for computer-aided geometric design.

Layers (imports flow downward only, enforced by ``lint-imports``): entry points (cli, bench, verify) > bridges
(codegen) > constructions (canal_geometry, numeric, blends, canal) > geometries (isotropic, analysis, laguerre) >
representations (io, bspline, bezier) > exact core (exact, errors). See ARCHITECTURE.md.

>>> from symgeom.exact import exact
>>> exact("(5 + 2*sqrt(2))/3") ** 2
20*sqrt(2)/9 + 11/3
"""

__version__ = "0.1.0"
