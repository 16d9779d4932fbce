"""Renders the last frame of a run to a PNG with ParaView, without a window:

    pvbatch docs/paraview_last_frame.py run.xdmf last-frame.png [width height] [time]

time: the frame at or just before that time (s) instead of the last one.

The discs as circles of their radius coloured by speed |v|, the pore-springs as lines: intact
ones light grey, cracked by tension red, by shear blue. A pore-spring longer than four of the
largest disc diameters is left out: once a crack has opened that far, its discs have parted and
a line between them would cross the picture (a collapsed structure, or a disc thrown out). Reads run.xdmf with Xdmf3ReaderT, which
keeps the two grids as two blocks (Xdmf3ReaderS makes them two pieces of one dataset;
docs/output.md, "run.xdmf in ParaView"). Checked with ParaView 5.11 (Debian 12: apt-get install
paraview xvfb; on a machine without a display: xvfb-run -a pvbatch ...).
"""
import os
import sys

from paraview.simple import (CellSize, ColorBy, CreateView, ExtractBlock, GetColorTransferFunction,
                             GetScalarBar, Render, SaveScreenshot, Show, Threshold, Xdmf3ReaderT)

if len(sys.argv) < 3:
    sys.exit(__doc__)
xdmf, png = os.path.abspath(sys.argv[1]), sys.argv[2]
size = [int(sys.argv[3]), int(sys.argv[4])] if len(sys.argv) > 4 else [1600, 1000]

reader = Xdmf3ReaderT(FileName=xdmf)
times = list(reader.TimestepValues) if reader.TimestepValues else [0.0]
if len(sys.argv) > 5:
    wanted = float(sys.argv[5])
    times = [t for t in times if t <= wanted] or times[:1]
last = times[-1]

view = CreateView("RenderView")
view.ViewSize = size
view.ViewTime = last
view.OrientationAxesVisibility = 0
view.Background = [1.0, 1.0, 1.0]
try:  # 5.11 chooses the background from a palette unless told not to
    view.UseColorPaletteForBackground = 0
except AttributeError:
    pass

# Block0 is the discs' grid, Block1 the pore-springs' (the order of run.xdmf).
discs = ExtractBlock(Input=reader, Selectors=["/Root/Block0"])
discs.UpdatePipeline(last)
largest = 2.0 * discs.PointData["radius"].GetRange()[1]
all_springs = ExtractBlock(Input=reader, Selectors=["/Root/Block1"])
sized = CellSize(Input=all_springs)
sized.ComputeLength = 1
sized.ComputeArea = 0
sized.ComputeVolume = 0
sized.ComputeVertexCount = 0
springs = Threshold(Input=sized, Scalars=["CELLS", "Length"])
springs.LowerThreshold = 0.0
springs.UpperThreshold = 4.0 * largest
springs.UpdatePipeline(last)
s = Show(springs, view)
ColorBy(s, ("CELLS", "state"))
state_lut = GetColorTransferFunction("state")
state_lut.InterpretValuesAsCategories = 1
s.LookupTable = state_lut
state_lut.Annotations = ["0", "intact", "1", "tension crack", "2", "shear crack"]
state_lut.IndexedColors = [0.85, 0.85, 0.85, 0.85, 0.1, 0.1, 0.1, 0.3, 0.9]
s.LineWidth = 2.0
s.SetScalarBarVisibility(view, True)

d = Show(discs, view)
d.SetRepresentationType("Point Gaussian")
d.ScaleByArray = 1
d.SetScaleArray = ["POINTS", "radius"]
d.GaussianRadius = 1.0
d.UseScaleFunction = 0
d.ShaderPreset = "Plain circle"
ColorBy(d, ("POINTS", "velocity", "Magnitude"))
d.RescaleTransferFunctionToDataRange(True, False)
d.SetScalarBarVisibility(view, True)
bar = GetScalarBar(GetColorTransferFunction("velocity"), view)
bar.Title = "|v| (m/s)  t = %.6g s" % last
bar.ComponentTitle = ""
for b in (bar, GetScalarBar(state_lut, view)):
    b.TitleColor = [0.0, 0.0, 0.0]
    b.LabelColor = [0.0, 0.0, 0.0]

view.InteractionMode = "2D"
view.ResetCamera()
Render(view)
SaveScreenshot(png, view, ImageResolution=size)
print("%s: frame %d of %d, t = %.17g s" % (png, len(times), len(reader.TimestepValues or [0.0]), last))
