"""Times VTK's vtkFixedPointVolumeRayCastMapper on erp's paper scene, for comparison with
`erp bench`. Run through scripts/vtk_compare.sh (Debian python3-vtk9 under xvfb-run)."""
import sys
import time

import vtk


def main(raw_path, size, frames, out_png):
    reader = vtk.vtkImageReader()
    reader.SetFileName(raw_path)
    reader.SetDataScalarTypeToUnsignedChar()
    reader.SetFileDimensionality(3)
    reader.SetDataExtent(0, size - 1, 0, size - 1, 0, size - 1)
    reader.SetDataSpacing(1, 1, 1)
    reader.Update()

    # The same piecewise-linear transfer function as erp's "checker" preset.
    floor, wall = 110.0, 250.0
    mid = 0.5 * (floor + wall)
    colour = vtk.vtkColorTransferFunction()
    opacity = vtk.vtkPiecewiseFunction()
    for value, rgb, alpha in [(0, (0, 0, 0), 0), (0.6 * floor, (0.1, 0.2, 0.9), 0),
                              (0.9 * floor, (0.1, 0.2, 0.9), 1), (mid - 12.75, (0.1, 0.2, 0.9), 1),
                              (mid + 12.75, (1, 1, 1), 1), (255, (1, 1, 1), 1)]:
        colour.AddRGBPoint(value, *rgb)
        opacity.AddPoint(value, alpha)
    prop = vtk.vtkVolumeProperty()
    prop.SetColor(colour)
    prop.SetScalarOpacity(opacity)
    prop.SetInterpolationTypeToLinear()
    prop.ShadeOn()
    prop.SetAmbient(0.25)
    prop.SetDiffuse(0.7)
    prop.SetSpecular(0.3)
    prop.SetSpecularPower(24)

    mapper = vtk.vtkFixedPointVolumeRayCastMapper()
    mapper.SetInputConnection(reader.GetOutputPort())
    mapper.SetSampleDistance(1.0)
    mapper.AutoAdjustSampleDistancesOff()
    volume = vtk.vtkVolume()
    volume.SetMapper(mapper)
    volume.SetProperty(prop)

    renderer = vtk.vtkRenderer()
    renderer.AddVolume(volume)
    camera = renderer.GetActiveCamera()
    c = size / 2.0
    camera.SetPosition(c, c, -size / 4.0)
    camera.SetFocalPoint(c, c, c)
    camera.SetViewUp(0, -1, 0)
    camera.SetViewAngle(127)
    renderer.ResetCameraClippingRange()
    window = vtk.vtkRenderWindow()
    window.SetOffScreenRendering(1)
    window.AddRenderer(renderer)
    window.SetSize(512, 512)

    window.Render()  # first frame builds the mapper's tables
    times = []
    for i in range(frames):
        camera.Azimuth(0.0)
        volume.Modified()
        start = time.perf_counter()
        window.Render()
        times.append(time.perf_counter() - start)
    best = min(times)
    print("vtkFixedPointVolumeRayCastMapper checker:%d 512x512 best of %d: %.1f ms/frame"
          % (size, frames, best * 1e3))
    if out_png:
        grab = vtk.vtkWindowToImageFilter()
        grab.SetInput(window)
        writer = vtk.vtkPNGWriter()
        writer.SetFileName(out_png)
        writer.SetInputConnection(grab.GetOutputPort())
        writer.Write()
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1], int(sys.argv[2]), int(sys.argv[3]),
                  sys.argv[4] if len(sys.argv) > 4 else ""))
