#!/usr/bin/python3
"""The soak's bad inputs: command lines and hostile files that pourpack must
refuse with exit status 2, a one-line message and nothing written (a few,
marked 'accept', must simply work). Each is run once; one JSON object a line
goes to OUT: {"group", "name", "command", "expect", "status", "lines",
"message", "written", "outcome"}.

outcome: "ok" (as expected), "crash" (status other than 0/1/2, or a signal),
"wrong-status" (exit 1), "wrote" (refused but left files), "not-one-line"
(refused, but stderr is not one line), "accepted" (exit 0 on input that should
be refused), "refused" (a case that should work did not).

usage: bad_inputs.py POURPACK WORK OUT
"""
import json
import math
import os
import shutil
import struct
import subprocess
import sys

BIN, WORK, OUT = sys.argv[1], sys.argv[2], sys.argv[3]
TIMEOUT = float(os.environ.get("SOAK_TIMEOUT", "120"))
results = []


def listing(path):
    """Every file under path with its size and mtime, to see what a command wrote."""
    seen = {}
    if os.path.isfile(path):
        st = os.stat(path)
        return {path: (st.st_size, st.st_mtime_ns)}
    for root, dirs, files in os.walk(path):
        for f in files + dirs:
            p = os.path.join(root, f)
            try:
                st = os.lstat(p)
                seen[p] = (st.st_size, st.st_mtime_ns)
            except OSError:
                pass
    return seen


def run(group, name, args, expect="reject", watch=(), fresh=()):
    """Runs pourpack ARGS. `watch`: folders that must be unchanged afterwards;
    `fresh`: paths that must not exist afterwards (they do not before)."""
    for p in fresh:
        if os.path.isdir(p):
            shutil.rmtree(p)
        elif os.path.exists(p):
            os.remove(p)
    before = {w: listing(w) for w in watch}
    try:
        p = subprocess.run([BIN] + args, stdin=subprocess.DEVNULL, capture_output=True, timeout=TIMEOUT)
        status = p.returncode if p.returncode >= 0 else 128 - p.returncode
        err = p.stderr.decode("utf-8", "replace")
    except subprocess.TimeoutExpired:
        status, err = 124, "timeout"
    written = [q for q in fresh if os.path.exists(q)]
    for w in watch:
        after = listing(w)
        written += sorted(set(after) - set(before[w]))
        written += sorted(q for q in before[w] if q in after and after[q] != before[w][q])
    lines = err.count("\n")
    first = err.strip().splitlines()[0] if err.strip() else ""
    if status not in (0, 1, 2):
        outcome = "crash"
    elif expect == "accept":
        outcome = "ok" if status == 0 else "refused"
    elif status == 0:
        outcome = "accepted"
    elif status != 2:
        outcome = "wrong-status"
    elif written:
        outcome = "wrote"
    elif lines != 1:
        outcome = "not-one-line"
    else:
        outcome = "ok"
    if expect != "accept":
        for q in fresh:  # leave the next case a clean slate
            if os.path.isdir(q):
                shutil.rmtree(q, ignore_errors=True)
            elif os.path.exists(q):
                os.remove(q)
    results.append({"group": group, "name": name, "command": "pourpack " + " ".join(args), "expect": expect,
                    "status": status, "lines": lines, "message": first[:200],
                    "written": [os.path.relpath(q, WORK) for q in written][:5], "outcome": outcome})


def spit(path, data):
    with open(path, "wb") as f:
        f.write(data if isinstance(data, bytes) else data.encode())


def slurp(path):
    with open(path, "rb") as f:
        return f.read()


os.makedirs(WORK, exist_ok=True)
out_dir = os.path.join(WORK, "out")

# ------------------------------------------------------------ generate
G = ["generate", "--width", "100", "--height", "80"]


def gen(extra):
    """generate with a 100 x 80 box unless `extra` gives --width or --height."""
    args = ["generate"]
    for k in ("--width", "--height"):
        if k not in extra:
            args += [k, G[G.index(k) + 1]]
    return args + extra


bad_generate = [
    ("radius 0", ["--radius", "0"]),
    ("radius negative", ["--radius", "-1"]),
    ("radius nan", ["--radius", "nan"]),
    ("radius inf", ["--radius", "inf"]),
    ("radius -inf", ["--radius", "-inf"]),
    ("radius 1e308", ["--radius", "1e308"]),
    ("radius 1e-320 (subnormal)", ["--radius", "1e-320"]),
    ("radius text", ["--radius", "abc"]),
    ("radius empty", ["--radius", ""]),
    ("radius '3:'", ["--radius", "3:"]),
    ("radius ':7'", ["--radius", ":7"]),
    ("radius min > max", ["--radius", "7:3"]),
    ("radius three parts", ["--radius", "3:5:7"]),
    ("radius 2R > L", ["--radius", "50.5"]),
    ("radius 1:nan", ["--radius", "1:nan"]),
    ("radius trailing text", ["--radius", "3x"]),
    ("mixture trailing comma", ["--mixture", "3:0.5,"]),
    ("mixture negative fraction", ["--mixture", "3:-1,4:2"]),
    ("mixture zero fractions", ["--mixture", "3:0,4:0"]),
    ("mixture nan radius", ["--mixture", "nan:1"]),
    ("mixture inf fraction", ["--mixture", "3:inf,4:1"]),
    ("mixture radius 0", ["--mixture", "0:1,3:1"]),
    ("mixture no colon", ["--mixture", "3,4"]),
    ("normal sd < 0", ["--normal", "5:-1"]),
    ("normal sd 0", ["--normal", "5:0"]),
    ("normal mean nan", ["--normal", "nan:1"]),
    ("normal range below 0", ["--normal", "1:5"]),
    ("lognormal median 0", ["--lognormal", "0:1"]),
    ("lognormal sigma inf", ["--lognormal", "3:inf"]),
    ("lognormal and mixture", ["--lognormal", "3:0.2", "--mixture", "3:1"]),
    ("by unknown", ["--mixture", "3:1,4:1", "--by", "mass"]),
    ("width 0", ["--width", "0"]),
    ("width negative", ["--width", "-5"]),
    ("width nan", ["--width", "nan"]),
    ("width inf", ["--width", "inf"]),
    ("width 1e308 with a lid", ["--width", "1e308", "--radius", "1"]),
    ("height 0", ["--height", "0"]),
    ("height negative", ["--height", "-1"]),
    ("height nan", ["--height", "nan"]),
    ("height below 2R", ["--height", "1", "--radius", "3"]),
    ("count 0", ["--count", "0"]),
    ("count negative", ["--count", "-5"]),
    ("count 1e30", ["--count", "1e30"]),
    ("count text", ["--count", "ten"]),
    ("max-failures 0", ["--max-failures", "0"]),
    ("eps negative", ["--eps", "-1"]),
    ("eps nan", ["--eps", "nan"]),
    ("eps inf", ["--eps", "inf"]),
    ("neck negative", ["--neck", "-1"]),
    ("neck = Rmin", ["--radius", "3", "--neck", "3"]),
    ("neck nan", ["--neck", "nan"]),
    ("neck with step method", ["--neck", "1", "--method", "step"]),
    ("method unknown", ["--method", "teleport"]),
    ("format unknown", ["--format", "xml"]),
    ("dy 0", ["--method", "step", "--dy", "0"]),
    ("dy negative", ["--method", "step", "--dy", "-0.1"]),
    ("dy nan", ["--method", "step", "--dy", "nan"]),
    ("seed negative", ["--seed", "-1"]),
    ("seed 2^64", ["--seed", "18446744073709551616"]),
    ("seed 1e3", ["--seed", "1e3"]),
    ("trace 0", ["--trace", "0"]),
    ("trace text", ["--trace", "a,b"]),
    ("zone negative", ["--zone", "-1"]),
    ("zone nan", ["--zone", "nan"]),
    ("dense and no-dense", ["--dense", "--no-dense"]),
    ("unknown option", ["--colour", "red"]),
    ("too big for memory", ["--width", "1e7", "--height", "1e7", "--radius", "0.001"]),
]
for name, extra in bad_generate:
    run("generate", name, gen(extra) + ["--quiet", "--out", out_dir], fresh=[out_dir])

# Sieve files
sieve_dir = os.path.join(WORK, "sieves")
os.makedirs(sieve_dir, exist_ok=True)
sieves = {
    "sieve missing file": None,
    "sieve empty file": "",
    "sieve header only": "radius,cumulative\n",
    "sieve one row": "3,1\n",
    "sieve decreasing cumulative": "1,0\n2,0.8\n3,0.5\n4,1\n",
    "sieve radii not increasing": "1,0\n3,0.5\n2,1\n",
    "sieve nan radius": "1,0\nnan,0.5\n3,1\n",
    "sieve inf cumulative": "1,0\n2,inf\n3,1\n",
    "sieve negative radius": "-1,0\n2,1\n",
    "sieve above 100%": "1,0\n2,50\n3,150\n",
    "sieve binary garbage": b"\x00\xff\xfe\x01,\x02\n" * 100,
    "sieve 5 MB number (overflows)": "1,0\n2," + "9" * 5_000_000 + "\n3,1\n",
    "sieve three columns": "1,0,5\n2,1,6\n",
    "sieve a folder": "DIR",
}
for name, text in sieves.items():
    path = os.path.join(sieve_dir, name.replace(" ", "_").replace("%", "pc") + ".csv")
    if text == "DIR":
        os.makedirs(path, exist_ok=True)
    elif text is not None:
        spit(path, text)
    run("generate --sieve", name, G + ["--sieve", path, "--quiet", "--out", out_dir], fresh=[out_dir])

# --out that cannot be written
blocker = os.path.join(WORK, "a-file")
spit(blocker, "x")
run("generate --out", "out is a file", G + ["--quiet", "--out", blocker], watch=[WORK])
run("generate --out", "out below a file", G + ["--quiet", "--out", os.path.join(blocker, "sub")], watch=[WORK])
run("generate --out", "out in /proc", G + ["--quiet", "--out", "/proc/pourpack-soak"])
run("generate --out", "out empty", G + ["--quiet", "--out", ""], watch=[WORK])

# Inputs that must work (odd but valid)
ok_dir = os.path.join(WORK, "ok")
for name, extra in [
    ("wide box, 10 discs (1e12)", ["--width", "1e12", "--count", "10", "--radius", "1"]),
    ("box exactly 2R", ["--width", "2", "--radius", "1", "--count", "50"]),
    ("one disc", ["--width", "10", "--radius", "1", "--count", "1"]),
]:
    run("generate (valid)", name, ["generate"] + extra + ["--quiet", "--out", ok_dir], expect="accept", fresh=[ok_dir])
    shutil.rmtree(ok_dir, ignore_errors=True)

# ------------------------------------------------------------ hostile folders
base = os.path.join(WORK, "base")
shutil.rmtree(base, ignore_errors=True)
subprocess.run([BIN, "generate", "--width", "60", "--height", "50", "--radius", "2:4", "--seed", "5", "--format",
                "both", "--trace", "1,2", "--quiet", "--out", base], check=True)
subprocess.run([BIN, "validate", base], check=True, capture_output=True)
summary = json.loads(slurp(os.path.join(base, "summary.json")))
csv = slurp(os.path.join(base, "particles.csv")).decode()
mtx = slurp(os.path.join(base, "contacts.mtx")).decode()
n = summary["n"]
pictures = os.path.join(WORK, "pictures")


def folder_case(name, edit, commands=("validate", "analyze", "render", "plot", "percolate")):
    """A copy of the base folder changed by edit(dir), run through each command."""
    d = os.path.join(WORK, "hostile")
    shutil.rmtree(d, ignore_errors=True)
    shutil.copytree(base, d)
    edit(d)
    os.makedirs(pictures, exist_ok=True)
    for c in commands:
        pic = os.path.join(pictures, "p.png")
        args = {
            "validate": ["validate", d],
            "analyze": ["analyze", d],
            "render": ["render", d, "--contacts", "--out", pic],
            "render --trace": ["render", d, "--trace", "all", "--out", pic],
            "plot": ["plot", d, "--what", "coordination", "--out", pic],
            "percolate": ["percolate", d, "--runs", "2"],
        }[c]
        run("folder: " + c, name, args, watch=[d], fresh=[pic])


def replace(file, text):
    return lambda d: spit(os.path.join(d, file), text)


def remove(*files):
    def edit(d):
        for f in files:
            os.remove(os.path.join(d, f))
    return edit


def csv_only(edit):
    """Removes the npy files so the CSV ones are read, then edits."""
    def go(d):
        os.remove(os.path.join(d, "particles.npy"))
        os.remove(os.path.join(d, "contacts.npy"))
        edit(d)
    return go


def npy_only(edit):
    def go(d):
        os.remove(os.path.join(d, "particles.csv"))
        os.remove(os.path.join(d, "contacts.mtx"))
        edit(d)
    return go


def summary_with(**params):
    def edit(d):
        s = json.loads(json.dumps(summary))
        for k, v in params.items():
            s["parameters"][k] = v
        spit(os.path.join(d, "summary.json"), json.dumps(s, allow_nan=True))
    return edit


rows = csv.splitlines()
lines_mtx = mtx.splitlines()
header_mtx = [l for l in lines_mtx if l.startswith("%")]
size_line = lines_mtx[len(header_mtx)]
entries = lines_mtx[len(header_mtx) + 1:]
N4 = n + 4


def mtx_text(size, ents):
    return "\n".join(header_mtx + [size] + ents) + "\n"


def npy(descr, shape, data, version=1, header_len=None, raw_header=None):
    head = raw_header if raw_header is not None else (
        "{'descr': '%s', 'fortran_order': False, 'shape': %s, }" % (descr, shape))
    pad = (64 - (10 + len(head) + 1) % 64) % 64
    head = head + " " * pad + "\n"
    length = len(head) if header_len is None else header_len
    if version == 1:
        pre = b"\x93NUMPY\x01\x00" + struct.pack("<H", length)
    else:
        pre = b"\x93NUMPY\x02\x00" + struct.pack("<I", length)
    return pre + head.encode() + data


particles = [tuple(float(x) for x in r.split(",")) for r in rows[1:]]
pdata = b"".join(struct.pack("<4d", *p) for p in particles)

hostile = [
    # summary.json missing: an incomplete run
    ("no summary.json (incomplete run)", remove("summary.json")),
    # particles.csv
    ("particles.csv truncated mid-line", csv_only(replace("particles.csv", csv[: len(csv) // 2 + 3]))),
    ("particles.csv empty", csv_only(replace("particles.csv", ""))),
    ("particles.csv header only", csv_only(replace("particles.csv", "id,x,y,r\n"))),
    ("particles.csv wrong header", csv_only(replace("particles.csv", csv.replace("id,x,y,r", "id,y,x,r", 1)))),
    ("particles.csv nan x", csv_only(replace("particles.csv", "\n".join(rows[:2] + ["2,nan,5,3"] + rows[3:]) + "\n"))),
    ("particles.csv inf radius", csv_only(replace("particles.csv", "\n".join(rows[:2] + ["2,5,5,inf"] + rows[3:]) + "\n"))),
    ("particles.csv negative radius", csv_only(replace("particles.csv", "\n".join(rows[:2] + ["2,5,5,-3"] + rows[3:]) + "\n"))),
    ("particles.csv radius 0", csv_only(replace("particles.csv", "\n".join(rows[:2] + ["2,5,5,0"] + rows[3:]) + "\n"))),
    ("particles.csv x 1e308", csv_only(replace("particles.csv", "\n".join(rows[:2] + ["2,1e308,5,3"] + rows[3:]) + "\n"))),
    ("particles.csv disc outside the box", csv_only(replace("particles.csv", "\n".join(rows[:2] + ["2,-50,5,3"] + rows[3:]) + "\n"))),
    ("particles.csv ids out of order", csv_only(replace("particles.csv", "\n".join([rows[0], rows[2], rows[1]] + rows[3:]) + "\n"))),
    ("particles.csv extra column", csv_only(replace("particles.csv", "\n".join(rows[:2] + [rows[2] + ",9"] + rows[3:]) + "\n"))),
    ("particles.csv missing column", csv_only(replace("particles.csv", "\n".join(rows[:2] + [rows[2].rsplit(",", 1)[0]] + rows[3:]) + "\n"))),
    ("particles.csv binary garbage", csv_only(replace("particles.csv", b"id,x,y,r\n" + bytes(range(256)) * 40))),
    ("particles.csv 10 MB line", csv_only(replace("particles.csv", "id,x,y,r\n1," + "1" * 10_000_000 + ",5,3\n"))),
    ("particles.csv a folder", csv_only(lambda d: (os.remove(os.path.join(d, "particles.csv")),
                                                  os.makedirs(os.path.join(d, "particles.csv"))))),
    ("particles.csv one disc fewer than contacts.mtx", csv_only(replace("particles.csv", "\n".join(rows[:-1]) + "\n"))),
    # contacts.mtx
    ("contacts.mtx wall-wall entry", csv_only(replace("contacts.mtx", mtx_text(
        "%d %d %d" % (N4, N4, len(entries) + 1), entries + ["%d %d" % (N4, N4 - 1)])))),
    ("contacts.mtx diagonal entry", csv_only(replace("contacts.mtx", mtx_text(
        "%d %d %d" % (N4, N4, len(entries) + 1), entries + ["3 3"])))),
    ("contacts.mtx index 0", csv_only(replace("contacts.mtx", mtx_text(
        "%d %d %d" % (N4, N4, len(entries) + 1), entries + ["3 0"])))),
    ("contacts.mtx index past n+4", csv_only(replace("contacts.mtx", mtx_text(
        "%d %d %d" % (N4, N4, len(entries) + 1), entries + ["%d 1" % (N4 + 1)])))),
    ("contacts.mtx negative index", csv_only(replace("contacts.mtx", mtx_text(
        "%d %d %d" % (N4, N4, len(entries) + 1), entries + ["-3 1"])))),
    ("contacts.mtx index 2^64", csv_only(replace("contacts.mtx", mtx_text(
        "%d %d %d" % (N4, N4, len(entries) + 1), entries + ["18446744073709551616 1"])))),
    ("contacts.mtx size not n+4", csv_only(replace("contacts.mtx", mtx_text(
        "%d %d %d" % (N4 + 7, N4 + 7, len(entries)), entries)))),
    ("contacts.mtx not square", csv_only(replace("contacts.mtx", mtx_text(
        "%d %d %d" % (N4, N4 + 1, len(entries)), entries)))),
    ("contacts.mtx fewer entries than declared", csv_only(replace("contacts.mtx", mtx_text(
        "%d %d %d" % (N4, N4, len(entries) + 5), entries)))),
    ("contacts.mtx more entries than declared", csv_only(replace("contacts.mtx", mtx_text(
        "%d %d %d" % (N4, N4, len(entries) - 5), entries)))),
    ("contacts.mtx 1e18 entries declared", csv_only(replace("contacts.mtx", mtx_text(
        "%d %d %d" % (N4, N4, 10**18), entries)))),
    ("contacts.mtx size 1e15", csv_only(replace("contacts.mtx", mtx_text("%d %d 0" % (10**15, 10**15), [])))),
    ("contacts.mtx truncated mid-line", csv_only(replace("contacts.mtx", mtx[: len(mtx) // 2 + 1]))),
    ("contacts.mtx bad banner", csv_only(replace("contacts.mtx", mtx.replace("%%MatrixMarket", "%%MatrixMarkup", 1)))),
    ("contacts.mtx array format", csv_only(replace("contacts.mtx", "%%MatrixMarket matrix array real general\n2 2\n1\n0\n0\n1\n"))),
    ("contacts.mtx complex field", csv_only(replace("contacts.mtx", mtx.replace("pattern", "complex", 1)))),
    ("contacts.mtx empty", csv_only(replace("contacts.mtx", ""))),
    ("contacts.mtx text entries", csv_only(replace("contacts.mtx", mtx_text(
        "%d %d %d" % (N4, N4, len(entries) + 1), entries + ["a b"])))),
    # summary.json
    ("summary.json width -5", summary_with(width=-5)),
    ("summary.json width 0", summary_with(width=0)),
    ("summary.json width 1e308, height 100", summary_with(width=1e308, height=100)),
    ("summary.json width 1e308, height 1e308", summary_with(width=1e308, height=1e308)),
    ("summary.json width NaN", summary_with(width=float("nan"))),
    ("summary.json width Infinity", summary_with(width=float("inf"))),
    ("summary.json width a string", summary_with(width="wide")),
    ("summary.json height -1", summary_with(height=-1)),
    ("summary.json height 1e-300", summary_with(height=1e-300)),
    ("summary.json eps -1", summary_with(eps=-1)),
    ("summary.json neck 1e308", summary_with(neck=1e308)),
    ("summary.json rmax -1", summary_with(rmax=-1)),
    ("summary.json zone 1e308", summary_with(zone=1e308)),
    ("summary.json no parameters", replace("summary.json", json.dumps({k: v for k, v in summary.items()
                                                                          if k != "parameters"}))),
    ("summary.json not JSON", replace("summary.json", "{ this is not json")),
    ("summary.json empty", replace("summary.json", "")),
    ("summary.json an array", replace("summary.json", "[1, 2, 3]")),
    ("summary.json nested 100000 deep", replace("summary.json", "[" * 100000 + "]" * 100000)),
    ("summary.json n disagrees with the files", replace("summary.json", json.dumps(dict(summary, n=n + 5)))),
    # particles.npy / contacts.npy (npy-only folder)
    ("particles.npy bad magic", npy_only(replace("particles.npy", b"\x93NUMPX" + slurp(os.path.join(base, "particles.npy"))[6:]))),
    ("particles.npy header length 65535", npy_only(replace("particles.npy", npy("<f8", "(%d, 4)" % n, pdata, header_len=65535)))),
    ("particles.npy v2 header length 4 GB", npy_only(replace("particles.npy", npy("<f8", "(%d, 4)" % n, pdata, version=2, header_len=0xFFFFFFFF)))),
    ("particles.npy v2 with a 2 MB header", npy_only(replace("particles.npy", npy("<f8", "(%d, 4)" % n, pdata, version=2,
                                                                                   raw_header="{'descr': '<f8', 'fortran_order': False, 'shape': (%d, 4), }" % n + " " * 2_000_000)))),
    ("particles.npy shape 1e18 rows", npy_only(replace("particles.npy", npy("<f8", "(1000000000000000000, 4)", pdata)))),
    ("particles.npy shape (n, 3)", npy_only(replace("particles.npy", npy("<f8", "(%d, 3)" % n, pdata)))),
    ("particles.npy float32", npy_only(replace("particles.npy", npy("<f4", "(%d, 4)" % n, pdata)))),
    ("particles.npy big-endian", npy_only(replace("particles.npy", npy(">f8", "(%d, 4)" % n, pdata)))),
    ("particles.npy fortran order", npy_only(replace("particles.npy", npy("<f8", "(%d, 4)" % n, pdata,
                                                                          raw_header="{'descr': '<f8', 'fortran_order': True, 'shape': (%d, 4), }" % n)))),
    ("particles.npy truncated data", npy_only(replace("particles.npy", npy("<f8", "(%d, 4)" % n, pdata[:-9])))),
    ("particles.npy nan coordinate", npy_only(replace("particles.npy", npy("<f8", "(%d, 4)" % n,
                                                                           struct.pack("<4d", 1, math.nan, 5, 3) + pdata[32:])))),
    ("particles.npy header not a dict", npy_only(replace("particles.npy", npy("<f8", "", pdata, raw_header="__import__('os')")))),
    ("contacts.npy wall-wall pair", npy_only(lambda d: spit(os.path.join(d, "contacts.npy"), npy(
        "<i4", "(1, 2)", struct.pack("<2i", N4, N4 - 1))))),
    ("contacts.npy index past n+4", npy_only(lambda d: spit(os.path.join(d, "contacts.npy"), npy(
        "<i4", "(1, 2)", struct.pack("<2i", N4 + 1, 1))))),
    ("contacts.npy negative index", npy_only(lambda d: spit(os.path.join(d, "contacts.npy"), npy(
        "<i4", "(1, 2)", struct.pack("<2i", 3, -1))))),
    ("contacts.npy int64", npy_only(lambda d: spit(os.path.join(d, "contacts.npy"), npy(
        "<i8", "(1, 2)", struct.pack("<2q", 3, 1))))),
    ("contacts.npy shape 1e18 rows", npy_only(lambda d: spit(os.path.join(d, "contacts.npy"), npy(
        "<i4", "(1000000000000000000, 2)", struct.pack("<2i", 3, 1))))),
    # temporaries must not be taken for results
    ("only temporaries left (a killed run)", lambda d: [os.rename(os.path.join(d, f), os.path.join(d, "." + f + ".tmp.99999"))
                                                       for f in os.listdir(d) if f != "summary.json"]),
]
for name, edit in hostile:
    folder_case(name, edit)

trace = slurp(os.path.join(base, "trace.csv")).decode()


def with_pivot(pivot):
    """trace.csv with the pivot of its first roll replaced."""
    lines = trace.splitlines()
    k = next(i for i, l in enumerate(lines) if l.split(",")[2] == "roll")
    fields = lines[k].split(",")
    fields[7] = str(pivot)
    lines[k] = ",".join(fields)
    return "\n".join(lines) + "\n"


trace_cases = [
    ("trace.csv truncated", replace("trace.csv", slurp(os.path.join(base, "trace.csv"))[:-7])),
    ("trace.csv disc id 0", replace("trace.csv", "disc,segment,kind,x0,y0,x1,y1,pivot,cx,cy,radius,dir\n0,1,fall,1,inf,1,2,0,0,0,0,0\n")),
    ("trace.csv disc past n", replace("trace.csv", "disc,segment,kind,x0,y0,x1,y1,pivot,cx,cy,radius,dir\n%d,1,fall,1,inf,1,2,0,0,0,0,0\n" % (n + 1))),
    ("trace.csv nan point", replace("trace.csv", "disc,segment,kind,x0,y0,x1,y1,pivot,cx,cy,radius,dir\n1,1,fall,nan,inf,1,2,0,0,0,0,0\n")),
    ("trace.csv unknown kind", replace("trace.csv", "disc,segment,kind,x0,y0,x1,y1,pivot,cx,cy,radius,dir\n1,1,jump,1,inf,1,2,0,0,0,0,0\n")),
    ("trace.csv pivot past n", replace("trace.csv", with_pivot(n + 9))),
    ("trace.csv a roll with pivot 0", replace("trace.csv", with_pivot(0))),
]
for name, edit in trace_cases:
    folder_case(name, edit, commands=("render --trace",))

# bare .mtx for percolate
bare = os.path.join(WORK, "bare")
os.makedirs(bare, exist_ok=True)
for name, text in [
    ("bare .mtx wall-wall entry", mtx_text("%d %d %d" % (N4, N4, len(entries) + 1), entries + ["%d %d" % (N4, N4 - 2)])),
    ("bare .mtx size 3 (no room for walls)", "%%MatrixMarket matrix coordinate pattern symmetric\n3 3 1\n2 1\n"),
    ("bare .mtx 1e18 entries declared", mtx_text("%d %d %d" % (N4, N4, 10**18), entries)),
]:
    path = os.path.join(bare, "m.mtx")
    spit(path, text)
    run("percolate FILE.mtx", name, ["percolate", path, "--runs", "2"], watch=[bare])

# commands given a folder that does not exist
nowhere = os.path.join(WORK, "nowhere")
pic = os.path.join(pictures, "x.png")
for args in (["validate", nowhere], ["analyze", nowhere], ["render", nowhere, "--out", pic],
             ["plot", nowhere, "--what", "coordination", "--out", pic], ["percolate", nowhere]):
    run("missing folder", args[0] + " on a missing folder", args, watch=[WORK], fresh=[pic])

with open(OUT, "w") as f:
    for r in results:
        f.write(json.dumps(r) + "\n")
bad = [r for r in results if r["outcome"] != "ok"]
print("bad inputs: %d tried, %d as expected, %d not (%s)" % (
    len(results), len(results) - len(bad), len(bad),
    ", ".join(sorted(set(r["outcome"] for r in bad))) or "none"))
