#!/usr/bin/python3
"""Writes docs/reliability.md from a soak's results.

usage: report.py RESULTS.tsv BAD.jsonl SECONDS JOBS COMMIT WORK > reliability.md
RESULTS.tsv: the lines of scripts/soak.d/one; BAD.jsonl: bad_inputs.py's.
"""
import collections
import datetime
import json
import os
import platform
import sys

results_path, bad_path, seconds, jobs, commit, work = sys.argv[1:7]
seconds = float(seconds)

cases = []
with open(results_path) as f:
    for line in f:
        i, cat, box, g, v, n, ms, args = line.rstrip("\n").split("\t", 7)
        cases.append(dict(i=int(i), cat=cat, box=box, g=g, v=v, n=int(n) if n != "-" else 0, ms=int(ms), args=args))
cases.sort(key=lambda c: c["i"])
bad = [json.loads(l) for l in open(bad_path)] if os.path.exists(bad_path) else []


def crashed(status):
    return status not in ("0", "1", "2", "-", "124")


def kind(c):
    if crashed(c["g"]) or crashed(c["v"]):
        return "crash"
    if "124" in (c["g"], c["v"]):
        return "timeout"
    if c["g"] == "2":
        return "rejected"
    if c["g"] == "1":
        return "failed"
    if c["v"] == "0":
        return "valid"
    if c["v"] == "1":
        return "invalid"
    return "unreadable"  # validate exit 2 on generate's own folder


for c in cases:
    c["kind"] = kind(c)
count = collections.Counter(c["kind"] for c in cases)
packings = sum(1 for c in cases if c["g"] == "0")
discs = sum(c["n"] for c in cases)
ns = [c["n"] for c in cases if c["g"] == "0"]
cpu = "?"
try:
    for line in open("/proc/cpuinfo"):
        if line.startswith("model name"):
            cpu = line.split(":", 1)[1].strip()
            break
except OSError:
    pass

out = []
w = out.append
w("# Reliability: the soak")
w("")
w("`scripts/soak N` (not part of CI) runs N seeded packings, each `pourpack generate` then `pourpack validate`")
w("(every invariant of the model: inside, overlap, stable, matrix, radii), and a fixed list of bad inputs,")
w("and writes this page. Case *i* draws its command line from `random.Random(i)`")
w("(`scripts/soak.d/cases.py`), so `scripts/soak.d/cases.py N DIR` lists exactly the commands run here.")
w("A case that fails keeps its folder and outputs under the work folder (`--work`, default")
w("`$TMPDIR/pourpack-soak`).")
w("")
w("## Figures")
w("")
w("| | |")
w("| --- | --- |")
w("| run | %s UTC, commit `%s`, %s, %d parallel jobs (`xargs -P%d`), %s, %d cores |" % (
    datetime.datetime.utcnow().strftime("%Y-%m-%d %H:%M"), commit, platform.platform(terse=True), int(jobs), int(jobs),
    cpu, os.cpu_count() or 0))
w("| cases (N) | %d |" % len(cases))
w("| wall time | %.0f s (%.1f min) for the packings and the bad inputs |" % (seconds, seconds / 60))
w("| packings generated | %d (%d discs in all; %d to %d per packing) |" % (
    packings, discs, min(ns) if ns else 0, max(ns) if ns else 0))
w("| valid (`validate` exit 0) | **%d** |" % count["valid"])
w("| invalid (`validate` exit 1) | **%d** |" % count["invalid"])
w("| unreadable (`validate` exit 2 on generate's own folder) | %d |" % count["unreadable"])
w("| crashes (exit status other than 0, 1, 2, or a signal) | **%d** |" % count["crash"])
w("| timeouts | %d |" % count["timeout"])
w("| valid input refused by `generate` (exit 2) | %d |" % count["rejected"])
w("| `generate` failed (exit 1) | %d |" % count["failed"])
bad_ok = sum(1 for b in bad if b["outcome"] == "ok")
w("| bad inputs tried | %d: %d as expected, %d not |" % (len(bad), bad_ok, len(bad) - bad_ok))
w("")


def table(key, title):
    w("### By %s" % title)
    w("")
    w("| %s | cases | discs | valid | invalid | crashes | other |" % title)
    w("| --- | ---: | ---: | ---: | ---: | ---: | ---: |")
    groups = collections.defaultdict(list)
    for c in cases:
        groups[c[key]].append(c)
    for name in sorted(groups):
        g = groups[name]
        k = collections.Counter(c["kind"] for c in g)
        other = len(g) - k["valid"] - k["invalid"] - k["crash"]
        w("| %s | %d | %d | %d | %d | %d | %d |" % (name, len(g), sum(c["n"] for c in g), k["valid"], k["invalid"],
                                                  k["crash"], other))
    w("")


w("Distributions: `mono`, `uniform` (`--radius A:B`), `mixture` (2 or 3 radii, by number or by area), `normal`,")
w("`lognormal` (truncated, default or given range), `sieve` (four tabulated curves: fractions with a header, percent,")
w("gap-graded, CRLF line ends); `neck-*` adds `--neck r` (0 ≤ r < Rmin); `step-*` is the paper's stepped fall (`--method step`).")
w("Boxes: `ordinary` (8 to 60 Rmax wide, a lid, or an open top with `--count`), `exact2R` (width exactly 2R),")
w("`justwider` (2R·(1 + 2⁻⁵²) … 4R), `ratio20` (Rmax/Rmin = 20), `tiny` (1e-3 units wide), `huge` (1e6 units),")
w("`step` (small boxes for the stepped method). About 8 % of cases set `--eps`, 10 % `--format npy|both`.")
w("")
table("cat", "distribution")
table("box", "box")
times = sorted(c["ms"] for c in cases)
if times:
    w("Time per case (generate + validate, two process starts): median %d ms, 99th percentile %d ms, longest %d ms." % (
        times[len(times) // 2], times[min(len(times) - 1, int(0.99 * len(times)))], times[-1]))
    w("")
failures = [c for c in cases if c["kind"] != "valid"]


def details(c):
    """The checks validate failed, and the discards of the run (from its kept folder)."""
    checks, discards, attempts = [], None, None
    try:
        for line in open(os.path.join(work, "p", "%d.validate" % c["i"])):
            if line.startswith("FAIL"):
                checks.append(line.split()[1].rstrip(":"))
    except OSError:
        pass
    try:
        s = json.load(open(os.path.join(work, "p", str(c["i"]), "summary.json")))
        discards, attempts = s.get("discards"), s.get("attempts")
    except (OSError, ValueError):
        pass
    return checks, discards, attempts


w("### Cases that were not valid")
w("")
if not failures:
    w("None.")
else:
    by_check = collections.Counter()
    lid = collections.Counter()
    rows = []
    for c in failures:
        checks, discards, attempts = details(c)
        for k in checks or ["(none)"]:
            by_check[k] += 1
        lid["a lid" if "--height" in c["args"].split() else "an open top"] += 1
        share = "%.0f %%" % (100.0 * discards / attempts) if discards is not None and attempts else "?"
        rows.append("| %d | %s | %s | %d | %s | `pourpack generate %s --out DIR` |" % (
            c["i"], c["kind"], ", ".join(checks) or "-", c["n"], share, c["args"].replace(work, "WORK")))
    w("Failed checks: " + ", ".join("%s %d" % kv for kv in sorted(by_check.items())) + "; boxes: " +
      ", ".join("%s %d" % kv for kv in sorted(lid.items())) + ". *discarded* is the share of drawn discs that")
    w("did not fit (discards / attempts).")
    w("")
    w("| case | outcome | failed | discs | discarded | command |")
    w("| ---: | --- | --- | ---: | ---: | --- |")
    for r in rows[:100]:
        w(r)
    if len(failures) > 100:
        w("")
        w("(%d more in the work folder's results.tsv.)" % (len(failures) - 100))
w("")
w("## Bad inputs")
w("")
w("Each must exit with status 2, one line on stderr naming the bad value, and write nothing (no `--out`")
w("folder; the input folder unchanged, no picture, `analysis.json` or `percolation.*`); the few marked")
w("*(accept)* are odd but valid and must work. Outcomes: **ok** as expected; **accepted** exit 0 on input that")
w("should be refused; **wrote** refused but left files; **not-one-line** refused with more or less than one line")
w("on stderr; **wrong-status** exit 1; **crash** any other status or a signal; **refused** a valid case that failed.")
w("The hostile folders are copies of one valid folder (60 × 50, R uniform on [2, 4], `--format both`,")
w("`--trace 1,2`) with one file changed; each goes through every command that reads folders.")
w("")
outcomes = collections.Counter(b["outcome"] for b in bad)
w("%d runs: " % len(bad) + ", ".join("%s %d" % (k, v) for k, v in sorted(outcomes.items())) + ".")
w("")


def cell(b):
    text = str(b["status"])
    return text if b["outcome"] == "ok" else "%s **%s**" % (text, b["outcome"])


def message(b):
    msg = b["message"].replace(work, "WORK").replace("|", "\\|").replace("`", "'")
    if len(msg) > 110:
        msg = msg[:107] + "..."
    if b["written"] and b["expect"] != "accept":
        msg += " — wrote: " + ", ".join(b["written"])
    return msg


w("### Command lines")
w("")
w("| group | input | status | message (first line of stderr) |")
w("| --- | --- | --- | --- |")
for b in bad:
    if b["group"].startswith("folder: "):
        continue
    w("| %s | %s%s | %s | %s |" % (b["group"], b["name"].replace("|", "\\|"),
                                   " (accept)" if b["expect"] == "accept" else "", cell(b), message(b)))
w("")
w("### Hostile files in a folder")
w("")
commands = []
by_name = collections.OrderedDict()
for b in bad:
    if not b["group"].startswith("folder: "):
        continue
    c = b["group"][len("folder: "):]
    if c not in commands:
        commands.append(c)
    by_name.setdefault(b["name"], {})[c] = b
w("| file | " + " | ".join(commands) + " | message (first command) |")
w("| --- | " + " | ".join("---" for _ in commands) + " | --- |")
for name, row in by_name.items():
    first = next(iter(row.values()))
    w("| %s | " % name.replace("|", "\\|") + " | ".join(cell(row[c]) if c in row else "" for c in commands) +
      " | %s |" % message(first))
w("")
w("### Not as expected")
w("")
not_ok = [b for b in bad if b["outcome"] != "ok"]
if not not_ok:
    w("None.")
for b in not_ok:
    w("- %s, %s: `%s` → exit %d, %s" % (b["group"], b["name"], b["command"].replace(work, "WORK"), b["status"],
                                        b["outcome"]))
w("")
print("\n".join(out))
