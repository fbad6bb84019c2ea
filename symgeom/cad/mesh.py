"""Triangle meshes of a shape: STL (binary), OBJ, glTF 2.0 (``.gltf`` with an embedded buffer, or ``.glb``)
(issue 14, item 6).

The shape is tessellated with ``BRepMesh_IncrementalMesh(shape, deflection, False, 0.5, True)`` (absolute chordal
deviation in model units, angular deflection 0.5 rad, in parallel); the triangles of each face are read from
``BRep_Tool::Triangulation`` with the face's location applied and reversed when the face is ``TopAbs_REVERSED``, so
all triangles follow the faces' orientation. Equal nodes of neighbouring faces (the sewn edges are discretized once)
are merged, and triangles that are degenerate in the numbers actually written (float32 for STL and glTF: repeated
vertices, or area below 1e-12 of the squared longest edge) are dropped and counted. glTF is written in metres, as its
specification requires (``scale``: metres per model unit), with a node rotation taking CAD's +Z up to glTF's +Y
up (the positions themselves stay in model axes); STL and OBJ keep model units.

>>> import pathlib, tempfile
>>> from OCP.BRepPrimAPI import BRepPrimAPI_MakeBox
>>> m = triangulate(BRepPrimAPI_MakeBox(1.0, 2.0, 3.0).Shape(), 0.01)
>>> len(m.triangles), len(m.vertices)
(12, 8)
>>> d = pathlib.Path(tempfile.mkdtemp())
>>> write_mesh(m, d / "box.stl", "stl")["triangles"], (d / "box.stl").stat().st_size
(12, 684)
"""

from __future__ import annotations

import base64
import json
import struct
from dataclasses import dataclass
from pathlib import Path
from typing import Any

import numpy as np

from symgeom.errors import InputError

ANGULAR_DEFLECTION = 0.5
MESH_FORMATS = ("stl", "obj", "gltf", "glb")


@dataclass
class Mesh:
    """Merged vertices (n, 3) float64 in model units and triangles (m, 3) int, counter-clockwise seen from the
    side the face normals point to."""

    vertices: np.ndarray
    triangles: np.ndarray
    deflection: float
    dropped: int = 0


def bounding_diagonal(shape: Any) -> float:
    """The diagonal of the shape's bounding box (``BRepBndLib::Add``, without enlargement)."""
    from OCP.Bnd import Bnd_Box
    from OCP.BRepBndLib import BRepBndLib

    box = Bnd_Box()
    BRepBndLib.Add_s(shape, box, False)
    if box.IsVoid():
        return 0.0
    return box.CornerMin().Distance(box.CornerMax())


def triangulate(shape: Any, deflection: float, angular: float = ANGULAR_DEFLECTION) -> Mesh:
    """Tessellate ``shape`` and collect its triangles (see the module docstring)."""
    from OCP.BRep import BRep_Tool
    from OCP.BRepMesh import BRepMesh_IncrementalMesh
    from OCP.TopAbs import TopAbs_FACE, TopAbs_REVERSED
    from OCP.TopExp import TopExp_Explorer
    from OCP.TopLoc import TopLoc_Location
    from OCP.TopoDS import TopoDS

    if not (deflection > 0 and np.isfinite(deflection)):
        raise InputError(f"--deflection: must be a positive number, got {deflection}")
    BRepMesh_IncrementalMesh(shape, deflection, False, angular, True)
    index: dict[tuple[float, float, float], int] = {}
    verts: list[tuple[float, float, float]] = []
    tris: list[tuple[int, int, int]] = []
    ex = TopExp_Explorer(shape, TopAbs_FACE)
    while ex.More():
        face = TopoDS.Face(ex.Current())
        ex.Next()
        loc = TopLoc_Location()
        tri = BRep_Tool.Triangulation_s(face, loc)
        if tri is None:
            raise InputError("OCCT could not tessellate a face (try a larger --deflection)")
        trsf = loc.Transformation()
        ids = []
        for i in range(1, tri.NbNodes() + 1):
            p = tri.Node(i).Transformed(trsf)
            key = (p.X(), p.Y(), p.Z())
            if key not in index:
                index[key] = len(verts)
                verts.append(key)
            ids.append(index[key])
        rev = face.Orientation() == TopAbs_REVERSED
        for k in range(1, tri.NbTriangles() + 1):
            a, b, c = tri.Triangle(k).Get()
            t = (ids[a - 1], ids[c - 1], ids[b - 1]) if rev else (ids[a - 1], ids[b - 1], ids[c - 1])
            tris.append(t)
    return Mesh(np.array(verts, dtype=float).reshape(-1, 3), np.array(tris, dtype=np.int64).reshape(-1, 3), deflection)


def nondegenerate(points: np.ndarray, triangles: np.ndarray) -> np.ndarray:
    """The mask of triangles with three distinct vertices and area above 1e-12 of the squared longest edge,
    computed from ``points`` as they will be written."""
    if len(triangles) == 0:
        return np.zeros(0, dtype=bool)
    p = points.astype(np.float64)
    a, b, c = p[triangles[:, 0]], p[triangles[:, 1]], p[triangles[:, 2]]
    same = (np.all(a == b, axis=1)) | (np.all(b == c, axis=1)) | (np.all(a == c, axis=1))
    cr = np.linalg.norm(np.cross(b - a, c - a), axis=1)
    longest = np.max(np.stack([np.sum((b - a) ** 2, 1), np.sum((c - b) ** 2, 1), np.sum((a - c) ** 2, 1)]), axis=0)
    return ~same & (cr > 1e-12 * longest)


def vertex_normals(points: np.ndarray, triangles: np.ndarray) -> np.ndarray:
    """Area-weighted unit vertex normals (following the triangles' orientation)."""
    p = points.astype(np.float64)
    n = np.zeros_like(p)
    fn = np.cross(p[triangles[:, 1]] - p[triangles[:, 0]], p[triangles[:, 2]] - p[triangles[:, 0]])
    for k in range(3):
        np.add.at(n, triangles[:, k], fn)
    ln = np.linalg.norm(n, axis=1)
    ln[ln == 0] = 1.0
    return n / ln[:, None]


def _compact(points: np.ndarray, triangles: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    used = np.unique(triangles)
    remap = np.full(len(points), -1, dtype=np.int64)
    remap[used] = np.arange(len(used))
    return points[used], remap[triangles]


def _stl(points: np.ndarray, tris: np.ndarray) -> bytes:
    p = points.astype(np.float32)
    fn = np.cross(p[tris[:, 1]].astype(float) - p[tris[:, 0]], p[tris[:, 2]].astype(float) - p[tris[:, 0]])
    fn /= np.linalg.norm(fn, axis=1)[:, None]
    rec = np.zeros(len(tris), dtype=[("n", "<f4", 3), ("v", "<f4", (3, 3)), ("a", "<u2")])
    rec["n"] = fn
    rec["v"] = p[tris]
    header = b"symgeom binary STL (model units)".ljust(80, b" ")
    return header + struct.pack("<I", len(tris)) + rec.tobytes()


def _obj(points: np.ndarray, tris: np.ndarray) -> bytes:
    nrm = vertex_normals(points, tris)
    lines = ["# symgeom OBJ (model units)"]
    lines += [f"v {x!r} {y!r} {z!r}" for x, y, z in points.tolist()]
    lines += [f"vn {x:.9g} {y:.9g} {z:.9g}" for x, y, z in nrm.tolist()]
    lines += [f"f {a}//{a} {b}//{b} {c}//{c}" for a, b, c in (tris + 1).tolist()]
    return ("\n".join(lines) + "\n").encode()


def _gltf(points: np.ndarray, tris: np.ndarray, binary: bool) -> bytes:
    pos = points.astype("<f4")
    nrm = vertex_normals(pos, tris).astype("<f4")
    idx = tris.astype("<u4").ravel()
    blobs = [pos.tobytes(), nrm.tobytes(), idx.tobytes()]
    offsets = [0, len(blobs[0]), len(blobs[0]) + len(blobs[1])]
    data = b"".join(blobs)
    doc: dict = {
        "asset": {"version": "2.0", "generator": "symgeom"},
        "scene": 0,
        "scenes": [{"nodes": [0]}],
        "nodes": [{"mesh": 0, "rotation": [-(0.5**0.5), 0.0, 0.0, 0.5**0.5]}],  # CAD's +Z up -> glTF's +Y up
        "meshes": [{"primitives": [{"attributes": {"POSITION": 0, "NORMAL": 1}, "indices": 2, "mode": 4}]}],
        "buffers": [{"byteLength": len(data)}],
        "bufferViews": [
            {"buffer": 0, "byteOffset": offsets[0], "byteLength": len(blobs[0]), "target": 34962},
            {"buffer": 0, "byteOffset": offsets[1], "byteLength": len(blobs[1]), "target": 34962},
            {"buffer": 0, "byteOffset": offsets[2], "byteLength": len(blobs[2]), "target": 34963},
        ],
        "accessors": [
            {
                "bufferView": 0,
                "componentType": 5126,
                "count": len(pos),
                "type": "VEC3",
                "min": [float(x) for x in pos.min(axis=0)],
                "max": [float(x) for x in pos.max(axis=0)],
            },
            {"bufferView": 1, "componentType": 5126, "count": len(nrm), "type": "VEC3"},
            {"bufferView": 2, "componentType": 5125, "count": len(idx), "type": "SCALAR"},
        ],
    }
    if not binary:
        doc["buffers"][0]["uri"] = "data:application/octet-stream;base64," + base64.b64encode(data).decode()
        return (json.dumps(doc) + "\n").encode()
    js = json.dumps(doc).encode()
    js += b" " * (-len(js) % 4)
    data += b"\0" * (-len(data) % 4)
    chunks = struct.pack("<II", len(js), 0x4E4F534A) + js + struct.pack("<II", len(data), 0x004E4942) + data
    return struct.pack("<III", 0x46546C67, 2, 12 + len(chunks)) + chunks


def write_mesh(mesh: Mesh, path: Any, fmt: str, scale: float = 1.0) -> dict:
    """Write ``mesh`` as ``stl``, ``obj``, ``gltf`` or ``glb`` (glTF coordinates multiplied by ``scale``, metres
    per model unit); returns {"triangles", "vertices", "degenerate_dropped"}. The file is written atomically."""
    from symgeom.io import atomic_path

    if fmt not in MESH_FORMATS:
        raise InputError(f"{fmt!r} is not a mesh format ({', '.join(MESH_FORMATS)})")
    pts = mesh.vertices * (scale if fmt in ("gltf", "glb") else 1.0)
    written = pts.astype(np.float32) if fmt != "obj" else pts
    keep = nondegenerate(written, mesh.triangles)
    tris = mesh.triangles[keep]
    if len(tris) == 0:
        raise InputError("the mesh has no non-degenerate triangle (try a smaller --deflection)")
    pts, tris = _compact(pts, tris)
    if fmt == "stl":
        data = _stl(pts, tris)
    elif fmt == "obj":
        data = _obj(pts, tris)
    else:
        data = _gltf(pts, tris, fmt == "glb")
    with atomic_path(Path(path)) as tmp:
        tmp.write_bytes(data)
    return {"triangles": len(tris), "vertices": len(pts), "degenerate_dropped": int((~keep).sum())}


__all__ = [
    "ANGULAR_DEFLECTION",
    "MESH_FORMATS",
    "Mesh",
    "bounding_diagonal",
    "nondegenerate",
    "triangulate",
    "vertex_normals",
    "write_mesh",
]
