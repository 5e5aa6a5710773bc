"""Shared by the reader tests of the exchange formats (tests/formats/*.py):
run the `pourpack` program, generate the packings every test reads back,
read particles.csv and contacts.mtx without any of pourpack's code, and skip
(exit 77) when a reader program is missing, except under CI=true, where a
skipped reader test fails."""

import math
import os
import shutil
import subprocess
import sys

SKIP = 77  # CTest's SKIP_RETURN_CODE for these tests

# Folders every reader test exports and reads back: 2D and 3D, monodisperse and
# polydisperse, walls and periodic sides, a lid and an open top.
CASES = {
    "2d-mono": "--width 60 --height 50 --radius 3 --seed 3",
    "2d-poly": "--width 80 --height 60 --radius 2:5 --seed 4",
    "2d-periodic": "--width 80 --height 50 --radius 2:4 --periodic --seed 5",
    "2d-open": "--width 70 --count 120 --mixture 2:0.5,3.5:0.5 --seed 6",
    "3d-poly": "--dim 3 --width 20 --depth 16 --height 18 --radius 1.5:2.5 --seed 7",
    "3d-periodic": "--dim 3 --width 20 --depth 20 --height 14 --radius 2 --periodic --seed 8",
}


def skip(message):
    """Skips the test (exit 77), or fails it under CI=true."""
    if os.environ.get("CI") == "true":
        print(f"FAIL (CI=true, a reader test may not be skipped): {message}")
        sys.exit(1)
    print(f"SKIP: {message}")
    sys.exit(SKIP)


def need_program(name, hint):
    path = shutil.which(name)
    if path is None:
        skip(f"{name} not found ({hint})")
    return path


class Failures:
    """Collects failed checks; exit status 1 if any."""

    def __init__(self):
        self.count = 0

    def check(self, ok, what):
        if not ok:
            self.count += 1
            print(f"FAIL {what}")
        return ok

    def equal(self, got, want, what):
        return self.check(got == want, f"{what}: got {got!r}, want {want!r}")

    def done(self, what):
        if self.count:
            print(f"{what}: {self.count} failures")
            sys.exit(1)
        print(f"{what}: ok")
        sys.exit(0)


def run(cmd, **kw):
    r = subprocess.run(cmd, capture_output=True, text=True, **kw)
    if r.returncode != 0:
        print(f"FAIL: {' '.join(cmd)} exited {r.returncode}\n{r.stdout}\n{r.stderr}")
        sys.exit(1)
    return r


def generate(cli, scratch, name):
    """The folder of case `name` under `scratch`, generated once."""
    folder = os.path.join(scratch, name)
    if not os.path.exists(os.path.join(folder, "summary.json")):
        os.makedirs(scratch, exist_ok=True)
        run([cli, "generate", *CASES[name].split(), "--quiet", "--out", folder])
    return folder


def export(cli, folder, to, out=None):
    cmd = [cli, "export", folder, "--to", to, "--quiet"]
    if out:
        cmd += ["--out", out]
    run(cmd)
    ext = {"mat": "mat", "xyz": "xyz", "lammps": "data", "vtp": "vtp"}[to]
    return out or os.path.join(folder, f"packing.{ext}")


def read_particles(folder):
    """particles.csv as (header, rows of floats); float() of the %.17g text
    is the exact double."""
    with open(os.path.join(folder, "particles.csv")) as f:
        header = f.readline().strip().split(",")
        rows = [[float(v) for v in line.split(",")] for line in f if line.strip()]
    return header, rows


def read_contacts(folder):
    """contacts.mtx: (size, [(row, col)] 1-based with row > col)."""
    with open(os.path.join(folder, "contacts.mtx")) as f:
        lines = [l for l in f if not l.startswith("%")]
    size = int(lines[0].split()[0])
    edges = [tuple(int(v) for v in l.split()) for l in lines[1:] if l.strip()]
    return size, edges


def read_summary(folder):
    import json

    with open(os.path.join(folder, "summary.json")) as f:
        return json.load(f)


def box_of(summary, rows):
    """(dimension, width, depth, height closed at the top, periodic, has_lid)."""
    par = summary["parameters"]
    dim = summary.get("dimension", 2)
    has_lid = par["height"] is not None
    if has_lid:
        height = par["height"]
    else:
        height = max(p[dim] + p[-1] for p in rows)
    return dim, par["width"], par.get("depth", 0.0), height, bool(par.get("periodic", False)), has_lid


def volume(dim, r):
    return math.pi * r * r if dim == 2 else 4.0 / 3.0 * math.pi * r ** 3


def fresh(scratch):
    """Empties the test's scratch folder, so every run generates anew."""
    shutil.rmtree(scratch, ignore_errors=True)
    os.makedirs(scratch)
