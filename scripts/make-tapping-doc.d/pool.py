"""Pools the runs of scripts/make-tapping-doc into docs/tapping.md's tables and figures.

pool.py TMP RUNS POURPACK CRYST FRAGMENT DOC: reads TMP/<case>/<seed>/<run>/{taps.csv,
summary.json,analysis.json,rdf.csv}, prints the tables, writes them to FRAGMENT, replaces
the part of DOC between <!-- tapping-results --> and <!-- /tapping-results --> and draws
docs/figures/tapping-curves-<case>.png, tapping-steady.png and tapping-rdf-order.png.

The Knight fits are fit_knight's (src/tapping/knight_fit.cpp), ported line for line; the
port is checked against the knight_fit that `pourpack tap` wrote into summary.json."""
import csv
import json
import math
import os
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

tmp, runs, pourpack, cryst, fragment, doc = (sys.argv[1], int(sys.argv[2]), sys.argv[3], int(sys.argv[4]),
                                            sys.argv[5], sys.argv[6])
FIGS = "docs/figures"
AMPS = ["0.05", "0.2", "1"]
LEVELS = [0.02, 0.05, 0.1, 0.2, 0.5, 1.0, 2.0]
CASES = [
    ("mono2", "2D, R = 7, 300 x 300, walls", "|ψ6|"),
    ("uniform2", "2D, R uniform on [3, 7], 300 x 300, walls", "|ψ6|"),
    ("mono3", "3D, R = 1, 2000 spheres, 16 x 16 periodic", "Q6"),
]
BRANCH_RUNS = {"mono2": 10, "uniform2": 5, "mono3": 5}
PER_LEVEL = {"mono2": 100, "uniform2": 100, "mono3": 20}

from scipy.stats import t as student_t  # noqa: E402 (python3-scipy, as matplotlib, from scripts/install-deps)


def t975(dof):
    """The two-sided 95 % quantile of Student's t."""
    return float(student_t.ppf(0.975, dof))


def estimate(values):
    """Mean and the half-width of its 95 % interval (Student t), as statistics.hpp."""
    v = [x for x in values if not math.isnan(x)]
    n = len(v)
    if n == 0:
        return float("nan"), float("nan")
    m = sum(v) / n
    if n < 2:
        return m, float("nan")
    s = math.sqrt(sum((x - m) ** 2 for x in v) / (n - 1))
    return m, t975(n - 1) * s / math.sqrt(n)


def read_taps(path):
    with open(path) as f:
        rows = list(csv.DictReader(f))
    return {k: [float(r[k]) for r in rows] for k in rows[0]}


# ------------------------------------------------------------------ Knight fit (port)


def _solve(t, rho, B, tau):
    sg = sgg = sr = sgr = 0.0
    n = float(len(t))
    for ti, ri in zip(t, rho):
        g = 1.0 / (1.0 + B * math.log1p(ti / tau))
        sg += g
        sgg += g * g
        sr += ri
        sgr += g * ri
    det = n * sgg - sg * sg
    if not abs(det) > 1e-300:
        return sr / n, 0.0, math.inf
    b = (n * sgr - sg * sr) / det
    a = (sr - b * sg) / n
    sse = 0.0
    for ti, ri in zip(t, rho):
        e = ri - (a + b / (1.0 + B * math.log1p(ti / tau)))
        sse += e * e
    if not (0.0 <= a <= 1.0 and abs(b) <= 1.0):
        sse = math.inf
    return a, -b, sse


def fit_knight(t, rho):
    best, lb, lt = math.inf, 0.0, 0.0
    x = math.log(1e-3)
    while x <= math.log(1e3) + 1e-9:
        y = math.log(1e-2)
        while y <= math.log(1e5) + 1e-9:
            sse = _solve(t, rho, math.exp(x), math.exp(y))[2]
            if sse < best:
                best, lb, lt = sse, x, y
            y += math.log(10.0) / 4
        x += math.log(10.0) / 4
    step = math.log(10.0) / 8
    while step > 1e-7:
        moves, moved = 0, True
        while moved and moves < 64:
            moved = False
            for c0, c1 in ((lb + step, lt), (lb - step, lt), (lb, lt + step), (lb, lt - step)):
                if c0 < math.log(1e-6) or c0 > math.log(1e6) or c1 < math.log(1e-4) or c1 > math.log(1e8):
                    continue
                sse = _solve(t, rho, math.exp(c0), math.exp(c1))[2]
                if sse < best:
                    best, lb, lt, moved = sse, c0, c1, True
            moves += 1
        step *= 0.5
    if not math.isfinite(best):
        return None
    a, d, sse = _solve(t, rho, math.exp(lb), math.exp(lt))
    return {"rho_f": a, "delta": d, "B": math.exp(lb), "tau": math.exp(lt), "rms": math.sqrt(sse / len(t))}


def degenerate(f):
    """A fit the law does not pin down: the least squares ran to the edge of the
    admissible region (rho_f at 0 or 1, |delta| >= 0.1) or of the search (B or tau
    within a factor 2 of its bounds 1e-6..1e6, 1e-4..1e8)."""
    return (f["rho_f"] <= 0.001 or f["rho_f"] >= 0.999 or abs(f["delta"]) >= 0.1 or f["B"] <= 2e-6
            or f["B"] >= 5e5 or f["tau"] <= 2e-4 or f["tau"] >= 5e7)


def knight(t, f):
    return f["rho_f"] - f["delta"] / (1.0 + f["B"] * math.log1p(t / f["tau"]))


# ------------------------------------------------------------------ pooling

out = []


def say(line=""):
    print(line)
    out.append(line)


def pm(m, h, digits=4):
    if math.isnan(m):
        return "–"
    if math.isnan(h):
        return f"{m:.{digits}f}"
    return f"{m:.{digits}f} ± {h:.{digits}f}"


checked = 0
worst = 0.0
curves = {}
say("### Compaction curves: the tables")
say()
say(f"{runs} structures per case (structure k: `generate --seed k`, tapped with `--seed k`); "
    "mean ± the 95 % interval of the mean (Student t) over the structures. ρ: interior packing "
    "fraction; Z: mean interior coordination; bond order: mean |ψ6| (2D) or Q6 (3D) of the "
    "interior particles. *End*: the mean over the last 10 % of the taps of each structure; "
    "Δρ = end − start, paired per structure. The Knight law "
    "ρ(t) = ρ_f − Δρ_∞ / (1 + B ln(1 + t/τ)) is fitted (fit_knight) to the mean curve, tap 0 included.")
say()
for name, label, bo in CASES:
    say(f"**{label}**")
    say()
    bq = bo.replace("|", "\\|")  # a pipe inside a Markdown table cell
    say(f"| A (Rmax) | taps | ρ start | ρ end | Δρ | Z start | Z end | {bq} start | {bq} end | Knight ρ_f | Δρ_∞ | B | τ | rms |")
    say("| ---: | ---: | --- | --- | --- | --- | --- | --- | --- | ---: | ---: | ---: | ---: | ---: |")
    for a in AMPS:
        per = [read_taps(os.path.join(tmp, name, str(s), "A" + a, "taps.csv")) for s in range(1, runs + 1)]
        n_taps = len(per[0]["tap"]) - 1
        tail = max(1, n_taps // 10)

        def end(r, key):
            return sum(r[key][-tail:]) / tail

        rho0 = estimate([r["packing_fraction_interior"][0] for r in per])
        rho1 = estimate([end(r, "packing_fraction_interior") for r in per])
        drho = estimate([end(r, "packing_fraction_interior") - r["packing_fraction_interior"][0] for r in per])
        z0 = estimate([r["coordination_mean"][0] for r in per])
        z1 = estimate([end(r, "coordination_mean") for r in per])
        b0 = estimate([r["bond_order"][0] for r in per])
        b1 = estimate([end(r, "bond_order") for r in per])
        mean = {k: [estimate([r[k][i] for r in per]) for i in range(n_taps + 1)]
                for k in ("packing_fraction_interior", "coordination_mean", "bond_order")}
        t = [float(i) for i in range(n_taps + 1)]
        fit = fit_knight(t, [m for m, _ in mean["packing_fraction_interior"]])
        curves[(name, a)] = (t, mean, fit)
        # The port against the C++ fit of structure 1 (summary.json).
        with open(os.path.join(tmp, name, "1", "A" + a, "summary.json")) as f:
            cpp = json.load(f)["tapping"]["knight_fit"]
        mine = fit_knight(t, per[0]["packing_fraction_interior"])
        if cpp is not None and mine is not None:
            checked += 1
            worst = max(worst, max(abs(mine[k] - cpp[k]) / max(abs(cpp[k]), 1e-300) for k in cpp))
        fit_cols = ("–",) * 5 if fit is None else (f"{fit['rho_f']:.4f}", f"{fit['delta']:.4f}", f"{fit['B']:.3g}",
                                                  f"{fit['tau']:.3g}", f"{fit['rms']:.1e}")
        if fit is not None and degenerate(fit):
            fit_cols = tuple(c + " †" for c in fit_cols[:4]) + fit_cols[4:]
            curves[(name, a)] = (t, mean, None)  # no curve drawn for a degenerate fit
        say(f"| {a} | {n_taps} | {pm(*rho0)} | {pm(*rho1)} | {pm(*drho)} | {pm(*z0, 3)} | {pm(*z1, 3)} | "
            f"{pm(*b0, 3)} | {pm(*b1, 3)} | " + " | ".join(fit_cols) + " |")
    say()
say("† The least squares of the Knight law ran to the edge of its admissible region (ρ_f at 0 or 1, "
    "|Δρ_∞| ≥ 0.1, or B or τ at the end of the search): the law does not describe that mean curve "
    "(a decompaction, or a curve flat within its noise), and these parameters mean nothing; the "
    "figures draw no Knight curve for it.")
say()
print(f"pool.py: the Knight fit port matches summary.json's knight_fit on {checked} runs "
      f"(largest relative difference {worst:.1e})", file=sys.stderr)

# Figures: the pooled curves per case, three amplitudes, 95 % bands, Knight curves.
colours = {"0.05": "#31688E", "0.2": "#35B779", "1": "#D1495B"}
for name, label, bo in CASES:
    fig, axes = plt.subplots(3, 1, figsize=(7.5, 9), sharex=True)
    for a in AMPS:
        t, mean, fit = curves[(name, a)]
        x = t[1:]
        for ax, key in zip(axes, ("packing_fraction_interior", "coordination_mean", "bond_order")):
            m = [v[0] for v in mean[key][1:]]
            h = [0.0 if math.isnan(v[1]) else v[1] for v in mean[key][1:]]
            ax.fill_between(x, [p - q for p, q in zip(m, h)], [p + q for p, q in zip(m, h)],
                            color=colours[a], alpha=0.25, linewidth=0)
            ax.plot(x, m, color=colours[a], linewidth=1.2, label=f"A = {a} Rmax")
            ax.axhline(mean[key][0][0], color="0.4", linestyle=":", linewidth=1)
        if fit is not None:
            axes[0].plot(x, [knight(v, fit) for v in x], color=colours[a], linestyle="--", linewidth=1)
    axes[0].set_ylabel("interior packing fraction")
    axes[1].set_ylabel("mean coordination Z")
    axes[2].set_ylabel(f"mean {bo}")
    axes[2].set_xlabel("tap t (log scale); dotted: the poured start, dashed: Knight fits of the means")
    axes[2].set_xscale("log")
    axes[0].legend(loc="best", fontsize=8)
    axes[0].set_title(f"{label}: mean of {runs} structures, 95 % bands")
    fig.tight_layout()
    fig.savefig(os.path.join(FIGS, f"tapping-curves-{name}.png"), dpi=110)
    plt.close(fig)

# ------------------------------------------------------------------ steady state against A

say("### Steady state against the amplitude")
say()
say("Each branch structure is tapped through the amplitude list "
    + ", ".join(f"{v:g}" for v in LEVELS) + " Rmax up, then down, then up again, K taps per level; "
    "the value of a level is the mean ρ over its last K/2 taps, then mean ± 95 % interval over the "
    "structures. *Constant A*: the *end* of the compaction runs above (the same amplitude from the start).")
say()
levels_all = LEVELS + LEVELS[-2::-1] + LEVELS[1:]
passes = [("up (irreversible)", 0, len(LEVELS)), ("down (reversible)", len(LEVELS), 2 * len(LEVELS) - 1),
          ("up again", 2 * len(LEVELS) - 1, len(levels_all))]
steady = {}
for name, label, _ in CASES:
    nb, k = BRANCH_RUNS[name], PER_LEVEL[name]
    per = [read_taps(os.path.join(tmp, name, str(s), "branch", "taps.csv")) for s in range(1, nb + 1)]
    assert all(len(r["tap"]) == 1 + k * len(levels_all) for r in per)
    say(f"**{label}**: {nb} structures, K = {k}")
    say()
    say("| A (Rmax) | up (irreversible) | down (reversible) | up again | constant A |")
    say("| ---: | --- | --- | --- | --- |")
    table = {}
    for p, (pname, lo, hi) in enumerate(passes):
        for j in range(lo, hi):
            a = levels_all[j]
            vals = []
            for r in per:
                seg = r["packing_fraction_interior"][1 + j * k + k // 2: 1 + (j + 1) * k]
                vals.append(sum(seg) / len(seg))
            table[(p, a)] = estimate(vals)
    steady[name] = table
    for a in LEVELS:
        const = "–"
        if f"{a:g}" in AMPS:
            per_c = [read_taps(os.path.join(tmp, name, str(s), "A" + f"{a:g}", "taps.csv")) for s in range(1, runs + 1)]
            tail = max(1, (len(per_c[0]["tap"]) - 1) // 10)
            const = pm(*estimate([sum(r["packing_fraction_interior"][-tail:]) / tail for r in per_c]))
        cells = [pm(*table[(p, a)]) if (p, a) in table else "–" for p in range(3)]
        say(f"| {a:g} | " + " | ".join(cells) + f" | {const} |")
    say()

fig, axes = plt.subplots(1, 3, figsize=(13, 4.2))
for ax, (name, label, _) in zip(axes, CASES):
    table = steady[name]
    for p, (pname, _, _), style in zip(range(3), passes, ("o-", "s--", "^:")):
        xs = [a for a in LEVELS if (p, a) in table]
        ax.errorbar(xs, [table[(p, a)][0] for a in xs], yerr=[table[(p, a)][1] for a in xs], fmt=style,
                    capsize=3, label=pname, markersize=4)
    ax.set_xscale("log")
    ax.set_xlabel("tap amplitude A (Rmax)")
    ax.set_ylabel("steady interior packing fraction")
    ax.set_title(label, fontsize=9)
    ax.legend(fontsize=7)
fig.tight_layout()
fig.savefig(os.path.join(FIGS, "tapping-steady.png"), dpi=110)
plt.close(fig)

# ------------------------------------------------------------------ order of equal discs


def read_rdf(path):
    with open(path) as f:
        rows = list(csv.DictReader(f))
    return [float(r["r"]) for r in rows], [float(r["g"]) for r in rows]


def peak(r, g, lo, hi):
    return max(gv for rv, gv in zip(r, g) if lo <= rv <= hi)


say("### Do equal discs crystallise?")
say()
say(f"{cryst} structures of the 2D R = 7 case, tapped 10⁴ times at A = 0.05 and at A = 1 Rmax. "
    "|ψ6| and ρ from `analyze` (interior), g(r) from `analyze --rdf` (bins of 6 Rmin/121 = 0.347, "
    "centres 5 Rmax inside): the height of its peaks at the hexagonal distances 2R, 2√3 R and 4R "
    "(the largest bin within ±0.1 R of each), and g between them at 3R (the mean over 2.8–3.2 R), "
    "which a crystal empties.")
say()
say("| packing | ρ | mean \\|ψ6\\| | g peak 2R | g at 3R | g peak 2√3R | g peak 4R |")
say("| --- | --- | --- | --- | --- | --- | --- |")
R = 7.0
rdfs = {}
paired = {}
for tag, sub in (("poured", "poured"), ("10⁴ taps, A = 0.05", "long-A0.05"), ("10⁴ taps, A = 1", "long-A1")):
    rho, psi, p1, mid, p2, p3 = [], [], [], [], [], []
    for s in range(1, cryst + 1):
        d = os.path.join(tmp, "mono2", str(s), sub)
        with open(os.path.join(d, "analysis.json")) as f:
            an = json.load(f)
        rho.append(an["packing_fraction_interior"])
        psi.append(an["psi6_mean"] if an["psi6_mean"] is not None else float("nan"))
        r, g = read_rdf(os.path.join(d, "rdf.csv"))
        rdfs.setdefault(tag, []).append((r, g))
        p1.append(peak(r, g, 1.9 * R, 2.1 * R))
        sel = [gv for rv, gv in zip(r, g) if 2.8 * R <= rv <= 3.2 * R]
        mid.append(sum(sel) / len(sel))
        p2.append(peak(r, g, (2 * math.sqrt(3) - 0.1) * R, (2 * math.sqrt(3) + 0.1) * R))
        p3.append(peak(r, g, 3.9 * R, 4.1 * R))
    paired[tag] = (rho, psi, mid, p3)
    say(f"| {tag} | {pm(*estimate(rho))} | {pm(*estimate(psi), 3)} | {pm(*estimate(p1), 1)} | "
        f"{pm(*estimate(mid), 2)} | {pm(*estimate(p2), 2)} | {pm(*estimate(p3), 2)} |")
say()
# Over the last 1000 of the 10^4 taps, from taps.csv: ρ and |ψ6| fluctuate from
# tap to tap (whole domains form and break up), so the state after the last tap
# is one draw; the time mean over the end of the run is the steady value.
say("ρ and |ψ6| fluctuate strongly from tap to tap in these small boxes (ordered domains form and "
    "break up again), so the last tap is one draw of them: the time mean over the last 1000 of the "
    "10⁴ taps (taps.csv), per structure, then mean ± 95 % interval over the structures:")
say()
say("| taps | ρ, last 1000 taps | mean \\|ψ6\\|, last 1000 taps | its spread within a run (std) |")
say("| --- | --- | --- | --- |")
for tag, sub in (("10⁴ taps, A = 0.05", "long-A0.05"), ("10⁴ taps, A = 1", "long-A1")):
    rho_t, psi_t, spread = [], [], []
    for s in range(1, cryst + 1):
        r = read_taps(os.path.join(tmp, "mono2", str(s), sub, "taps.csv"))
        a, b = r["packing_fraction_interior"][-1000:], r["bond_order"][-1000:]
        rho_t.append(sum(a) / len(a))
        mb = sum(b) / len(b)
        psi_t.append(mb)
        spread.append(math.sqrt(sum((x - mb) ** 2 for x in b) / (len(b) - 1)))
    say(f"| {tag} | {pm(*estimate(rho_t))} | {pm(*estimate(psi_t), 3)} | {pm(*estimate(spread), 3)} |")
say()
say("The change from the poured packing, paired per structure (mean ± 95 % interval):")
say()
say("| taps | Δρ | Δ mean \\|ψ6\\| | Δ g at 3R | Δ g peak 4R |")
say("| --- | --- | --- | --- | --- |")
base = paired["poured"]
for tag in ("10⁴ taps, A = 0.05", "10⁴ taps, A = 1"):
    cols = [estimate([b - a for a, b in zip(base[j], paired[tag][j])]) for j in range(4)]
    say(f"| {tag} | {pm(*cols[0])} | {pm(*cols[1], 3)} | {pm(*cols[2], 2)} | {pm(*cols[3], 2)} |")
say()

fig, ax = plt.subplots(figsize=(7.5, 4))
for tag, colour in (("poured", "#31688E"), ("10⁴ taps, A = 0.05", "#35B779"), ("10⁴ taps, A = 1", "#D1495B")):
    r = rdfs[tag][0][0]
    g = [sum(x[1][k] for x in rdfs[tag]) / len(rdfs[tag]) for k in range(len(r))]
    ax.plot([v / (2 * R) for v in r], g, color=colour, linewidth=1, label=tag)
for v in (1, math.sqrt(3), 2):
    ax.axvline(v, color="0.6", linestyle=":", linewidth=1)
ax.axhline(1, color="0.6", linestyle="--", linewidth=1)
ax.set_xlabel("r / 2R (dotted: hexagonal shells 1, √3, 2)")
ax.set_ylabel("g(r)")
ax.set_ylim(0, 8)
ax.set_title(f"g(r) of equal discs (R = 7), mean of {cryst} structures", fontsize=10)
ax.legend(fontsize=8)
fig.tight_layout()
fig.savefig(os.path.join(FIGS, "tapping-rdf-order.png"), dpi=110)
plt.close(fig)

text = "\n".join(out) + "\n"
with open(fragment, "w") as f:
    f.write(text)
with open(doc) as f:
    d = f.read()
start, stop = "<!-- tapping-results -->", "<!-- /tapping-results -->"
if start in d and stop in d:
    d = d[: d.index(start) + len(start)] + "\n" + text + d[d.index(stop):]
    with open(doc + ".tmp", "w") as f:
        f.write(d)
    os.replace(doc + ".tmp", doc)
else:
    print(f"pool.py: {doc} has no {start} ... {stop}: the tables are only in {fragment}", file=sys.stderr)
