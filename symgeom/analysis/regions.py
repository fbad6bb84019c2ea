"""Regions of a parameter domain: connected unions of certified cells with one label (Elber 1992, sec. 4.2).

Cells of every patch are mapped to the global parameter domain (a Bezier patch: the unit square; a B-spline
surface: its knot cells) and joined into connected regions through shared edges of positive length. A region
carries its label, its exact area, its bounding box, a certified interior sample point and, when asked for, the
indices of the trimming curves (contour polylines) that bound it.
"""

from __future__ import annotations

from collections import defaultdict
from dataclasses import dataclass, field

import numpy as np
from flint import fmpq

from symgeom.analysis.cells import Cell, classify_cells
from symgeom.bezier.form import BernsteinForm


@dataclass
class DomainCell(Cell):
    """A certified cell in global parameters: the exact rectangle, label and certifying signs, the patch index
    and the cell in the patch's unit square."""

    patch: int
    local: Cell


@dataclass
class Region:
    """A connected region of one label: its cells, exact area, bounding box and an interior point."""

    index: int
    label: str
    cells: list[DomainCell]
    area: fmpq
    box: tuple[fmpq, fmpq, fmpq, fmpq]
    sample: tuple[fmpq, fmpq]
    boundaries: list[int] = field(default_factory=list)
    bounds: dict[str, object] = field(default_factory=dict)

    def to_json(self, with_cells: bool = False) -> dict:
        d = {
            "index": self.index,
            "label": self.label,
            "cells": len(self.cells),
            "area": str(self.area),
            "area_decimal": float(self.area),
            "box": [str(x) for x in self.box],
            "sample": [str(x) for x in self.sample],
            "boundaries": list(self.boundaries),
        }
        if self.bounds:
            d["bounds"] = self.bounds
        if with_cells:
            d["cell_list"] = [[str(c.u0), str(c.u1), str(c.v0), str(c.v1)] for c in self.cells]
        return d


def to_domain(patch: int, domain: tuple[fmpq, fmpq, fmpq, fmpq], cells: list[Cell]) -> list[DomainCell]:
    """Map cells of a patch's unit square to the global rectangle ``domain`` = (u0, u1, v0, v1)."""
    a0, a1, b0, b1 = domain
    du, dv = a1 - a0, b1 - b0
    return [
        DomainCell(a0 + du * c.u0, a0 + du * c.u1, b0 + dv * c.v0, b0 + dv * c.v1, c.label, c.signs, patch, c)
        for c in cells
    ]


def sign_cells(patch: int, domain: tuple, name: str, poly: BernsteinForm, labels: tuple, tol: fmpq) -> list[DomainCell]:
    """The certified cells of one patch labelled by the sign of ``poly``: ``labels`` for +1, -1 and 0."""

    def decide(sign):
        s = sign(name)
        return None if s is None else labels[(1, -1, 0).index(s)]

    return to_domain(patch, domain, classify_cells({name: poly}, decide, tol))


class _DSU:
    def __init__(self, n: int):
        self.p = list(range(n))

    def find(self, x: int) -> int:
        while self.p[x] != x:
            self.p[x] = self.p[self.p[x]]
            x = self.p[x]
        return x

    def union(self, a: int, b: int) -> None:
        ra, rb = self.find(a), self.find(b)
        if ra != rb:
            self.p[rb] = ra


def _adjacent_pairs(cells: list[DomainCell]):
    """Pairs of cells that share an edge segment of positive length."""
    right: dict[fmpq, list[int]] = defaultdict(list)  # cells whose u1 is the key
    left: dict[fmpq, list[int]] = defaultdict(list)  # cells whose u0 is the key
    top: dict[fmpq, list[int]] = defaultdict(list)
    bottom: dict[fmpq, list[int]] = defaultdict(list)
    for i, c in enumerate(cells):
        right[c.u1].append(i)
        left[c.u0].append(i)
        top[c.v1].append(i)
        bottom[c.v0].append(i)
    for key, lst in right.items():
        others = left.get(key)
        if others:
            yield from _overlaps(cells, lst, others, lambda c: (c.v0, c.v1))
    for key, lst in top.items():
        others = bottom.get(key)
        if others:
            yield from _overlaps(cells, lst, others, lambda c: (c.u0, c.u1))


def _overlaps(cells, a_idx, b_idx, span):
    a = sorted(a_idx, key=lambda i: span(cells[i])[0])
    b = sorted(b_idx, key=lambda i: span(cells[i])[0])
    j = 0
    for i in a:
        lo, hi = span(cells[i])
        while j < len(b) and span(cells[b[j]])[1] <= lo:
            j += 1
        k = j
        while k < len(b) and span(cells[b[k]])[0] < hi:
            blo, bhi = span(cells[b[k]])
            if min(hi, bhi) > max(lo, blo):
                yield i, b[k]
            k += 1


def assemble_regions(
    cells: list[DomainCell], skip: tuple[str, ...] = ("boundary",), separate_patches: bool = False
) -> list[Region]:
    """Connected components of equally labelled cells (labels in ``skip`` form no regions); with
    ``separate_patches`` cells of different patches are never joined (independent patches, each over its own
    unit square).

    >>> half = fmpq(1, 2)
    >>> cells = to_domain(0, (0, 1, 0, 2), [Cell(0, half, 0, 1, "a", {}), Cell(half, 1, 0, 1, "a", {})])
    >>> [(r.label, r.area, r.box) for r in assemble_regions(cells)]
    [('a', 2, (0, 1, 0, 2))]
    """
    dsu = _DSU(len(cells))
    for i, j in _adjacent_pairs(cells):
        if separate_patches and cells[i].patch != cells[j].patch:
            continue
        if cells[i].label == cells[j].label and cells[i].label not in skip:
            dsu.union(i, j)
    groups: dict[int, list[int]] = defaultdict(list)
    for i, c in enumerate(cells):
        if c.label not in skip:
            groups[dsu.find(i)].append(i)
    regions = []
    for members in groups.values():
        cs = [cells[i] for i in members]
        area = sum((c.area for c in cs), fmpq(0))
        box = (min(c.u0 for c in cs), max(c.u1 for c in cs), min(c.v0 for c in cs), max(c.v1 for c in cs))
        big = max(cs, key=lambda c: c.area)
        regions.append(Region(0, cs[0].label, cs, area, box, ((big.u0 + big.u1) / 2, (big.v0 + big.v1) / 2)))
    regions.sort(key=lambda r: (-r.area, r.box))
    for k, r in enumerate(regions):
        r.index = k
    return regions


class CellLocator:
    """Point location among domain cells (a bucket grid over the domain)."""

    def __init__(self, cells: list[DomainCell], domain: tuple[float, float, float, float], buckets: int = 64):
        self.cells = cells
        self.u0, self.u1, self.v0, self.v1 = domain
        self.n = buckets
        self.grid: dict[tuple[int, int], list[int]] = defaultdict(list)
        for i, c in enumerate(cells):
            a, b = self._bucket(float(c.u0), float(c.v0))
            e, f = self._bucket(float(c.u1), float(c.v1))
            for x in range(a, e + 1):
                for y in range(b, f + 1):
                    self.grid[(x, y)].append(i)

    def _bucket(self, u: float, v: float) -> tuple[int, int]:
        x = int((u - self.u0) / max(self.u1 - self.u0, 1e-300) * self.n)
        y = int((v - self.v0) / max(self.v1 - self.v0, 1e-300) * self.n)
        return min(max(x, 0), self.n - 1), min(max(y, 0), self.n - 1)

    def locate(self, u: float, v: float) -> int | None:
        for i in self.grid.get(self._bucket(u, v), []):
            c = self.cells[i]
            if float(c.u0) <= u <= float(c.u1) and float(c.v0) <= v <= float(c.v1):
                return i
        return None


def attach_boundaries(
    regions: list[Region],
    cells: list[DomainCell],
    polylines: list[np.ndarray],
    domain: tuple,
    step: float,
    patch_of: list[int] | None = None,
) -> None:
    """Record, for every region, the polylines that pass next to it (probing both sides of each segment).

    ``patch_of[k]``: the patch of polyline k when patches are independent (each over its own unit square)."""
    index_of = {}
    for r in regions:
        for c in r.cells:
            index_of[id(c)] = r.index
    locators: dict[int | None, CellLocator] = {}
    for k, pl in enumerate(polylines):
        key = None if patch_of is None else patch_of[k]
        if key not in locators:
            sub = cells if key is None else [c for c in cells if c.patch == key]
            locators[key] = CellLocator(sub, tuple(float(x) for x in domain))
        loc = locators[key]
        cells_k = loc.cells
        touched = set()
        for a, b in zip(pl[:-1], pl[1:]):
            m = (a + b) / 2
            d = b - a
            nrm = np.hypot(d[0], d[1])
            if nrm == 0:
                continue
            nvec = np.array([-d[1], d[0]]) / nrm
            for s in (1, -1):
                for mult in (1, 2, 4):
                    p = m + s * mult * step * nvec
                    i = loc.locate(float(p[0]), float(p[1]))
                    if i is not None and id(cells_k[i]) in index_of:
                        touched.add(index_of[id(cells_k[i])])
                        break
        for ridx in sorted(touched):
            regions[ridx].boundaries.append(k)


__all__ = ["CellLocator", "DomainCell", "Region", "assemble_regions", "attach_boundaries", "sign_cells", "to_domain"]
