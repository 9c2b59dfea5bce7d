"""Loads the .vtp files written by gouge_io_fixture with VTK's own XML reader and checks counts
and values against the closed-form contents. Usage: check_vtk.py FIXTURE OUTDIR"""
import math
import subprocess
import sys
import xml.etree.ElementTree as ET
from pathlib import Path

from vtkmodules.vtkIOXML import vtkXMLPolyDataReader


def read(path):
    reader = vtkXMLPolyDataReader()
    reader.SetFileName(str(path))
    reader.Update()
    if reader.GetErrorCode() != 0:
        sys.exit(f"{path}: VTK reader error {reader.GetErrorCode()}")
    return reader.GetOutput()


def close(a, b, what):
    if abs(a - b) > 1e-12 * max(1.0, abs(b)):
        sys.exit(f"{what}: {a} != {b}")


def array(cells, name, n_components):
    a = cells.GetArray(name)
    if a is None:
        sys.exit(f"missing cell array {name}")
    if a.GetNumberOfComponents() != n_components:
        sys.exit(f"{name}: {a.GetNumberOfComponents()} components, expected {n_components}")
    return a


def check_particles(path):
    poly = read(path)
    n = 7
    if poly.GetNumberOfPolys() != n or poly.GetNumberOfCells() != n:
        sys.exit(f"{path}: {poly.GetNumberOfPolys()} polygons, expected {n}")
    if poly.GetNumberOfPoints() != sum(3 + i % 5 for i in range(n)):
        sys.exit(f"{path}: {poly.GetNumberOfPoints()} points")
    cd = poly.GetCellData()
    for i in range(n):
        cell = poly.GetCell(i)
        nv = 3 + i % 5
        if cell.GetNumberOfPoints() != nv:
            sys.exit(f"{path}: polygon {i} has {cell.GetNumberOfPoints()} vertices, expected {nv}")
        for k in range(nv):
            a = 2 * math.pi * k / nv + 0.1 * i
            x, y, z = poly.GetPoint(cell.GetPointId(k))
            close(x, 2.0 * i + 0.4 * math.cos(a), f"{path} polygon {i} vertex {k} x")
            close(y, 0.5 * i + 0.4 * math.sin(a), f"{path} polygon {i} vertex {k} y")
            close(z, 0.0, "z")
        vx, vy, vz = array(cd, "velocity", 3).GetTuple3(i)
        close(vx, 0.5 * i, "velocity x")
        close(vy, -1.0 * i, "velocity y")
        fx, fy, _ = array(cd, "force", 3).GetTuple3(i)
        close(fx, 1.0 * i, "force x")
        close(fy, 1.0 * i * i, "force y")
        close(array(cd, "angular_velocity", 1).GetValue(i), 0.1 * i, "angular_velocity")
        close(array(cd, "rotation", 1).GetValue(i), 0.01 * i, "rotation")
        close(array(cd, "accumulated_rotation", 1).GetValue(i), -0.2 * i, "accumulated_rotation")
        close(array(cd, "torque", 1).GetValue(i), 3.0 * i, "torque")
        if array(cd, "kind", 1).GetValue(i) != i % 3 or array(cd, "id", 1).GetValue(i) != 100 + i:
            sys.exit(f"{path}: kind/id of cell {i}")


def check_contacts(path):
    poly = read(path)
    m = 5
    if poly.GetNumberOfLines() != m or poly.GetNumberOfPoints() != 2 * m:
        sys.exit(f"{path}: {poly.GetNumberOfLines()} lines, {poly.GetNumberOfPoints()} points")
    cd = poly.GetCellData()
    for k in range(m):
        cell = poly.GetCell(k)
        p0 = poly.GetPoint(cell.GetPointId(0))
        p1 = poly.GetPoint(cell.GetPointId(1))
        close(p0[0], k, "from x"), close(p0[1], 0.0, "from y")
        close(p1[0], k + 0.5, "to x"), close(p1[1], 1.0, "to y")
        nx, ny, _ = array(cd, "normal", 3).GetTuple3(k)
        close(nx, math.cos(k), "normal x"), close(ny, math.sin(k), "normal y")
        px, py, _ = array(cd, "point", 3).GetTuple3(k)
        close(px, k + 0.25, "point x"), close(py, 0.5, "point y")
        close(array(cd, "normal_force", 1).GetValue(k), 10.0 * k + 1.0, "normal_force")
        close(array(cd, "tangential_force", 1).GetValue(k), -1.0 * k, "tangential_force")
        close(array(cd, "deformation", 1).GetValue(k), 1e-3 * k, "deformation")
        close(array(cd, "tangential_spring", 1).GetValue(k), 2e-4 * k, "tangential_spring")
        close(array(cd, "normal_strain", 1).GetValue(k), 1e-3 * k / math.hypot(0.5, 1.0), "normal_strain")
        close(array(cd, "tangential_strain", 1).GetValue(k), 2e-4 * k / math.hypot(0.5, 1.0), "tangential_strain")
        if array(cd, "sliding", 1).GetValue(k) != k % 2:
            sys.exit(f"{path}: sliding of contact {k}")
        if array(cd, "particle_i", 1).GetValue(k) != k or array(cd, "particle_j", 1).GetValue(k) != k + 1:
            sys.exit(f"{path}: particle ids of contact {k}")


def main():
    fixture, out = sys.argv[1], Path(sys.argv[2])
    subprocess.run([fixture, str(out)], check=True)
    for enc in ("ascii", "binary"):
        check_particles(out / f"particles_{enc}.vtp")
        check_contacts(out / f"contacts_{enc}.vtp")
    datasets = ET.parse(out / "snapshots.pvd").getroot().findall("./Collection/DataSet")
    if [(d.get("timestep"), d.get("part"), d.get("file")) for d in datasets] != [
        ("0", "0", "particles_binary.vtp"), ("0", "1", "contacts_binary.vtp"),
        ("2.5", "0", "particles_ascii.vtp"), ("2.5", "1", "contacts_ascii.vtp")]:
        sys.exit(f"snapshots.pvd: unexpected datasets {[d.attrib for d in datasets]}")
    for d in datasets:
        read(out / d.get("file"))
    print("VTK reader: particles and contacts, ascii and binary, and the .pvd index: OK")


main()
