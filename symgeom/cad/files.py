"""CAD files written and read with OCCT: STEP (AP214 or AP242), IGES, BREP (issue 14, item 6).

Units: symgeom coordinates are taken in the chosen unit (``mm``, ``m``, ``in``); STEP gets
``xstep.cascade.unit`` = ``write.step.unit`` = that unit (the file says so and stores the numbers as they are),
IGES the unit flag of ``IGESControl_Writer(unit, 1)`` (BRep mode, faces) and the model's cascade unit (so the
numbers are not rescaled from mm), BREP has no units. The STEP schema is ``write.step.schema`` = ``AP214IS``
(default) or ``AP242DIS``. Reals are printed with 17 significant digits (``%.16E``), so every double of the shape
is in the file exactly (OCCT's writers keep 9 to 13 digits by default). Files are written to a temporary file in
the target folder and renamed, so a failed write leaves nothing behind. OCCT's banners go to file descriptor 1;
:func:`quiet` sends them to /dev/null so that a command's stdout holds its report only.

>>> import pathlib, tempfile
>>> from OCP.BRepPrimAPI import BRepPrimAPI_MakeBox
>>> d = pathlib.Path(tempfile.mkdtemp())
>>> write_shape(BRepPrimAPI_MakeBox(1.0, 2.0, 3.0).Shape(), d / "box.step", "step")
'step'
>>> "SI_UNIT(.MILLI.,.METRE.)" in (d / "box.step").read_text(), format_of(d / "b.IGS")
(True, 'iges')
"""

from __future__ import annotations

import contextlib
import os
import sys
from collections.abc import Iterator
from pathlib import Path
from typing import Any

from symgeom.errors import InputError
from symgeom.io import atomic_path

EXTENSIONS = {
    ".step": "step",
    ".stp": "step",
    ".iges": "iges",
    ".igs": "iges",
    ".brep": "brep",
    ".stl": "stl",
    ".obj": "obj",
    ".gltf": "gltf",
    ".glb": "glb",
}
FORMATS = ("step", "iges", "brep", "stl", "obj", "gltf", "glb")
SHAPE_FORMATS = ("step", "iges", "brep")
UNITS = {"mm": ("MM", "MM", 1e-3), "m": ("M", "M", 1.0), "in": ("INCH", "IN", 0.0254)}
SCHEMAS = {"ap214": "AP214IS", "ap242": "AP242DIS"}
REAL_FORMAT = "%.16E"  # 17 significant digits: every double is written exactly (OCCT's default keeps 12 or 13)


def format_of(path: Any, given: str | None = None, option: str = "-o", allowed: tuple = FORMATS) -> str:
    """The file format: ``given`` (``--format``) if set, else from the extension of ``path``; one of
    ``allowed``."""
    if given is not None:
        if given not in allowed:
            raise InputError(f"--format: {given!r:.40} is not one of {', '.join(allowed)}")
        return given
    ext = Path(str(path)).suffix.lower()
    if EXTENSIONS.get(ext) not in allowed:
        exts = ", ".join(e for e, f in EXTENSIONS.items() if f in allowed)
        raise InputError(
            f"{option} {path}: cannot tell the format from the extension {ext or '(none)'!r}; use one of "
            f"{exts} or --format"
        )
    return EXTENSIONS[ext]


def unit_of(name: str) -> str:
    """Check a ``--units`` value."""
    if name not in UNITS:
        raise InputError(f"--units: {name!r:.40} is not one of {', '.join(UNITS)}")
    return name


@contextlib.contextmanager
def quiet() -> Iterator[None]:
    """Send what OCCT prints on file descriptor 1 (and 2) to /dev/null while the block runs."""
    sys.stdout.flush()
    sys.stderr.flush()
    saved = [os.dup(1), os.dup(2)]
    null = os.open(os.devnull, os.O_WRONLY)
    try:
        os.dup2(null, 1)
        os.dup2(null, 2)
        yield
    finally:
        os.dup2(saved[0], 1)
        os.dup2(saved[1], 2)
        for fd in (*saved, null):
            os.close(fd)


def step_statics(units: str, schema: str | None = None) -> None:
    """OCCT's STEP translator set up for ``units`` (and ``schema`` when writing): the statics every STEP reader and
    writer of symgeom uses (:func:`read_shape`, :func:`write_shape`, the XDE documents of ``symgeom fillet``)."""
    from OCP.Interface import Interface_Static
    from OCP.STEPControl import STEPControl_Controller

    STEPControl_Controller.Init_s()
    unit = UNITS[unit_of(units)][0]
    Interface_Static.SetCVal_s("xstep.cascade.unit", unit)
    Interface_Static.SetCVal_s("write.step.unit", unit)
    # the product's name (OCCT's default numbers the translator's runs in this process, so files would differ)
    Interface_Static.SetCVal_s("write.step.product.name", "symgeom export")
    if schema is not None:
        if schema not in SCHEMAS:
            raise InputError(f"--schema: {schema!r:.40} is not one of {', '.join(SCHEMAS)}")
        Interface_Static.SetCVal_s("write.step.schema", SCHEMAS[schema])


def iges_statics(units: str) -> None:
    """OCCT's IGES translator set up for ``units`` (reading and writing)."""
    from OCP.IGESControl import IGESControl_Controller
    from OCP.Interface import Interface_Static

    IGESControl_Controller.Init_s()
    Interface_Static.SetCVal_s("xstep.cascade.unit", UNITS[unit_of(units)][0])
    Interface_Static.SetCVal_s("write.iges.unit", UNITS[unit_of(units)][1])


def print_to(writer: Any, tmp: Path, path: Any) -> None:
    """Print an OCCT STEP or IGES writer (``StepData_StepWriter``, ``IGESData_IGESWriter``) into ``tmp``."""
    import io

    buf = io.BytesIO()
    if not writer.Print(buf):
        raise InputError(f"{path}: OCCT could not write the file")
    tmp.write_bytes(buf.getvalue())


def write_shape(shape: Any, path: Any, fmt: str, units: str = "mm", schema: str = "ap214") -> str:
    """Write a shape as STEP (``STEPControl_Writer``, as is), IGES (``IGESControl_Writer``, BRep mode) or BREP
    (``BRepTools::Write``); returns the format. STEP and IGES are printed by ``StepData_StepWriter`` /
    ``IGESData_IGESWriter`` with the real format ``%.16E``, so the file holds the doubles exactly."""
    p = Path(path)
    with atomic_path(p) as tmp, quiet():
        if fmt == "step":
            from OCP.IFSelect import IFSelect_RetDone
            from OCP.STEPControl import STEPControl_AsIs, STEPControl_Writer
            from OCP.StepData import StepData_StepWriter

            step_statics(units, schema)
            w = STEPControl_Writer()
            if w.Transfer(shape, STEPControl_AsIs) != IFSelect_RetDone:
                raise InputError(f"{path}: OCCT could not translate the shape to STEP")
            sw = StepData_StepWriter(w.Model())
            sw.FloatWriter().SetFormat(REAL_FORMAT)
            sw.SendModel(w.WS().Protocol())
            print_to(sw, tmp, path)
        elif fmt == "iges":
            from OCP.IGESControl import IGESControl_Writer
            from OCP.IGESData import IGESData_IGESWriter
            from OCP.IGESSelect import IGESSelect_WorkLibrary

            iges_statics(units)
            w = IGESControl_Writer(UNITS[unit_of(units)][1], 1)
            gs = w.Model().GlobalSection()
            gs.SetCascadeUnit(UNITS[units][2] * 1000.0)  # the shape's unit, in mm: numbers are written as given
            w.Model().SetGlobalSection(gs)
            if not w.AddShape(shape):
                raise InputError(f"{path}: OCCT could not translate the shape to IGES")
            w.ComputeModel()
            iw = IGESData_IGESWriter(w.Model())
            iw.FloatWriter().SetFormat(REAL_FORMAT)
            iw.SendModel(IGESSelect_WorkLibrary.DefineProtocol_s())
            print_to(iw, tmp, path)
        elif fmt == "brep":
            from OCP.BRepTools import BRepTools

            if not BRepTools.Write_s(shape, str(tmp)):
                raise InputError(f"{path}: OCCT could not write the BREP file")
        else:
            raise InputError(f"{fmt!r} is not a shape format ({', '.join(SHAPE_FORMATS)})")
    return fmt


def read_shape(path: Any, fmt: str | None = None, units: str = "mm") -> Any:
    """Read a STEP, IGES or BREP file into one ``TopoDS_Shape`` (coordinates converted to ``units``)."""
    p = Path(str(path))
    try:
        is_file = p.is_file()
    except OSError as err:  # e.g. a name too long for the file system
        raise InputError(f"--input {str(path)!r:.60}: {err.strerror or err}") from None
    if not is_file:
        raise InputError(f"--input {path}: no such file")
    fmt = format_of(p, fmt, "--input", SHAPE_FORMATS)
    with quiet():
        if fmt == "brep":
            from OCP.BRep import BRep_Builder
            from OCP.BRepTools import BRepTools
            from OCP.TopoDS import TopoDS_Shape

            shape = TopoDS_Shape()
            ok = BRepTools.Read_s(shape, str(p), BRep_Builder())
        else:
            from OCP.IFSelect import IFSelect_RetDone

            if fmt == "step":
                from OCP.STEPControl import STEPControl_Reader

                step_statics(units)
                reader = STEPControl_Reader()
            else:
                from OCP.IGESControl import IGESControl_Reader

                iges_statics(units)
                reader = IGESControl_Reader()
            ok = reader.ReadFile(str(p)) == IFSelect_RetDone
            if ok:
                reader.TransferRoots()
                shape = reader.OneShape()
    if not ok or shape is None or shape.IsNull():
        raise InputError(f"--input {path}: OCCT could not read it as a {fmt.upper()} file")
    return shape


__all__ = [
    "EXTENSIONS",
    "FORMATS",
    "SCHEMAS",
    "SHAPE_FORMATS",
    "UNITS",
    "format_of",
    "iges_statics",
    "print_to",
    "quiet",
    "read_shape",
    "step_statics",
    "unit_of",
    "write_shape",
]
