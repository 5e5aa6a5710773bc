"""packing.mat read back by Octave (octave-cli running check_mat.m): P and C
equal to particles.csv and contacts.mtx as Octave itself reads them, and the
params Octave prints equal to summary.json's.
Usage: check_mat_octave.py POURPACK SCRATCH"""

import math
import os
import subprocess
import sys

import common

cli, scratch = sys.argv[1], sys.argv[2]
common.fresh(scratch)
octave = common.need_program("octave-cli", "apt-get install octave")
t = common.Failures()
folders = []
for case in common.CASES:
    folder = common.generate(cli, scratch, case)
    common.export(cli, folder, "mat")
    folders.append(folder)
script = os.path.join(os.path.dirname(os.path.abspath(__file__)), "check_mat.m")
r = subprocess.run([octave, "--no-gui", "--norc", "--quiet", script, *folders], capture_output=True, text=True)
print(r.stdout, end="")
t.equal(r.returncode, 0, f"octave-cli exit status ({r.stderr.strip()})")
printed = {l.split()[1]: l.split()[2:] for l in r.stdout.splitlines() if l.startswith("PARAMS ")}
for folder in folders:
    s = common.read_summary(folder)
    par = s["parameters"]
    got = printed.get(folder)
    if not t.check(got is not None, f"{folder}: octave printed no params"):
        continue
    height = par["height"] if par["height"] is not None else math.inf
    want = [par["width"], height, int(bool(par.get("periodic", False))), par["eps"], par["neck"], par["seed"]]
    vals = [float(got[0]), float(got[1]), int(got[2]), float(got[3]), float(got[4]), int(got[5])]
    t.equal(vals, want, f"{folder}: params in Octave")
    t.equal(int(got[6]), 12 if s["dimension"] == 3 else 11, f"{folder}: params field count")
t.done("mat (octave-cli load)")
