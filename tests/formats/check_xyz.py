"""packing.xyz read back by a strict parser of extended XYZ (the grammar
OVITO and ASE read): line 1 the count, line 2 key=value pairs (values bare or
in double quotes) with Lattice (9 numbers), Origin (3), Properties (name:type:
count triples, the types I/R/S/L) and pbc (3 of T/F); then exactly `count`
lines with the columns Properties declares. Checks the values against
particles.csv and summary.json bit for bit.
Usage: check_xyz.py POURPACK SCRATCH"""

import re
import struct
import sys

import common

cli, scratch = sys.argv[1], sys.argv[2]
common.fresh(scratch)
t = common.Failures()

PAIR = re.compile(r'\s*([A-Za-z_][A-Za-z0-9_]*)=("([^"]*)"|[^\s"]+)')
INT = re.compile(r"^[+-]?\d+$")
REAL = re.compile(r"^[+-]?(\d+\.?\d*|\.\d+)([eE][+-]?\d+)?$")


def parse_comment(line):
    """The key=value pairs of line 2; raises ValueError on anything else."""
    pairs, pos = {}, 0
    while pos < len(line.rstrip()):
        m = PAIR.match(line, pos)
        if not m:
            raise ValueError(f"not a key=value pair at column {pos}: {line[pos:pos + 30]!r}")
        key = m.group(1)
        if key in pairs:
            raise ValueError(f"repeated key {key}")
        pairs[key] = m.group(3) if m.group(3) is not None else m.group(2)
        pos = m.end()
    return pairs


def reals(text, count, what):
    parts = text.split()
    if len(parts) != count or not all(REAL.match(p) for p in parts):
        raise ValueError(f"{what}: expected {count} numbers, got {text!r}")
    return [float(p) for p in parts]


def parse_properties(text):
    f = text.split(":")
    if len(f) % 3:
        raise ValueError(f"Properties not name:type:count triples: {text}")
    cols = []
    for k in range(0, len(f), 3):
        name, kind, count = f[k], f[k + 1], f[k + 2]
        if kind not in "IRSL" or len(kind) != 1 or not count.isdigit() or int(count) < 1:
            raise ValueError(f"bad property {name}:{kind}:{count}")
        cols.append((name, kind, int(count)))
    return cols


def parse_xyz(path):
    with open(path) as f:
        lines = f.read().split("\n")
    if lines[-1] != "":
        raise ValueError("the file does not end with a newline")
    lines = lines[:-1]
    if not INT.match(lines[0].strip()) or lines[0] != lines[0].strip():
        raise ValueError(f"line 1 is not a count: {lines[0]!r}")
    n = int(lines[0])
    if len(lines) != n + 2:
        raise ValueError(f"{len(lines) - 2} particle lines for a count of {n}")
    info = parse_comment(lines[1])
    lattice = reals(info["Lattice"], 9, "Lattice")
    origin = reals(info["Origin"], 3, "Origin")
    pbc = info["pbc"].split()
    if len(pbc) != 3 or not all(p in ("T", "F") for p in pbc):
        raise ValueError(f"pbc: {info['pbc']!r}")
    cols = parse_properties(info["Properties"])
    width = sum(c for _, _, c in cols)
    atoms = []
    for i, line in enumerate(lines[2:], start=3):
        parts = line.split(" ")
        if len(parts) != width:
            raise ValueError(f"line {i}: {len(parts)} columns, Properties declare {width}")
        row, k = {}, 0
        for name, kind, count in cols:
            vals = parts[k:k + count]
            k += count
            for v in vals:
                if kind == "I" and not INT.match(v) or kind == "R" and not REAL.match(v):
                    raise ValueError(f"line {i}: {v!r} is not of type {kind} ({name})")
            conv = int if kind == "I" else float
            row[name] = [conv(v) for v in vals]
        atoms.append(row)
    return info, lattice, origin, pbc, cols, atoms


bits = lambda v: struct.pack("<d", v)

for case in common.CASES:
    folder = common.generate(cli, scratch, case)
    path = common.export(cli, folder, "xyz")
    header, rows = common.read_particles(folder)
    summary = common.read_summary(folder)
    dim, width, depth, height, periodic, has_lid = common.box_of(summary, rows)
    try:
        info, lattice, origin, pbc, cols, atoms = parse_xyz(path)
    except (ValueError, KeyError) as e:
        t.check(False, f"{case}: {path}: {e}")
        continue
    t.equal(info["Properties"], "id:I:1:pos:R:3:radius:R:1", f"{case}: Properties")
    t.equal(int(info["dimension"]), dim, f"{case}: dimension")
    rmax = max(p[-1] for p in rows)
    if dim == 3:
        t.equal(lattice, [width, 0, 0, 0, depth, 0, 0, 0, height], f"{case}: Lattice")
        t.equal(origin, [0, 0, 0], f"{case}: Origin")
        t.equal(pbc, ["T", "T", "F"] if periodic else ["F", "F", "F"], f"{case}: pbc")
    else:
        t.equal(lattice, [width, 0, 0, 0, height, 0, 0, 0, 2 * rmax], f"{case}: Lattice (thin z)")
        t.equal(origin, [0, 0, -rmax], f"{case}: Origin")
        t.equal(pbc, ["T", "F", "F"] if periodic else ["F", "F", "F"], f"{case}: pbc")
    t.equal(len(atoms), len(rows), f"{case}: count")
    bad = 0
    for a, p in zip(atoms, rows):
        pos = p[1:1 + dim] + ([0.0] if dim == 2 else [])
        if a["id"] != [int(p[0])] or list(map(bits, a["pos"])) != list(map(bits, pos)) or bits(a["radius"][0]) != bits(p[-1]):
            bad += 1
            if bad <= 3:
                print(f"  {case}: {a} != {p}")
    t.equal(bad, 0, f"{case}: particles differing from particles.csv")
    # Every particle inside the cell (OVITO would wrap or drop others).
    lo = origin
    hi = [origin[0] + lattice[0], origin[1] + lattice[4], origin[2] + lattice[8]]
    t.check(all(lo[k] <= a["pos"][k] <= hi[k] for a in atoms for k in range(3)), f"{case}: a centre outside the cell")

t.done("xyz (strict extended XYZ parser)")
