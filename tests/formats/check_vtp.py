"""packing.vtp read back by Debian's VTK (vtkXMLPolyDataReader): the point
count, the points, radius, id, coordination and walls arrays bit for bit
against particles.csv and contacts.mtx, one vertex per particle and one line
per particle-particle contact.
Usage: check_vtp.py POURPACK SCRATCH"""

import sys

import common

try:
    import vtk
    from vtk.util.numpy_support import vtk_to_numpy
    import numpy as np
except ImportError as e:
    common.skip(f"VTK's Python module not importable ({e}; apt-get install python3-vtk9)")

cli, scratch = sys.argv[1], sys.argv[2]
common.fresh(scratch)
t = common.Failures()

for case in common.CASES:
    folder = common.generate(cli, scratch, case)
    path = common.export(cli, folder, "vtp")
    header, rows = common.read_particles(folder)
    size, edges = common.read_contacts(folder)
    n = len(rows)
    dim = len(header) - 2
    reader = vtk.vtkXMLPolyDataReader()
    reader.SetFileName(path)
    errors = vtk.vtkStringOutputWindow()
    vtk.vtkOutputWindow.SetInstance(errors)
    reader.Update()
    t.check("ERROR" not in errors.GetOutput(), f"{case}: VTK reported: {errors.GetOutput().strip()}")
    poly = reader.GetOutput()
    t.equal(poly.GetNumberOfPoints(), n, f"{case}: points")
    P = np.array(rows, dtype=np.float64)
    pts = vtk_to_numpy(poly.GetPoints().GetData())
    want = np.zeros((n, 3))
    want[:, :dim] = P[:, 1:1 + dim]
    t.check(np.array_equal(pts.view(np.uint64), want.view(np.uint64)), f"{case}: points differ from particles.csv")
    pd = poly.GetPointData()
    radius = vtk_to_numpy(pd.GetArray("radius"))
    t.check(np.array_equal(radius.view(np.uint64), P[:, -1].copy().view(np.uint64)), f"{case}: radius")
    t.equal(pd.GetScalars().GetName() if pd.GetScalars() else None, "radius", f"{case}: active scalars")
    ids = vtk_to_numpy(pd.GetArray("id"))
    t.check(np.array_equal(ids, P[:, 0].astype(np.int64)), f"{case}: id")
    f = np.zeros(n, dtype=np.int64)
    walls = np.zeros(n, dtype=np.int64)
    pp = []
    for r, c in edges:
        if r <= n:
            f[r - 1] += 1
            f[c - 1] += 1
            pp.append((c - 1, r - 1))
        else:
            walls[c - 1] |= 1 << (r - n - 1)
    t.check(np.array_equal(vtk_to_numpy(pd.GetArray("coordination")), f), f"{case}: coordination")
    t.check(np.array_equal(vtk_to_numpy(pd.GetArray("walls")), walls), f"{case}: walls bit mask")
    t.equal(poly.GetNumberOfVerts(), n, f"{case}: vertex cells")
    t.equal(poly.GetNumberOfLines(), len(pp), f"{case}: lines")
    lines = poly.GetLines()
    got = []
    idl = vtk.vtkIdList()
    lines.InitTraversal()
    while lines.GetNextCell(idl):
        got.append(tuple(idl.GetId(k) for k in range(idl.GetNumberOfIds())))
    t.equal(sorted(got), sorted(pp), f"{case}: line end points")

t.done("vtp (vtkXMLPolyDataReader)")
