#!/usr/bin/env python3
"""Demo: the pre-integration table of a two-spike transfer function, as a PNG.

Each pixel (x, y) is the premultiplied colour of a slab whose front scalar is x and
back scalar is y, composited over black.
"""
import argparse
import os
import sys
import time

import vtk
from preintegration import vtkPreIntegrationTable


def two_spike_property():
    otf = vtk.vtkPiecewiseFunction()
    for s, a in [(0, 0), (70, 0), (80, 0.6), (90, 0), (170, 0), (180, 0.9), (190, 0), (255, 0)]:
        otf.AddPoint(s, a)
    ctf = vtk.vtkColorTransferFunction()
    ctf.AddRGBPoint(0, 0.2, 0.2, 0.2)
    ctf.AddRGBPoint(80, 1.0, 0.5, 0.2)
    ctf.AddRGBPoint(180, 0.9, 0.9, 1.0)
    ctf.AddRGBPoint(255, 1.0, 1.0, 1.0)
    prop = vtk.vtkVolumeProperty()
    prop.SetScalarOpacity(otf)
    prop.SetColor(ctf)
    return prop


def main(argv=None):
    parser = argparse.ArgumentParser(description=__doc__)
    parser.add_argument("--output", default="demo.png")
    parser.add_argument("--sample-distance", type=float, default=4.0)
    args = parser.parse_args(argv)

    table = vtkPreIntegrationTable()
    table.SetVolumeProperty(two_spike_property())
    table.SetSampleDistance(args.sample_distance)
    t0 = time.perf_counter()
    table.Update()
    ms = 1e3 * (time.perf_counter() - t0)

    rgb = vtk.vtkImageExtractComponents()
    rgb.SetInputConnection(table.GetOutputPort())
    rgb.SetComponents(0, 1, 2)
    to8 = vtk.vtkImageShiftScale()
    to8.SetInputConnection(rgb.GetOutputPort())
    to8.SetScale(255.0)
    to8.SetOutputScalarTypeToUnsignedChar()
    to8.ClampOverflowOn()
    writer = vtk.vtkPNGWriter()
    writer.SetInputConnection(to8.GetOutputPort())
    writer.SetFileName(args.output)
    writer.Write()
    dims = table.GetOutput().GetDimensions()
    print("table %dx%d (%s, d=%g) built in %.1f ms" % (
        dims[0], dims[1], table.GetMethodAsString(), args.sample_distance, ms))
    print("wrote %s" % os.path.abspath(args.output))
    return 0


if __name__ == "__main__":
    sys.exit(main())
