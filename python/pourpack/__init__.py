"""pourpack: dense random packings of discs (2D) and spheres (3D) by exact,
event-driven pouring, and their contact networks.

    >>> import pourpack
    >>> p = pourpack.generate(width=512, height=512, radius=7, seed=1)
    >>> p.n, p.summary["packing_fraction"]
    >>> a = pourpack.analyze(p)             # the keys of analysis.json
    >>> p.save("out")                       # the folder `pourpack generate` writes
    >>> q = pourpack.load("out")

The options and their checks are the command line's (`pourpack generate
--help`): a bad value raises ValueError with the same one-line message, and
the same seed gives the same packing, bit for bit. See docs/python.md.
"""

import json as _json
import numbers as _numbers

from . import _pourpack

__version__ = _pourpack.__version__
__all__ = ["Packing", "generate", "load", "analyze", "validate", "percolate", "voronoi", "ensemble"]


def _number(value, name):
    """A number as the command line's text (the shortest that reads back
    exactly); ValueError naming the option otherwise."""
    if isinstance(value, bool) or not isinstance(value, (_numbers.Real, str)):
        raise ValueError(f"--{name}: {value!r} is not a number")
    if isinstance(value, _numbers.Integral):
        return str(int(value))
    return value if isinstance(value, str) else repr(float(value))


def _pair(value, name):
    """(a, b) -> "a:b"; a plain number (or text) is kept as it is."""
    if isinstance(value, (tuple, list)):
        if len(value) != 2:
            raise ValueError(f"--{name}: {value!r} is not a pair (a, b)")
        return _number(value[0], name) + ":" + _number(value[1], name)
    return _number(value, name)


def _text(value, name):
    """An optional number as the command line's text ("" for None)."""
    return "" if value is None else _number(value, name)


def _arrays(value):
    """A JSON value (json.loads) with every non-empty list of numbers made a
    numpy array (a null among them, a NaN, is NaN)."""
    if isinstance(value, dict):
        return {k: _arrays(v) for k, v in value.items()}
    if isinstance(value, list):
        numbers = [v for v in value if v is not None]
        if numbers and all(isinstance(v, _numbers.Real) and not isinstance(v, bool) for v in numbers):
            import numpy as np
            if len(numbers) < len(value):
                return np.array([np.nan if v is None else v for v in value], dtype=np.float64)
            return np.asarray(value)
        return [_arrays(v) for v in value]
    return value


def _integer(value, name):
    if isinstance(value, bool) or not isinstance(value, _numbers.Integral):
        raise ValueError(f"--{name}: {value!r} is not a whole number")
    return int(value)


_GENERATE_KEYS = (
    "width", "height", "depth", "dim", "periodic", "container", "cyl_radius", "radius", "mixture", "by", "normal",
    "lognormal", "sieve",
    "seed", "count", "max_failures", "method", "dy", "neck", "eps", "zone", "trace", "format", "dense",
    "target_fraction", "rolling_angle", "target_eta", "calibration",
)


def _generate_options(width=512, height=None, radius=None, seed=1, *, depth=None, dim=2, periodic=False,
                      container="box", cyl_radius=None,
                      mixture=None, by="number", normal=None, lognormal=None, sieve=None, count=None,
                      max_failures=1000, method="exact", dy=None, neck=None, eps=None, zone=4, trace=None,
                      format="csv", dense=None, target_fraction=None, rolling_angle=None, target_eta=None,
                      calibration=None):
    """The generate keywords as the command line's option texts."""
    o = _pourpack.GenerateOptions()
    o.dim = _integer(dim, "dim")
    o.width = _number(width, "width")
    if depth is not None:
        o.depth = _number(depth, "depth")
    if height is not None:
        o.height = _number(height, "height")
    o.periodic = bool(periodic)
    o.container = str(container)
    if cyl_radius is not None:
        o.cyl_radius = _number(cyl_radius, "cyl-radius")
    radii = _pourpack.DistributionSpec()
    if radius is not None:
        radii.radius = _pair(radius, "radius")
    if mixture is not None:
        if isinstance(mixture, str):
            radii.mixture = mixture
        else:
            radii.mixture = ",".join(_pair(tuple(entry), "mixture") for entry in mixture)
    radii.by = str(by)
    if normal is not None:
        radii.normal = _pair(normal, "normal")
    if lognormal is not None:
        radii.lognormal = _pair(lognormal, "lognormal")
    if sieve is not None:
        radii.sieve = str(sieve)
    o.radii = radii
    o.seed = str(_integer(seed, "seed")) if not isinstance(seed, str) else seed
    if count is not None:
        o.count = _integer(count, "count")
    o.max_failures = _integer(max_failures, "max-failures")
    o.method = str(method)
    if target_fraction is not None:
        o.target_fraction = _number(target_fraction, "target-fraction")
    if dy is not None:
        o.dy = _number(dy, "dy")
    if neck is not None:
        o.neck = _number(neck, "neck")
    if rolling_angle is not None:
        o.rolling_angle = _number(rolling_angle, "rolling-angle")
    if target_eta is not None:
        o.target_eta = _number(target_eta, "target-eta")
    if calibration is not None:
        o.calibration = str(calibration)
    if eps is not None:
        o.eps = _number(eps, "eps")
    o.zone_text = _number(zone, "zone")
    if trace is not None:
        o.trace = trace if isinstance(trace, str) else ",".join(str(_integer(i, "trace")) for i in trace)
    o.format = str(format)
    if dense is not None:
        o.dense, o.no_dense = bool(dense), not bool(dense)
    return o


class Packing:
    """A packing: particle arrays (numpy views on the library's storage, read
    only), the contact graph, and the summary (summary.json as a dict)."""

    def __init__(self, data, format="csv", dense=None):
        self._data = data
        self._format = format
        self._dense = dense

    n = property(lambda self: self._data.n, doc="number of particles")
    dimension = property(lambda self: self._data.dimension, doc="2 (discs) or 3 (spheres)")
    x = property(lambda self: self._data.x, doc="centre abscissae, float64 (n,)")
    y = property(lambda self: self._data.y, doc="centre ordinates (2D: height; 3D: depth), float64 (n,)")
    z = property(lambda self: self._data.z, doc="3D: centre heights, float64 (n,); None in 2D")
    r = property(lambda self: self._data.r, doc="radii, float64 (n,)")
    box = property(lambda self: self._data.box, doc="dict: dimension, width, (depth), height (None: open), periodic, "
                   "(container 'cylinder' and cyl_radius)")
    contacts = property(lambda self: self._data.contacts,
                        doc="particle-particle contacts, (m, 2) 0-based indices, row > col")
    wall_contacts = property(lambda self: self._data.wall_contacts,
                             doc="particle-wall contacts, (k, 2): particle index, wall index into walls")
    walls = property(lambda self: self._data.walls, doc="wall names in node order (the last nodes of adjacency())")
    coordination = property(lambda self: self._data.coordination, doc="particle-particle contacts of each particle")
    eps = property(lambda self: self._data.eps, doc="the contact gap of the graph")

    @property
    def summary(self):
        """summary.json as a dict ("files" once saved)."""
        return _json.loads(self._data.summary_json)

    def adjacency(self, walls=True):
        """The contact matrix as a scipy.sparse.csr_matrix: (n+4) or (n+6)
        square with the walls last (as contacts.mtx), or n square with
        walls=False. Symmetric, 1 for a contact."""
        try:
            import numpy as np
            import scipy.sparse as sparse
        except ImportError as e:
            raise ImportError("Packing.adjacency() needs scipy (Debian: apt-get install python3-scipy)") from e
        c = np.asarray(self.contacts, dtype=np.int64)
        size = self.n
        if walls:
            w = np.asarray(self.wall_contacts, dtype=np.int64)
            size = self.n + len(self.walls)
            c = np.concatenate([c, np.column_stack([w[:, 1] + self.n, w[:, 0]])]) if len(w) else c
        rows = np.concatenate([c[:, 0], c[:, 1]])
        cols = np.concatenate([c[:, 1], c[:, 0]])
        data = np.ones(len(rows), dtype=np.int8)
        return sparse.csr_matrix((data, (rows, cols)), shape=(size, size))

    def save(self, folder, format=None, dense=None):
        """Writes `folder` as `pourpack generate --out folder` does (created
        with its parents; particles.csv + contacts.mtx, or .npy, or both;
        connectivity.txt while n + walls <= 10000 unless dense says; summary.json
        last). Returns the folder. ValueError, and nothing left, when it cannot
        be written."""
        fmt = self._format if format is None else format
        d = self._dense if dense is None else dense
        self._data.save(str(folder), str(fmt), -1 if d is None else int(bool(d)))
        return folder

    def __repr__(self):
        kind = "spheres" if self.dimension == 3 else "discs"
        return f"<pourpack.Packing: {self.n} {kind}, box {self.box}>"


def generate(width=512, height=None, radius=None, seed=1, **options):
    """A packing poured into a box, as `pourpack generate`: every option of
    the command line as a keyword (--max-failures is max_failures):

        width=512, height=512 (None with count: open top), depth (3D), dim=2|3,
        periodic=False, container="box"|"cylinder" with cyl_radius (3D), radius=7 or (a, b), mixture=[(r, f), ...], by="number"|"area"|"volume",
        normal=(mean, sd), lognormal=(median, sigma), sieve="file.csv", seed=1,
        count, max_failures=1000, method="exact"|"step", dy, neck, rolling_angle,
        target_eta and calibration (docs/containers.md), eps, zone=4,
        trace=[ids], format="csv"|"npy"|"both" and dense (the defaults of save()).

    ValueError with the command line's message on a bad value."""
    unknown = sorted(set(options) - set(_GENERATE_KEYS))
    if unknown:
        raise TypeError(f"generate() got unknown option(s) {', '.join(unknown)}; known: {', '.join(_GENERATE_KEYS)}")
    o = _generate_options(width, height, radius, seed, **options)
    return Packing(_pourpack.generate(o), format=o.format, dense=options.get("dense"))


def load(folder, width=None, height=None, eps=None):
    """A packing folder read back (particles.csv or .npy, contacts.mtx or
    .npy, summary.json), as every command reads it; for a folder made
    elsewhere give the box (width, height)."""
    return Packing(_pourpack.load(str(folder), width, height, eps))


def analyze(packing, zone=None, profile_bin=0.5):
    """`pourpack analyze`: a dict with the keys of analysis.json (lists of
    numbers, such as the profiles, as numpy arrays; NaN as in the file: None).
    zone: the boundary zone in Rmax (default the run's, else 4); profile_bin:
    in Rmax. ValueError with the command line's message on a bad value."""
    o = _pourpack.AnalyzeOptions()
    o.zone = _text(zone, "zone")
    o.profile_bin = _number(profile_bin, "profile-bin")
    return _arrays(_json.loads(_pourpack.analyze(packing._data, o)))


def validate(packing):
    """`pourpack validate`: {"ok": bool, "checks": {name: {"failures", "examples"}}}
    for the checks inside, overlap, stable, matrix and (with the run's size
    distribution) radii."""
    return _pourpack.validate(packing._data)


def percolate(packing, mode="site", runs=100, seed=1, direction="vertical", top_zone=0, conducting=None, at=None,
              points=201, threads=1):
    """`pourpack percolate` on the packing's contact network (Newman-Ziff): a
    dict with the keys of percolation.json (thresholds, spanning, network,
    top_zone, conducting, cluster_sizes, fractal with its fit range; lists of
    numbers as numpy arrays), but "curve": instead of the file's description
    of the canonical curves, the curves of percolation.csv (p, R_<direction>,
    P_inf, S) as arrays. direction: a name
    ("vertical", "horizontal", "depth"), a list of names, "both" or "all";
    conducting: a radius condition such as "r<5"; threads: worker threads,
    each sweeping a block of the runs (the result does not depend on them).
    ValueError with the command line's message on a bad value."""
    o = _pourpack.PercolateOptions()
    o.mode = str(mode)
    o.runs = _number(runs, "runs")
    o.seed = _number(seed, "seed")
    o.direction = direction if isinstance(direction, str) else ",".join(str(d) for d in direction)
    o.top_zone = _number(top_zone, "top-zone")
    o.conducting = "" if conducting is None else str(conducting)
    o.at = _text(at, "at")
    o.points = _number(points, "points")
    text, curve = _pourpack.percolate(packing._data, o, int(threads))
    result = _arrays(_json.loads(text))
    result["curve"] = curve
    return result


def voronoi(packing, zone=None, cells=False):
    """`pourpack voronoi`: the Laguerre (radical) tessellation of the packing
    (CGAL in 2D, voro++ in 3D; docs/voronoi.md). A dict with the keys of
    voronoi.json (tiling, interior neighbour and local packing fraction
    statistics, contacts that are cell neighbours; lists of numbers as numpy
    arrays), and "particles": the columns of voronoi.csv as arrays (measure,
    local_packing_fraction, neighbours, contacts, contacts_shared, interior)
    with the sorted neighbour lists, 0-based: particle i's are
    neighbour_ids[neighbour_offsets[i]:neighbour_offsets[i + 1]]. cells=True
    adds "cells": cell i's faces (2D: edges) are cell_faces[i]:cell_faces[i + 1],
    face f's neighbour face_neighbour[f] (a particle, or -1 - wall index),
    its length (area) face_extent[f] and its vertices
    vertices[face_vertices[f]:face_vertices[f + 1]] (rows of coordinates).
    zone: the interior's boundary zone in Rmax (default the run's, else 4)."""
    o = _pourpack.AnalyzeOptions()
    o.zone = _text(zone, "zone")
    o.profile_bin = "0.5"
    text, particles, geometry = _pourpack.voronoi(packing._data, o, bool(cells))
    result = _arrays(_json.loads(text))
    result["particles"] = particles
    if geometry is not None:
        result["cells"] = geometry
    return result


def ensemble(runs=20, threads=1, keep=None, **generate_options):
    """`pourpack ensemble`: `runs` packings (run k with the seed derived from
    (seed, k)) on `threads` threads, the same whatever the threads. A dict
    with the keys of ensemble.json but its parameters: runs, metrics {name:
    {mean, std, ci95, count}}, coordination_histogram, pooled profiles (lists
    of numbers as numpy arrays), boundary_width_rmax; and per_run (the columns
    of runs.csv). keep: a folder (created with its parents) that receives
    each run's packing folder, run-0001, run-0002, ..., as `ensemble --keep`
    writes them (the files of format= and dense=)."""
    unknown = sorted(set(generate_options) - set(_GENERATE_KEYS))
    if unknown:
        raise TypeError(f"ensemble() got unknown option(s) {', '.join(unknown)}")
    o = _generate_options(**generate_options)
    text, per_run = _pourpack.ensemble(o, _integer(runs, "runs"), _integer(threads, "threads"),
                                       None if keep is None else str(keep))
    result = _arrays(_json.loads(text))
    result["per_run"] = per_run
    return result
