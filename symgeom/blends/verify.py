"""Compatibility: the exact patch verifier lives in :mod:`symgeom.canal.verify`."""

from symgeom.canal.verify import *  # noqa: F403
from symgeom.canal.verify import __all__  # noqa: F401
