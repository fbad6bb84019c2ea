"""Machining and fabrication (Elber 1992, ch. 5): adaptive isocurve toolpaths with a certified scallop height,
gouge-free ball-end tool-centre paths written as G-code, rough cutting by slicing, and the layout of piecewise
ruled approximations onto flat sheets.

>>> import symgeom.machining
>>> symgeom.machining.__name__
'symgeom.machining'
"""
