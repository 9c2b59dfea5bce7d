#!/usr/bin/python3
"""Runs a short gouge-shear experiment and loads every .vtp it wrote with VTK's own XML reader:
the particle files hold one polygon cell per particle with the documented cell arrays, the
contact files one line per contact, all values finite, and every file listed in the .pvd exists.

usage: /usr/bin/python3 check_shear_vtk.py GOUGE_SHEAR WORKDIR
"""
import math
import shutil
import subprocess
import sys
import xml.etree.ElementTree as ET
from pathlib import Path

import vtk
from vtk.util.numpy_support import vtk_to_numpy


def fail(message):
    print(f"check_shear_vtk: {message}", file=sys.stderr)
    sys.exit(1)


def load(path):
    reader = vtk.vtkXMLPolyDataReader()
    reader.SetFileName(str(path))
    reader.Update()
    if reader.GetErrorCode() != 0:
        fail(f"{path}: VTK reader error {reader.GetErrorCode()}")
    return reader.GetOutput()


def check_arrays(path, data, names, n):
    cells = data.GetCellData()
    for name in names:
        array = cells.GetArray(name)
        if array is None:
            fail(f"{path}: no cell array {name}")
        if array.GetNumberOfTuples() != n:
            fail(f"{path}: {name} has {array.GetNumberOfTuples()} tuples, expected {n}")
        values = vtk_to_numpy(array)
        if not all(math.isfinite(float(v)) for v in values.ravel()):
            fail(f"{path}: {name} holds a non-finite value")


def main():
    exe, work = sys.argv[1], Path(sys.argv[2])
    shutil.rmtree(work, ignore_errors=True)
    run = work / "run"
    sets = ["sample.nx=8", "sample.ny=8", "run.shear_rate=1.25e-3", "events.k0_window=0.01",
            "events.min_quiet_gap=0.5", "output.snapshot_every=1000", "output.snapshots_before_events=2",
            "output.timeseries_every=20"]
    for encoding in ("binary", "ascii"):
        out = run / encoding
        args = [exe, "--steps", "3000", "--out", str(out), "--set", f"output.vtk_encoding={encoding}"]
        for s in sets:
            args += ["--set", s]
        result = subprocess.run(args, capture_output=True, text=True)
        if result.returncode != 0:
            fail(f"gouge-shear exited with {result.returncode}: {result.stderr}")
        pvds = list(out.glob("*.pvd"))
        if not (out / "snapshots.pvd").is_file():
            fail(f"{out}: no snapshots.pvd")
        listed = 0
        for pvd in pvds:
            for ds in ET.parse(pvd).getroot().iter("DataSet"):
                listed += 1
                if not (out / ds.get("file")).is_file():
                    fail(f"{pvd}: lists {ds.get('file')}, which does not exist")
        particles = sorted((out / "snapshots").glob("*_particles.vtp"))
        contacts = sorted((out / "snapshots").glob("*_contacts.vtp"))
        if len(particles) < 4 or len(particles) != len(contacts) or listed < 8:
            fail(f"{out}: {len(particles)} particle and {len(contacts)} contact files, {listed} listed")
        for p in particles:
            data = load(p)
            if data.GetNumberOfPolys() != 64 or data.GetNumberOfCells() != 64:
                fail(f"{p}: {data.GetNumberOfPolys()} polygons, expected 64")
            check_arrays(p, data, ["velocity", "angular_velocity", "rotation", "accumulated_rotation", "force",
                                   "kind", "id"], 64)
            area = 0.0
            for c in range(data.GetNumberOfCells()):
                ids = data.GetCell(c).GetPointIds()
                pts = [data.GetPoint(ids.GetId(i)) for i in range(ids.GetNumberOfIds())]
                area += 0.5 * sum(a[0] * b[1] - b[0] * a[1] for a, b in zip(pts, pts[1:] + pts[:1]))
            if abs(area - 64.0) > 1e-6:  # rigid polygons keep the tiling's area (8 x 8 m^2)
                fail(f"{p}: total polygon area {area}, expected 64")
        for c in contacts:
            data = load(c)
            n = data.GetNumberOfLines()
            if n < 64 and "step_0000000000" not in c.name:  # the packed start has no overlap yet
                fail(f"{c}: only {n} contact lines")
            if n == 0:
                continue
            check_arrays(c, data, ["normal_force", "tangential_force", "deformation", "tangential_spring", "sliding",
                                   "particle_i", "particle_j", "normal_strain", "tangential_strain"], n)
            # The strains are delta/|l| and xi/|l|, l the line from one centroid to the other.
            cd = data.GetCellData()
            for name, source in (("normal_strain", "deformation"), ("tangential_strain", "tangential_spring")):
                strain, value = vtk_to_numpy(cd.GetArray(name)), vtk_to_numpy(cd.GetArray(source))
                for k in range(n):
                    ids = data.GetCell(k).GetPointIds()
                    a, b = data.GetPoint(ids.GetId(0)), data.GetPoint(ids.GetId(1))
                    expected = value[k] / math.hypot(b[0] - a[0], b[1] - a[1])
                    if abs(strain[k] - expected) > 1e-12 * max(abs(expected), 1e-12):
                        fail(f"{c}: {name}[{k}] = {strain[k]}, expected {source}/|l| = {expected}")
            if (vtk_to_numpy(data.GetCellData().GetArray("normal_force")) > 0).any():
                fail(f"{c}: a normal force pulls")
    print(f"check_shear_vtk: ok ({work})")


if __name__ == "__main__":
    main()
