"""One chunk of the growing cloud as a raw VTK actor over a preallocated float32 buffer: new
points are shown by extending the vertex list, the buffer is shared with VTK (no copy) and the
actor is never rebuilt, so a live frame costs little more than drawing it. GUI thread only."""

from __future__ import annotations

import numpy as np
import pyvista as pv
from vtkmodules.util.numpy_support import numpy_to_vtk, numpy_to_vtkIdTypeArray
from vtkmodules.vtkCommonCore import vtkPoints
from vtkmodules.vtkCommonDataModel import vtkCellArray, vtkPolyData
from vtkmodules.vtkRenderingCore import vtkActor, vtkPolyDataMapper


class LiveChunkActor:
    """Draws the first ``n`` points of ``xyz`` coloured by ``values`` (both preallocated)."""

    def __init__(self, xyz: np.ndarray, values: np.ndarray, cmap: str, clim: tuple[float, float]):
        self._xyz = xyz
        self._values = values
        self.points = vtkPoints()
        self.points.SetData(numpy_to_vtk(xyz, deep=False))
        self.scalars = numpy_to_vtk(values, deep=False)
        self.scalars.SetName("value")
        self.cells = vtkCellArray()
        self.poly = vtkPolyData()
        self.poly.SetPoints(self.points)
        self.poly.SetVerts(self.cells)
        self.poly.GetPointData().SetScalars(self.scalars)
        lut = pv.LookupTable(cmap=cmap)
        lut.scalar_range = clim
        self.mapper = vtkPolyDataMapper()
        self.mapper.SetInputData(self.poly)
        self.mapper.SetLookupTable(lut)
        self.mapper.SetScalarRange(*clim)
        self.mapper.SetScalarModeToUsePointData()
        self.mapper.ScalarVisibilityOn()
        self.actor = vtkActor()
        self.actor.SetMapper(self.mapper)
        self.actor.GetProperty().SetPointSize(2)
        self.actor.PickableOff()
        self.n = 0

    def show(self, n: int) -> None:
        """Draw the first ``n`` points (their coordinates and values already in the buffers)."""
        if n == self.n:
            return
        ids = np.arange(n, dtype=np.int64)
        offsets = np.arange(n + 1, dtype=np.int64)
        self.cells.SetData(
            numpy_to_vtkIdTypeArray(offsets, deep=True), numpy_to_vtkIdTypeArray(ids, deep=True)
        )
        self.points.Modified()
        self.scalars.Modified()
        self.cells.Modified()
        self.poly.Modified()
        self.n = n
