"""packing.data read by the real LAMMPS (lmp): an input script read_data's
it with atom_style sphere and a granular pair style, runs 0 steps, and LAMMPS
itself reports the atom count, the box, the total particle volume (from
compute property/atom radius), the largest pair overlap (the normal force of
gran/hooke with kn = 1 is the overlap, from compute pair/local) and writes
every atom back (write_dump, %.17g), which must equal particles.csv bit for
bit. Then the continuation scripts of docs/formats.md (extracted from the
doc, so the two cannot drift) run a few DEM steps on the 2D and 3D packings.
Usage: check_lammps.py POURPACK SCRATCH"""

import math
import os
import re
import struct
import subprocess
import sys

import common

cli, scratch = sys.argv[1], sys.argv[2]
common.fresh(scratch)
lmp = common.need_program("lmp", "apt-get install lammps")
t = common.Failures()
DOC = os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", "docs", "formats.md")

INPUT = """\
dimension {dim}
atom_style sphere
boundary {boundary}
comm_modify vel yes
read_data {data}
{density}
pair_style gran/hooke 1.0 NULL 0.0 NULL 0.0 0
pair_coeff * *
compute r all property/atom radius
variable vol atom {volume}
compute vsum all reduce sum v_vol
compute pl all pair/local dist force
compute fmax all reduce max c_pl[2]
compute npair all reduce sum c_pl[1]
thermo_style custom step atoms c_vsum c_fmax
thermo_modify format float %.17g
run 0
print "RESULT $(atoms) $(xlo:%.17g) $(xhi:%.17g) $(ylo:%.17g) $(yhi:%.17g) $(zlo:%.17g) $(zhi:%.17g) $(c_vsum:%.17g) $(c_fmax:%.17g)"
write_dump all custom {dump} id radius x y z modify format float %.17g sort id
"""

bits = lambda v: struct.pack("<d", v)


def lammps(script, cwd, extra=()):
    path = os.path.join(cwd, "in.lmp")
    with open(path, "w") as f:
        f.write(script)
    return subprocess.run([lmp, "-log", "none", "-echo", "none", "-in", path, *extra], cwd=cwd, capture_output=True,
                          text=True)


for case in common.CASES:
    folder = common.generate(cli, scratch, case)
    data = common.export(cli, folder, "lammps")
    header, rows = common.read_particles(folder)
    summary = common.read_summary(folder)
    dim, width, depth, height, periodic, has_lid = common.box_of(summary, rows)
    rmax = max(p[-1] for p in rows)
    dump = os.path.join(folder, "lammps.dump")
    if dim == 2:
        boundary = "p f p" if periodic else "f f p"
        density, volume = "set group all density/disc 1.0", "PI*c_r^2"
        box = [0, width, 0, height, -rmax, rmax]
    else:
        boundary = "p p f" if periodic else "f f f"
        density, volume = "", "4.0/3.0*PI*c_r^3"
        box = [0, width, 0, depth, 0, height]
    r = lammps(INPUT.format(dim=dim, boundary=boundary, data=data, density=density, volume=volume, dump=dump), folder)
    if not t.check(r.returncode == 0, f"{case}: lmp exited {r.returncode}: {r.stdout[-2000:]} {r.stderr[-2000:]}"):
        continue
    t.check("WARNING" not in r.stdout, f"{case}: LAMMPS warned: {[l for l in r.stdout.splitlines() if 'WARNING' in l]}")
    res = [l.split()[1:] for l in r.stdout.splitlines() if l.startswith("RESULT ")]
    if not t.check(len(res) == 1, f"{case}: no RESULT line"):
        continue
    res = res[0]
    t.equal(int(res[0]), len(rows), f"{case}: atoms")
    t.equal([float(v) for v in res[1:7]], box, f"{case}: box bounds")
    want_volume = math.fsum(common.volume(dim, p[-1]) for p in rows)
    got_volume = float(res[7])
    t.check(abs(got_volume - want_volume) <= 1e-12 * want_volume, f"{case}: volume {got_volume} != {want_volume}")
    overlap = max(float(res[8]), 0.0)  # kn = 1: the normal force is the overlap
    eps = summary["parameters"]["eps"]
    t.check(overlap <= eps, f"{case}: largest pair overlap in LAMMPS {overlap} > eps {eps}")
    with open(dump) as f:
        lines = f.read().splitlines()
    atoms = [l.split() for l in lines[lines.index("ITEM: ATOMS id radius x y z") + 1:]]
    bad = 0
    for a, p in zip(atoms, rows):
        pos = p[1:1 + dim] + ([0.0] if dim == 2 else [])
        if int(a[0]) != int(p[0]) or list(map(bits, map(float, a[1:]))) != list(map(bits, [p[-1], *pos])):
            bad += 1
    t.equal(len(atoms), len(rows), f"{case}: atoms in LAMMPS's dump")
    t.equal(bad, 0, f"{case}: atoms whose radius or position LAMMPS read differently")
    print(f"{case}: {len(rows)} atoms, volume {got_volume:.12g}, largest overlap {overlap:.3g}: checked")

# The continuation scripts of docs/formats.md, on a packing with walls of each
# dimension: a few DEM steps, no atom lost (LAMMPS stops with an error then).
with open(DOC) as f:
    blocks = re.findall(r"```lammps\n(.*?)```", f.read(), re.S)
t.check(len(blocks) >= 2, f"{DOC}: expected a 2D and a 3D LAMMPS script, found {len(blocks)}")
for block in blocks:
    case = "2d-poly" if re.search(r"^dimension\s+2", block, re.M) else "3d-poly"
    folder = common.generate(cli, scratch, case)
    data = common.export(cli, folder, "lammps")
    n = len(common.read_particles(folder)[1])
    run_dir = os.path.join(scratch, f"continue-{case}")
    os.makedirs(run_dir, exist_ok=True)
    r = lammps(block, run_dir, ["-var", "data", data, "-var", "steps", "200"])
    ok = t.check(r.returncode == 0 and "Loop time" in r.stdout,
                 f"docs/formats.md script on {case}: lmp exited {r.returncode}: {r.stdout[-1500:]} {r.stderr[-1500:]}")
    if ok:
        t.check(f"{n} atoms" in r.stdout, f"docs/formats.md script on {case}: atom count {n} not reported")
        print(f"docs/formats.md script ({case}): 200 DEM steps ran")

t.done("lammps (lmp read_data, run 0)")
