"""The CAD bridge: symgeom geometry to and from OpenCASCADE (issue 14), an optional extra
(``pip install "symgeom[cad]"`` installs ``cadquery-ocp-novtk``, OCCT 8's binding without the VTK viewer, which a
file bridge does not need).

Modules (each imports OCP only inside its functions; importing this package does not need the extra):

* :mod:`~symgeom.cad.require`: the "extra not installed" check;
* :mod:`~symgeom.cad.occ`: Bezier/B-spline curves and surfaces to ``Geom_`` objects;
* :mod:`~symgeom.cad.shape`: faces, sewing, free boundary wires;
* :mod:`~symgeom.cad.files`: STEP/IGES/BREP writing and reading, units, schema;
* :mod:`~symgeom.cad.mesh`: STL/OBJ/glTF tessellation;
* :mod:`~symgeom.cad.exporting`: the ``symgeom export`` pipeline;
* :mod:`~symgeom.cad.rationals`: doubles to simplest rationals;
* :mod:`~symgeom.cad.measure`: the rolling-ball condition measured on OCCT faces (ball-centre error);
* :mod:`~symgeom.cad.reading`: OCCT faces and edges back to exact symgeom JSON (``symgeom import``).

>>> from symgeom.cad import require_ocp
>>> require_ocp("import")
"""

from symgeom.cad.require import INSTALL_HINT, MissingExtraError, require_ocp

__all__ = ["INSTALL_HINT", "MissingExtraError", "require_ocp"]
