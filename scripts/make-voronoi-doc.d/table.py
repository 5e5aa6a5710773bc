"""Pools the tessellations of scripts/make-voronoi-doc into docs/voronoi.md's tables.

table.py TMP RUNS RUNS3D FRAGMENT DOC: reads TMP/<case>/<seed>/{summary,voronoi}.json
and voronoi.csv, prints the tables, writes them to FRAGMENT and replaces the
part of DOC between <!-- neighbour-table --> and <!-- /neighbour-table -->."""
import csv
import json
import math
import sys

tmp, runs, runs3, fragment, doc = sys.argv[1], int(sys.argv[2]), int(sys.argv[3]), sys.argv[4], sys.argv[5]

try:
    from scipy.stats import t as student_t

    def t975(dof):
        return float(student_t.ppf(0.975, dof))
except ImportError:  # two-sided 95 % quantiles of Student's t
    _T = {1: 12.706, 2: 4.303, 3: 3.182, 4: 2.776, 5: 2.571, 6: 2.447, 7: 2.365, 8: 2.306, 9: 2.262,
          10: 2.228, 11: 2.201, 12: 2.179, 13: 2.160, 14: 2.145, 15: 2.131, 16: 2.120, 17: 2.110,
          18: 2.101, 19: 2.093, 20: 2.086, 24: 2.064, 29: 2.045, 39: 2.023, 49: 2.010}

    def t975(dof):
        return _T.get(dof) or _T[min((k for k in _T if k >= dof), default=49)]

cases2 = [
    ("mono", "poured, R = 7"),
    ("uniform", "poured, R uniform on [3, 7]"),
    ("bidisperse", "poured, R = 3.5 : 7, 70 % small"),
    ("rsa", "loose (RSA), R = 7"),
]
cases3 = [
    ("mono3d", "poured, R = 1, 20 × 20 base, 3000 spheres"),
    ("rsa3d", "loose (RSA), R = 1, 30 × 30 × 30"),
]


def mean_ci(values):
    k = len(values)
    m = sum(values) / k
    if k < 2:
        return m, float("nan")
    s = math.sqrt(sum((v - m) ** 2 for v in values) / (k - 1))
    return m, t975(k - 1) * s / math.sqrt(k)


def pm(values, digits):
    m, h = mean_ci(values)
    return f"{m:.{digits}f} ± {h:.{digits}f}"


def pooled_std(values):
    m = sum(values) / len(values)
    return math.sqrt(sum((v - m) ** 2 for v in values) / (len(values) - 1))


def quantile(sorted_values, q):
    i = q * (len(sorted_values) - 1)
    lo = math.floor(i)
    hi = min(lo + 1, len(sorted_values) - 1)
    return sorted_values[lo] + (i - lo) * (sorted_values[hi] - sorted_values[lo])


def gather(name, k):
    c = {"n": [], "eta": [], "nb": [], "lpf": [], "f": [], "hist": {}, "lpf_all": [], "nb_all": [],
         "f_all": [], "pairs": 0, "shared": 0, "tiling": 0.0, "interior": 0, "stopped": set()}
    for s in range(1, k + 1):
        d = f"{tmp}/{name}/{s}"
        summary = json.load(open(f"{d}/summary.json"))
        v = json.load(open(f"{d}/voronoi.json"))
        c["n"].append(summary["n"])
        c["eta"].append(summary["packing_fraction"])
        if "rsa" in summary:
            c["stopped"].add(summary["rsa"]["stopped_by"])
        c["nb"].append(v["neighbours"]["mean"])
        c["lpf"].append(v["local_packing_fraction"]["mean"])
        for key, count in v["neighbours"]["histogram"].items():
            c["hist"][int(key)] = c["hist"].get(int(key), 0) + count
        c["pairs"] += v["contacts"]["pairs"]
        c["shared"] += v["contacts"]["shared"]
        c["tiling"] = max(c["tiling"], abs(v["tiling"]["relative_error"]))
        f = []
        with open(f"{d}/voronoi.csv") as fh:
            for row in csv.DictReader(fh):
                if row["interior"] == "1":
                    f.append(int(row["contacts"]))
                    c["lpf_all"].append(float(row["local_packing_fraction"]))
                    c["nb_all"].append(int(row["neighbours"]))
        assert len(f) == v["interior_n"], (d, len(f), v["interior_n"])
        c["interior"] += len(f)
        c["f"].append(sum(f) / len(f))
        c["f_all"] += f
    c["lpf_all"].sort()
    return c


def shared_text(c):
    if c["pairs"] == 0:
        return "no contacts"
    return f"{c['shared']} of {c['pairs']} ({c['shared'] / c['pairs']:.6f})"


def rows(cases, k):
    out = []
    data = {}
    for name, label in cases:
        c = gather(name, k)
        data[name] = c
        lo, hi = min(c["hist"]), max(c["hist"])
        q = c["lpf_all"]
        out.append(
            f"| {label} | {k} | {pm(c['n'], 1)} | {pm(c['eta'], 4)} | {c['interior']} "
            f"| {pm(c['nb'], 3)} | {pooled_std(c['nb_all']):.3f} | {lo}..{hi} "
            f"| {pm(c['lpf'], 4)} | {pooled_std(q):.4f} | {quantile(q, 0.05):.3f} / {quantile(q, 0.5):.3f} / {quantile(q, 0.95):.3f} "
            f"| {pm(c['f'], 3)} | {shared_text(c)} | {c['tiling']:.0e} |")
    return out, data


header = ("| case | structures | n | η (box) | interior particles, pooled | Voronoi neighbours, interior mean "
          "| std (pooled) | range | local packing fraction, interior mean | std (pooled) | its 5 % / 50 % / 95 % quantiles "
          "| contact coordination, interior mean | contacts that are cell neighbours | tiling error (largest) |")
rule = "|---|---:|---:|---:|---:|---:|---:|---|---:|---:|---|---:|---|---:|"
rows2, data2 = rows(cases2, runs)
rows3, data3 = rows(cases3, runs3)

hist_cols = list(range(3, 10))
hist_rows = []
for name, label in cases2:
    h = data2[name]["hist"]
    total = sum(h.values())
    cells = [f"{100.0 * sum(v for f, v in h.items() if f <= 3) / total:.1f}"]
    cells += [f"{100.0 * h.get(f, 0) / total:.1f}" for f in hist_cols[1:-1]]
    cells.append(f"{100.0 * sum(v for f, v in h.items() if f >= 9) / total:.1f}")
    hist_rows.append(f"| {label} | {total} | " + " | ".join(cells) + " |")

# Contact coordination histogram of the interior (poured: 3..5 mostly; loose: 0).
fh_rows = []
for name, label in cases2 + cases3:
    c = data2.get(name) or data3[name]
    total = len(c["f_all"])
    cnt = {}
    for f in c["f_all"]:
        cnt[f] = cnt.get(f, 0) + 1
    cells = [f"{100.0 * cnt.get(f, 0) / total:.1f}" for f in range(0, 9)]
    cells.append(f"{100.0 * sum(v for f, v in cnt.items() if f >= 9) / total:.1f}")
    fh_rows.append(f"| {label} | {total} | " + " | ".join(cells) + " |")

rsa_eta = mean_ci(data2["rsa"]["eta"])
rsa3_eta = mean_ci(data3["rsa3d"]["eta"])
table = [
    f"Discs: {runs} structures per case (`generate --seed 1` … `--seed {runs}`), the paper's 512 × 512 box "
    "(walls, lid at 512; poured cases filled until 1000 consecutive discards, the loose one by `--method rsa` "
    f"until 100000 consecutive rejections: it reached η = {rsa_eta[0]:.4f} ± {rsa_eta[1]:.4f}, "
    "against the jamming limit 0.5471). "
    f"Spheres: {runs3} structures per case. ± is the 95 % confidence interval of the mean over the structures "
    "(Student t); \"std (pooled)\", the range and the quantiles are over all the interior particles of all the "
    "structures. Interior: farther than 4 Rmax from the walls, the floor and the lid or top surface. "
    "The contact coordination is voronoi.csv's `contacts` (the contact matrix's f_i, walls included) averaged "
    "over the interior particles.",
    "",
    header,
    rule,
    *rows2,
    "",
    "Interior Voronoi neighbour count, pooled over the structures (% of the interior discs):",
    "",
    "| case | discs | ≤ 3 | 4 | 5 | 6 | 7 | 8 | ≥ 9 |",
    "|---|---:|---:|---:|---:|---:|---:|---:|---:|",
    *hist_rows,
    "",
    f"Spheres ({runs3} structures per case; the loose packing reached η = {rsa3_eta[0]:.4f} ± {rsa3_eta[1]:.4f}, "
    "against the jamming limit 0.3841):",
    "",
    header,
    rule,
    *rows3,
    "",
    "Interior contact coordination f, pooled (% of the interior particles):",
    "",
    "| case | particles | f=0 | 1 | 2 | 3 | 4 | 5 | 6 | 7 | 8 | ≥ 9 |",
    "|---|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|",
    *fh_rows,
]
text_table = "\n".join(table) + "\n"
print(text_table)
open(fragment, "w").write(text_table)
text = open(doc).read()
start, end = text.index("<!-- neighbour-table -->"), text.index("<!-- /neighbour-table -->")
text = text[: start + len("<!-- neighbour-table -->")] + "\n" + text_table + text[end:]
open(doc, "w").write(text)
for name, c in list(data2.items()) + list(data3.items()):
    if c["stopped"]:
        print(f"{name}: rsa stopped by {sorted(c['stopped'])}", file=sys.stderr)
