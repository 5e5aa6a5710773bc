"""packing.mat read back with scipy.io.loadmat: P bit for bit the rows of
particles.csv, C exactly the symmetric contacts.mtx with the walls last, the
wall names and nodes, params as in summary.json.
Usage: check_mat_scipy.py POURPACK SCRATCH"""

import math
import sys

import common

try:
    import numpy as np
    import scipy.io
    import scipy.sparse
except ImportError as e:
    common.skip(f"scipy not importable ({e}; apt-get install python3-scipy)")

cli, scratch = sys.argv[1], sys.argv[2]
common.fresh(scratch)
t = common.Failures()
WALLS = {2: ["floor", "left", "right", "lid"], 3: ["floor", "left", "right", "front", "back", "lid"]}

for case in common.CASES:
    folder = common.generate(cli, scratch, case)
    path = common.export(cli, folder, "mat")
    header, rows = common.read_particles(folder)
    size, edges = common.read_contacts(folder)
    summary = common.read_summary(folder)
    dim, width, depth, height, periodic, has_lid = common.box_of(summary, rows)
    m = scipy.io.loadmat(path)

    P = m["P"]
    t.equal(P.shape, (len(rows), dim + 2), f"{case}: P shape")
    t.equal(P.dtype, np.float64, f"{case}: P dtype")
    want = np.array(rows, dtype=np.float64)
    t.check(np.array_equal(P.view(np.uint64), want.view(np.uint64)), f"{case}: P is not particles.csv bit for bit")

    C = m["C"]
    t.check(scipy.sparse.issparse(C), f"{case}: C is not sparse")
    t.equal(C.shape, (size, size), f"{case}: C shape")
    rows_1, cols_1 = zip(*edges) if edges else ((), ())
    r = np.array(rows_1, dtype=int) - 1
    c = np.array(cols_1, dtype=int) - 1
    A = scipy.sparse.coo_matrix((np.ones(2 * len(edges)), (np.r_[r, c], np.r_[c, r])), shape=(size, size)).tocsr()
    diff = (C.tocsr() - A)
    t.equal(diff.count_nonzero(), 0, f"{case}: C differs from contacts.mtx in entries")
    t.equal(C.nnz, 2 * len(edges), f"{case}: C nnz")
    t.check(set(np.unique(C.data)) <= {1.0}, f"{case}: C has values other than 1")

    walls = [str(w[0]) for w in m["walls"].ravel()]
    t.equal(walls, WALLS[dim], f"{case}: walls")
    t.equal(m["wall_nodes"].ravel().tolist(), [len(rows) + k + 1 for k in range(2 * dim)], f"{case}: wall_nodes")

    p = m["params"][0, 0]
    par = summary["parameters"]
    field = lambda name: p[name].ravel()[0]
    t.equal(field("n"), len(rows), f"{case}: params.n")
    t.equal(field("dimension"), dim, f"{case}: params.dimension")
    t.equal(field("width"), width, f"{case}: params.width")
    t.equal(field("height"), par["height"] if has_lid else math.inf, f"{case}: params.height")
    if dim == 3:
        t.equal(field("depth"), depth, f"{case}: params.depth")
    t.equal(bool(field("periodic")), periodic, f"{case}: params.periodic")
    # A MATLAB logical: scipy returns its uint8 storage (Octave's islogical is checked in check_mat.m).
    t.check(p["periodic"].dtype in (np.bool_, np.uint8), f"{case}: params.periodic dtype {p['periodic'].dtype}")
    t.equal(field("eps"), par["eps"], f"{case}: params.eps")
    t.equal(field("neck"), par["neck"], f"{case}: params.neck")
    t.equal(int(field("seed")), par["seed"], f"{case}: params.seed")
    t.equal(p["seed"].dtype, np.uint64, f"{case}: params.seed is uint64")
    t.equal(field("rmin"), par["rmin"], f"{case}: params.rmin")
    t.equal(field("rmax"), par["rmax"], f"{case}: params.rmax")
    t.equal(str(field("distribution")), par["distribution_description"], f"{case}: params.distribution")

t.done("mat (scipy.io.loadmat)")
