"""Formats the ensembles of scripts/make-3d-doc as docs/3d.md's table.

table.py TMP RUNS DOC: reads TMP/<case>/ensemble.json for the four cases and
replaces the part of DOC between <!-- table --> and <!-- /table -->."""
import json
import sys

tmp, runs, doc = sys.argv[1], int(sys.argv[2]), sys.argv[3]
cases = [
    ("mono", "R = 1, walls"),
    ("mono-periodic", "R = 1, periodic sides"),
    ("uniform", "R uniform on [0.5, 1], walls"),
    ("bidisperse", "R = 0.5 : 1, 70 % small by number, walls"),
]


def pm(m, digits):
    return f"{m['mean']:.{digits}f} ± {m['ci95']:.{digits}f}"


rows = []
hist_rows = []
for name, label in cases:
    e = json.load(open(f"{tmp}/{name}/ensemble.json"))
    m = e["metrics"]
    bw = e.get("boundary_width_rmax", {})
    width = lambda k: (f"{bw[k]:.1f}" if isinstance(bw.get(k), (int, float)) and bw[k] >= 0 else "–")
    rows.append(
        f"| {label} | {pm(m['n'], 0)} | {pm(m['packing_fraction'], 4)} | {pm(m['packing_fraction_interior'], 4)} "
        f"| {pm(m['f_mean'], 3)} | {m['f_min']['mean']:.1f}..{m['f_max']['mean']:.1f} "
        f"| {width('packing_fraction')} | {width('coordination')} |")
    h = {int(k): v for k, v in e["coordination_histogram"].items()}
    total = sum(h.values())
    cells = " | ".join(f"{100.0 * h.get(f, 0) / total:.1f}" for f in range(2, 12))
    cells += f" | {100.0 * sum(v for f, v in h.items() if f >= 12) / total:.1f}"
    hist_rows.append(f"| {label} | {total} | {cells} |")

table = [
    f"{runs} structures per case, 40 × 40 × 40 box (lid at 40, filled until 1000 consecutive discards), "
    "ensemble seed 1; ± is the 95 % confidence interval of the mean over the structures (Student t). "
    "Interior: farther than 4 Rmax from the floor, the side walls (none when periodic) and the top surface; "
    "the interior η is the exact sphere volume inside that window over its volume.",
    "",
    "| case | n | η (box) | η interior | mean coordination, interior | its range (mean min..max) "
    "| boundary width of η (Rmax) | of coordination (Rmax) |",
    "|---|---|---|---|---|---|---|---|",
    *rows,
    "",
    "Interior coordination histogram, pooled over the structures (% of the interior spheres):",
    "",
    "| case | spheres | " + " | ".join(f"f={f}" for f in range(2, 12)) + " | f≥12 |",
    "|---|---|" + "---|" * 11,
    *hist_rows,
]
text = open(doc).read()
start, end = text.index("<!-- table -->"), text.index("<!-- /table -->")
text = text[: start + len("<!-- table -->")] + "\n" + "\n".join(table) + "\n" + text[end:]
open(doc, "w").write(text)
