"""The ``symgeom`` command: one module per verb (``COMMAND``, ``add_parser``, ``run``), the shared option readers
and writer in :mod:`symgeom.cli._common`, and the one error path in :mod:`symgeom.cli.main`.

>>> from symgeom.cli.main import main
>>> main(["isotropic", "classify", "--quadric", "x**2 + y**2 - z"])  # doctest: +ELLIPSIS
input:      x**2 + y**2 - z = 0
class:      #19 vertical elliptic paraboloid ...
0
"""
