"""The ``symgeom`` command: one module per verb (``COMMAND``, ``add_parser``, ``run``, registered with its help line
in :data:`symgeom.cli.main.COMMANDS`), the shared option readers and writer in :mod:`symgeom.cli._common`, and the
one error path in :mod:`symgeom.cli.main`. A command line imports only its verb's module, and that module imports
its work inside ``run``: ``symgeom --help`` and the light verbs never import sympy.

>>> from symgeom.cli.main import main
>>> main(["isotropic", "classify", "--quadric", "x**2 + y**2 - z"])  # doctest: +ELLIPSIS
input:      x**2 + y**2 - z = 0
class:      #19 vertical elliptic paraboloid ...
0
"""
