"""Every MATLAB snippet of README.md and docs/*.md (```matlab blocks, taken
from the docs here so that the two cannot drift) runs in Octave 7
(octave-cli) in a folder holding `out/` as the snippets expect: a packing
from `pourpack generate` with connectivity.txt, and `pourpack export --to
mat`. After each snippet the variables it defines are checked where the
docs promise something: P has a row per particle, A (the adjacency from
contacts.mtx) twice the contacts, a dense C equal to full(A).
Usage: check_doc_snippets.py POURPACK SCRATCH"""

import glob
import os
import re
import subprocess
import sys

import common

cli, scratch = sys.argv[1], sys.argv[2]
common.fresh(scratch)
octave = common.need_program("octave-cli", "apt-get install octave")
t = common.Failures()
root = os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..")
work = os.path.join(scratch, "doc-snippets")
out = os.path.join(work, "out")
os.makedirs(work, exist_ok=True)
if not os.path.exists(os.path.join(out, "summary.json")):
    common.run([cli, "generate", "--width", "100", "--height", "80", "--radius", "5", "--seed", "1", "--dense",
                "--quiet", "--out", out])
common.export(cli, out, "mat")
n = len(common.read_particles(out)[1])
contacts = len(common.read_contacts(out)[1])

CHECKS = f"""
if exist('P', 'var') && ~isstruct(P), assert(size(P, 1) == {n}, 'P has %d rows, want {n}', size(P, 1)); end
if exist('A', 'var'), assert(nnz(A) == {2 * contacts}, 'A has %d entries, want {2 * contacts}', nnz(A)); end
if exist('A', 'var') && exist('C', 'var') && ~issparse(C), assert(isequal(C(:, 1:{n + 4}), full(A)), 'C is not full(A)'); end
disp('SNIPPET OK');
"""

snippets = []
for doc in [os.path.join(root, "README.md")] + sorted(glob.glob(os.path.join(root, "docs", "*.md"))):
    with open(doc) as f:
        for k, block in enumerate(re.findall(r"```matlab\n(.*?)```", f.read(), re.S)):
            snippets.append((f"{os.path.relpath(doc, root)} snippet {k + 1}", block))
t.check(len(snippets) >= 3, f"expected the README's and docs/formats.md's MATLAB snippets, found {len(snippets)}")
for name, code in snippets:
    path = os.path.join(work, "snippet.m")
    with open(path, "w") as f:
        f.write(code + CHECKS)
    r = subprocess.run([octave, "--no-gui", "--norc", "--quiet", path], cwd=work, capture_output=True, text=True)
    # (Octave 7 may print "error: ignoring const execution_exception& while preparing to exit" at a normal exit.)
    ok = r.returncode == 0 and "SNIPPET OK" in r.stdout
    if t.check(ok, f"{name} in octave-cli: exit {r.returncode}: {r.stderr.strip()[-800:]}"):
        print(f"{name}: runs in Octave")
t.done("MATLAB snippets of the docs (octave-cli)")
