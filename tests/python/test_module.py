"""The Python module against the `pourpack` program: the same seed gives the
same arrays bit for bit, the same files, the same figures and the same error
messages."""

import gc
import json
import os
import subprocess
import sys

import numpy as np
import pytest

import pourpack
from conftest import need


def run_cli(cli, *args, check=True):
    r = subprocess.run([cli, *map(str, args)], capture_output=True, text=True)
    if check and r.returncode != 0:
        raise AssertionError(f"pourpack {' '.join(map(str, args))}: exit {r.returncode}: {r.stderr}")
    return r


def cli_folder(cli, tmp_path, name, *args):
    out = tmp_path / name
    run_cli(cli, "generate", *args, "--quiet", "--out", out)
    return out


def assert_same_as_npy(p, folder):
    """particles.npy (id, x, y, (z), r) and contacts.npy (1-based, walls last)
    of the CLI's folder against the module's arrays, bitwise."""
    P = np.load(folder / "particles.npy")
    E = np.load(folder / "contacts.npy").astype(np.int64)
    assert P.shape[0] == p.n > 0
    assert (P[:, 0] == np.arange(1, p.n + 1)).all()
    assert (P[:, 1] == p.x).all() and (P[:, 2] == p.y).all()
    if p.dimension == 3:
        assert (P[:, 3] == p.z).all()
    assert (P[:, -1] == p.r).all()
    discs = E[:, 0] <= p.n
    assert (E[discs] - 1 == p.contacts).all()
    walls = E[~discs]
    expected = np.column_stack([walls[:, 1] - 1, walls[:, 0] - 1 - p.n])
    assert np.array_equal(expected, p.wall_contacts)


def test_default_packing_is_the_cli_one(cli, tmp_path):
    folder = cli_folder(cli, tmp_path, "cli", "--width", 512, "--height", 512, "--radius", 7, "--seed", 1,
                        "--format", "npy")
    p = pourpack.generate(width=512, height=512, radius=7, seed=1)
    assert p.n == 1347  # the main job's packing (README)
    assert_same_as_npy(p, folder)


@pytest.mark.parametrize("kw,args", [
    (dict(width=160, height=120, radius=(3, 7), seed=5), ["--width", 160, "--height", 120, "--radius", "3:7",
                                                          "--seed", 5]),
    (dict(width=150, height=150, mixture=[(3.5, .7), (7, .3)], by="area", seed=3),
     ["--width", 150, "--height", 150, "--mixture", "3.5:0.7,7:0.3", "--by", "area", "--seed", 3]),
    (dict(width=150, height=100, normal=(5, 1), periodic=True, seed=2),
     ["--width", 150, "--height", 100, "--normal", "5:1", "--periodic", "--seed", 2]),
    (dict(width=120, count=80, lognormal=(5, 0.2), method="step", seed=4),
     ["--width", 120, "--count", 80, "--lognormal", "5:0.2", "--method", "step", "--seed", 4]),
    (dict(width=150, height=150, radius=(3, 7), neck=0.5, eps=1e-3, max_failures=50, zone=2, seed=3),
     ["--width", 150, "--height", 150, "--radius", "3:7", "--neck", 0.5, "--eps", 0.001, "--max-failures", 50,
      "--zone", 2, "--seed", 3]),
    (dict(width=150, height=150, radius=(3, 7), rolling_angle=20, seed=4),
     ["--width", 150, "--height", 150, "--radius", "3:7", "--rolling-angle", 20, "--seed", 4]),
    (dict(width=512, height=512, radius=(3, 7), target_eta=0.75, seed=4),
     ["--width", 512, "--height", 512, "--radius", "3:7", "--target-eta", 0.75, "--seed", 4]),
    (dict(width=100, height=80, radius=4, method="step", dy=0.05, seed=6),
     ["--width", 100, "--height", 80, "--radius", 4, "--method", "step", "--dy", 0.05, "--seed", 6]),
    (dict(dim=3, width=40, depth=30, height=40, radius=(3, 5), seed=7),
     ["--dim", 3, "--width", 40, "--depth", 30, "--height", 40, "--radius", "3:5", "--seed", 7]),
    (dict(dim=3, width=50, count=60, radius=4, periodic=True, seed=8),
     ["--dim", 3, "--width", 50, "--count", 60, "--radius", 4, "--periodic", "--seed", 8]),
    (dict(dim=3, container="cylinder", cyl_radius=4, height=12, radius=(0.5, 1), seed=9),
     ["--dim", 3, "--container", "cylinder", "--cyl-radius", 4, "--height", 12, "--radius", "0.5:1", "--seed", 9]),
])
def test_same_seed_same_arrays_as_cli(cli, tmp_path, kw, args):
    folder = cli_folder(cli, tmp_path, "cli", *args, "--format", "npy")
    assert_same_as_npy(pourpack.generate(**kw), folder)


def test_save_writes_the_cli_folder(cli, tmp_path):
    args = ["--width", 200, "--height", 200, "--radius", "3:7", "--seed", 9, "--format", "both"]
    folder = cli_folder(cli, tmp_path, "cli", *args)
    p = pourpack.generate(width=200, height=200, radius=(3, 7), seed=9)
    mine = tmp_path / "deep" / "py"
    assert p.save(mine, format="both") == mine
    names = sorted(os.listdir(folder))
    assert names == sorted(os.listdir(mine))
    assert "connectivity.txt" in names and "summary.json" in names
    for name in names:
        if name != "summary.json":
            assert (folder / name).read_bytes() == (mine / name).read_bytes(), name
    a, b = (json.loads((f / "summary.json").read_text()) for f in (folder, mine))
    assert set(a.pop("timings")) == set(b.pop("timings")) == {"deposition_s", "contacts_s", "write_s"}
    b["parameters"]["distribution"]["radius"] = a["parameters"]["distribution"]["radius"]  # "3:7" either way
    assert a == b
    assert p.summary["files"] == a["files"]
    # The program reads and validates the module's folder.
    assert "valid" in run_cli(cli, "validate", mine).stdout


def test_sieve_and_trace_as_cli(cli, tmp_path):
    sieve = tmp_path / "sieve.csv"
    sieve.write_text("radius,passing\n3,0\n5,40\n7,100\n")
    folder = cli_folder(cli, tmp_path, "cli", "--width", 200, "--height", 150, "--sieve", sieve, "--by", "area",
                        "--trace", "3,7", "--seed", 12, "--format", "npy")
    p = pourpack.generate(width=200, height=150, sieve=sieve, by="area", trace=[3, 7], seed=12)
    assert_same_as_npy(p, folder)
    assert p.summary["traced"] == [3, 7]
    p.save(tmp_path / "py", format="npy")
    assert (tmp_path / "py" / "trace.csv").read_bytes() == (folder / "trace.csv").read_bytes()


def test_arrays_are_views_kept_alive(tmp_path):
    p = pourpack.generate(width=100, height=100, radius=5, seed=2)
    x1, x2 = p.x, p.x
    assert x1.__array_interface__["data"][0] == x2.__array_interface__["data"][0]  # no copy
    assert x1.base is not None and not x1.flags.writeable
    with pytest.raises(ValueError):
        x1[0] = 1.0
    c = p.contacts
    assert c.shape[1] == 2 and c.base is not None and (c[:, 0] > c[:, 1]).all()
    expected = p.x.copy()
    r = pourpack.generate(width=100, height=100, radius=5, seed=2).r  # its Packing is gone at once
    del p
    gc.collect()
    junk = [np.ones(1000) for _ in range(100)]  # reuse freed memory, if it were freed
    assert (x1 == expected).all() and (r == 5.0).all() and len(junk) == 100
    assert pourpack.generate(width=100, height=100, radius=5, seed=2).z is None


@pytest.mark.parametrize("kw,args", [
    (dict(width=-1), ["--width", -1]),
    (dict(width="abc"), ["--width", "abc"]),
    (dict(radius=(7, 3)), ["--radius", "7:3"]),
    (dict(radius=300), ["--radius", 300]),
    (dict(mixture=[(3, 0.5), (7, -1)]), ["--mixture", "3:0.5,7:-1"]),
    (dict(method="fast"), ["--method", "fast"]),
    (dict(format="xml"), ["--format", "xml"]),
    (dict(dim=4), ["--dim", 4]),
    (dict(depth=30), ["--depth", 30]),
    (dict(max_failures=0), ["--max-failures", 0]),
    (dict(eps=-1), ["--eps", -1]),
    (dict(neck=8), ["--neck", 8]),
    (dict(rolling_angle=90), ["--rolling-angle", 90]),
    (dict(target_eta=0.99), ["--target-eta", 0.99]),
    (dict(sieve="/nonexistent/sieve.csv"), ["--sieve", "/nonexistent/sieve.csv"]),
    (dict(by="volume"), ["--by", "volume"]),
    (dict(container="cylinder", cyl_radius=20), ["--container", "cylinder", "--cyl-radius", 20]),
    (dict(dim=3, container="cylinder", cyl_radius=5), ["--dim", 3, "--container", "cylinder", "--cyl-radius", 5]),
    (dict(dim=3, container="tube"), ["--dim", 3, "--container", "tube"]),
])
def test_bad_options_give_the_cli_message(cli, tmp_path, kw, args):
    r = run_cli(cli, "generate", *args, "--quiet", "--out", tmp_path / "never", check=False)
    assert r.returncode == 2
    with pytest.raises(ValueError) as e:
        pourpack.generate(**kw)
    assert r.stderr.strip() == "pourpack: " + str(e.value)
    assert not (tmp_path / "never").exists()


def test_unknown_keyword():
    with pytest.raises(TypeError, match="radus"):
        pourpack.generate(radus=3)


def test_save_into_unwritable_place_leaves_nothing(tmp_path):
    p = pourpack.generate(width=100, height=100, radius=5, seed=2)
    blocker = tmp_path / "file"
    blocker.write_text("not a folder")
    with pytest.raises(ValueError, match="save: cannot create folder"):
        p.save(blocker / "a" / "b")
    with pytest.raises(ValueError, match="exists and is not a folder"):
        p.save(blocker)
    with pytest.raises(ValueError, match="--format: 'xml'"):
        p.save(tmp_path / "bad-format", format="xml")
    assert sorted(os.listdir(tmp_path)) == ["file"] and blocker.read_text() == "not a folder"


def test_load_round_trip(tmp_path):
    p = pourpack.generate(dim=3, width=40, height=40, radius=(3, 5), seed=3)
    p.save(tmp_path / "f", format="npy")
    q = pourpack.load(tmp_path / "f")
    assert q.n == p.n and q.dimension == 3 and q.box == p.box
    for a in "xyzr":
        assert (getattr(q, a) == getattr(p, a)).all()
    assert (q.contacts == p.contacts).all() and (q.wall_contacts == p.wall_contacts).all()
    assert q.walls == ["floor", "left", "right", "front", "back", "lid"]
    assert q.summary == p.summary
    with pytest.raises(ValueError, match="is not a folder"):
        pourpack.load(tmp_path / "nothing-here")
    (tmp_path / "empty").mkdir()
    with pytest.raises(ValueError, match="summary.json"):
        pourpack.load(tmp_path / "empty")


def test_adjacency_is_contacts_mtx(cli, tmp_path):
    sparse = need("scipy.sparse")
    sio = need("scipy.io")
    folder = cli_folder(cli, tmp_path, "cli", "--width", 200, "--height", 150, "--radius", "3:7", "--seed", 4)
    p = pourpack.generate(width=200, height=150, radius=(3, 7), seed=4)
    A = p.adjacency()
    assert isinstance(A, sparse.csr_matrix) and A.shape == (p.n + 4, p.n + 4)
    M = sio.mmread(str(folder / "contacts.mtx")).tocsr()
    assert M.shape == A.shape and (abs(M - A) != 0).nnz == 0
    assert A.nnz == 2 * (len(p.contacts) + len(p.wall_contacts))
    B = p.adjacency(walls=False)
    assert B.shape == (p.n, p.n) and (np.asarray(B.sum(axis=1)).ravel() == p.coordination).all()


def test_analyze_is_cli_analysis_json(cli, tmp_path):
    folder = cli_folder(cli, tmp_path, "cli", "--width", 300, "--height", 200, "--mixture", "3.5:0.7,7:0.3",
                        "--seed", 6)
    j = json.loads(run_cli(cli, "analyze", folder, "--json").stdout)
    p = pourpack.generate(width=300, height=200, mixture=[(3.5, 0.7), (7, 0.3)], seed=6)
    a = pourpack.analyze(p)
    assert set(a) == set(j)
    for key in ("n", "packing_fraction", "packing_fraction_interior", "packing_fraction_union", "interior_n",
                "window", "wall_contacts", "zone", "rmin", "rmax", "polydisperse", "by_radius"):
        assert a[key] == j[key], key
    assert a["coordination"] == j["coordination"] and a["coordination_all"] == j["coordination_all"]
    for key in ("d_lo", "packing_fraction", "count", "mean_coordination"):
        assert a["profiles"][key].tolist() == j["profiles"][key], key
    assert pourpack.analyze(p, zone=2)["zone"] == 2 and pourpack.analyze(p, zone=2)["interior_n"] > a["interior_n"]
    with pytest.raises(ValueError) as e:
        pourpack.analyze(p, zone=-1)
    r = run_cli(cli, "analyze", folder, "--zone", -1, check=False)
    assert r.returncode == 2 and r.stderr.strip() == "pourpack: " + str(e.value)


def test_validate_passes_and_can_fail(tmp_path):
    p = pourpack.generate(width=150, height=150, radius=(3, 7), seed=8)
    v = pourpack.validate(p)
    assert v["ok"] and v["radii_checked"]
    assert set(v["checks"]) == {"inside", "overlap", "stable", "matrix", "radii"}
    # A moved disc: its contacts and its support no longer hold.
    p.save(tmp_path / "f")
    lines = (tmp_path / "f" / "particles.csv").read_text().splitlines()
    i, x, y, r = lines[50].split(",")
    lines[50] = ",".join([i, repr(float(x) + 0.5 * float(r)), y, r])
    (tmp_path / "f" / "particles.csv").write_text("\n".join(lines) + "\n")
    bad = pourpack.validate(pourpack.load(tmp_path / "f"))
    assert not bad["ok"] and bad["checks"]["matrix"]["failures"] > 0 and bad["checks"]["matrix"]["examples"]


def test_percolate_is_cli(cli, tmp_path):
    folder = cli_folder(cli, tmp_path, "cli", "--width", 200, "--height", 200, "--radius", "3:7", "--seed", 2)
    j = json.loads(run_cli(cli, "percolate", folder, "--runs", 20, "--direction", "both", "--top-zone", 1,
                           "--out", tmp_path / "perc", "--json").stdout)
    p = pourpack.generate(width=200, height=200, radius=(3, 7), seed=2)
    q = pourpack.percolate(p, runs=20, direction="both", top_zone=1)
    for d in ("vertical", "horizontal"):
        assert q["thresholds"][d] == j["thresholds"][d]
    assert 0.3 < q["threshold"]["mean"] < 0.9
    assert len(q["curve"]["p"]) == 201 and q["curve"]["R_vertical"][-1] == pytest.approx(1.0)
    assert q["cluster_sizes"]["size"].tolist() == j["cluster_sizes"]["size"]
    assert q["fractal"]["mass_radius"]["dimension"] == j["fractal"]["mass_radius"]["dimension"]
    # Threads split the runs; the sums are exact, so nothing changes.
    t = pourpack.percolate(p, runs=20, direction="both", top_zone=1, threads=3)
    for k in ("P_inf", "S", "R_vertical", "R_horizontal"):
        assert t["curve"][k].tobytes() == q["curve"][k].tobytes()
    assert t["thresholds"] == q["thresholds"]
    with pytest.raises(ValueError, match="--threads"):
        pourpack.percolate(p, threads=0)
    c = pourpack.percolate(p, runs=5, conducting="r<5")
    assert 0 < c["conducting"]["conducting"] < p.n
    with pytest.raises(ValueError, match="--direction: 'depth'"):
        pourpack.percolate(p, direction="depth")


def test_ensemble_is_cli_and_thread_independent(cli, tmp_path):
    run_cli(cli, "ensemble", "--runs", 4, "--threads", 2, "--width", 120, "--height", 120, "--radius", "3:6",
            "--seed", 11, "--quiet", "--out", tmp_path / "e")
    j = json.loads((tmp_path / "e" / "ensemble.json").read_text())
    rows = np.genfromtxt(tmp_path / "e" / "runs.csv", delimiter=",", names=True)
    one = pourpack.ensemble(runs=4, threads=1, width=120, height=120, radius=(3, 6), seed=11)
    two = pourpack.ensemble(runs=4, threads=2, width=120, height=120, radius=(3, 6), seed=11)
    assert one["metrics"] == two["metrics"] == j["metrics"]
    assert one["coordination_histogram"] == j["coordination_histogram"]
    for name in rows.dtype.names:
        assert (one["per_run"][name] == rows[name]).all(), name
    with pytest.raises(ValueError, match="--threads must be 1..1024"):
        pourpack.ensemble(runs=2, threads=0)
    with pytest.raises(ValueError, match="--runs must be >= 1"):
        pourpack.ensemble(runs=0)


def test_threads_give_the_same_packings():
    """The C++ work runs without the GIL: packings made in Python threads at
    once are those made one after another."""
    from concurrent.futures import ThreadPoolExecutor

    def make(seed):
        p = pourpack.generate(width=200, height=200, radius=(3, 7), seed=seed)
        return p.x.copy(), p.contacts.copy()

    serial = [make(s) for s in range(1, 5)]
    with ThreadPoolExecutor(max_workers=2) as pool:
        threaded = list(pool.map(make, range(1, 5)))
    for (x1, c1), (x2, c2) in zip(serial, threaded):
        assert (x1 == x2).all() and (c1 == c2).all()


@pytest.mark.parametrize("ci,outcome", [("true", "failed"), ("", "skipped")])
def test_missing_package_skips_but_fails_under_ci(tmp_path, ci, outcome):
    """conftest.need: a missing optional package skips the test, except under
    CI=true, where it fails."""
    here = os.path.dirname(os.path.abspath(__file__))
    (tmp_path / "test_missing.py").write_text(
        f"import sys\nsys.path.insert(0, {here!r})\nfrom conftest import need\n\n"
        "def test_it():\n    need('no_such_package_pourpack')\n")
    env = dict(os.environ, CI=ci)
    r = subprocess.run([sys.executable, "-m", "pytest", "-p", "no:cacheprovider", "-q", "-rs", str(tmp_path)],
                       capture_output=True, text=True, env=env, cwd=tmp_path)
    assert f"1 {outcome}" in r.stdout, r.stdout
    assert "no_such_package_pourpack is not installed" in r.stdout


def plain(value):
    """numpy arrays as lists and NaN as None: a result as its JSON file has it."""
    if isinstance(value, dict):
        return {k: plain(v) for k, v in value.items()}
    if isinstance(value, (list, tuple, np.ndarray)):
        return [plain(v) for v in (value.tolist() if isinstance(value, np.ndarray) else value)]
    if isinstance(value, float) and value != value:
        return None
    return value


@pytest.fixture(scope="module")
def small_folder(cli, tmp_path_factory):
    out = tmp_path_factory.mktemp("small") / "f"
    run_cli(cli, "generate", "--width", 150, "--height", 150, "--radius", "3:7", "--seed", 4, "--quiet", "--out", out)
    return out


@pytest.mark.parametrize("kw,args", [
    (dict(zone=-1), ["--zone", -1]),
    (dict(zone="abc"), ["--zone", "abc"]),
    (dict(zone=2e6), ["--zone", "2000000.0"]),
    (dict(profile_bin=0), ["--profile-bin", 0]),
    (dict(profile_bin="x"), ["--profile-bin", "x"]),
])
def test_bad_analyze_options_give_the_cli_message(cli, small_folder, kw, args):
    r = run_cli(cli, "analyze", small_folder, *args, check=False)
    assert r.returncode == 2 and r.stderr.count("\n") == 1
    with pytest.raises(ValueError) as e:
        pourpack.analyze(pourpack.load(small_folder), **kw)
    assert r.stderr.strip() == "pourpack: " + str(e.value)


@pytest.mark.parametrize("kw,args", [
    (dict(direction="foo"), ["--direction", "foo"]),
    (dict(direction="vertical,sideways"), ["--direction", "vertical,sideways"]),
    (dict(direction="depth"), ["--direction", "depth"]),
    (dict(direction=["vertical", "vertical"]), ["--direction", "vertical,vertical"]),
    (dict(direction=["horizontal", "depth"]), ["--direction", "horizontal,depth"]),
    (dict(top_zone=-1), ["--top-zone", -1]),
    (dict(top_zone="high"), ["--top-zone", "high"]),
    (dict(at=2), ["--at", 2]),
    (dict(runs=0), ["--runs", 0]),
    (dict(runs=2.5), ["--runs", 2.5]),
    (dict(points=1), ["--points", 1]),
    (dict(seed=-3), ["--seed", -3]),
    (dict(conducting="q<3"), ["--conducting", "q<3"]),
])
def test_bad_percolate_options_give_the_cli_message(cli, small_folder, tmp_path, kw, args):
    never = tmp_path / "never"
    r = run_cli(cli, "percolate", small_folder, *args, "--out", never, check=False)
    assert r.returncode == 2 and r.stderr.count("\n") == 1
    with pytest.raises(ValueError) as e:
        pourpack.percolate(pourpack.load(small_folder), **kw)
    assert r.stderr.strip() == "pourpack: " + str(e.value)
    assert not never.exists()


@pytest.mark.parametrize("gen,perc,kw", [
    (["--width", 200, "--height", 200, "--radius", "3:7", "--seed", 2],
     ["--runs", 10, "--direction", "both", "--top-zone", 1, "--at", 0.55],
     dict(runs=10, direction="both", top_zone=1, at=0.55)),
    (["--width", 150, "--height", 150, "--radius", "3:7", "--seed", 4],
     ["--runs", 5, "--direction", "vertical,horizontal", "--conducting", "r<5"],
     dict(runs=5, direction=["vertical", "horizontal"], conducting="r<5")),
    (["--dim", 3, "--width", 24, "--count", 60, "--radius", "2:3", "--periodic", "--seed", 8],
     ["--runs", 6, "--direction", "all", "--bond", "--top-zone", 1],
     dict(runs=6, direction="all", mode="bond", top_zone=1)),
])
def test_percolate_has_every_field_of_percolation_json(cli, tmp_path, gen, perc, kw):
    folder = cli_folder(cli, tmp_path, "cli", *gen)
    run_cli(cli, "percolate", folder, *perc, "--out", tmp_path / "perc")
    j = json.loads((tmp_path / "perc" / "percolation.json").read_text())
    for key in ("version", "input", "input_kind", "timings", "files"):
        j.pop(key)
    q = pourpack.percolate(pourpack.load(folder), **kw)
    curve = q.pop("curve")
    assert j.pop("curve").startswith("canonical: ")  # the file describes the curve; the module gives it
    assert plain(q) == j
    if "--dim" in gen:
        assert q["spanning"] == {"vertical": "floor to lid", "horizontal": "wraps around x", "depth": "wraps around y"}
        assert q["periodic"] and q["dimension"] == 3 and q["directions"] == ["vertical", "horizontal", "depth"]
    else:
        assert "spanning" not in q  # a 2D box with walls, as the program writes it
    if "--at" in perc:
        assert q["fractal"]["fit"] == {"min_spacings": 2.0, "max_extent": 0.25}
        assert q["cluster_sizes"]["p"] == 0.55 and isinstance(q["fractal"]["mass_radius"]["r"], np.ndarray)
    if "--conducting" in perc:
        c = q["conducting"]
        assert 0 < c["conducting"] < c["discs"]
        for d in ("vertical", "horizontal"):
            assert c[d]["spanning_fraction"] == c[d]["spanning_cluster"] / c["conducting"]
    # The curve is percolation.csv's, column by column.
    rows = np.genfromtxt(tmp_path / "perc" / "percolation.csv", delimiter=",", names=True)
    assert list(curve) == list(rows.dtype.names)
    for name in rows.dtype.names:
        assert np.allclose(curve[name], rows[name], rtol=1e-9, atol=0, equal_nan=True), name


def test_ensemble_keep_writes_the_cli_run_folders(cli, tmp_path):
    args = dict(width=100, height=100, radius=(3, 6), seed=2, format="both")
    run_cli(cli, "ensemble", "--runs", 3, "--threads", 2, "--width", 100, "--height", 100, "--radius", "3:6",
            "--seed", 2, "--format", "both", "--keep", "--quiet", "--out", tmp_path / "cli")
    e = pourpack.ensemble(runs=3, threads=2, keep=tmp_path / "deep" / "py", **args)
    kept = tmp_path / "deep" / "py"
    assert sorted(os.listdir(kept)) == ["run-0001", "run-0002", "run-0003"]
    for run in os.listdir(kept):
        names = sorted(os.listdir(kept / run))
        assert names == sorted(os.listdir(tmp_path / "cli" / run)) and "particles.npy" in names
        for name in names:
            assert (kept / run / name).read_bytes() == (tmp_path / "cli" / run / name).read_bytes(), (run, name)
    assert e["per_run"]["n"].tolist() == [pourpack.load(kept / r).n for r in sorted(os.listdir(kept))]
    blocker = tmp_path / "file"
    blocker.write_text("x")
    with pytest.raises(ValueError, match="keep: '.*file' exists and is not a folder"):
        pourpack.ensemble(runs=1, keep=blocker, **args)


@pytest.mark.parametrize("dim", [2, 3])
def test_rsa_as_cli_and_valid(cli, tmp_path, dim):
    # Random sequential addition (generate --method rsa): the same arrays as
    # the CLI's, and valid with stability not applicable (no gravity).
    target = 0.3 if dim == 2 else 0.2
    kw = dict(width=20, height=20, radius=1, seed=4, method="rsa", target_fraction=target, dim=dim)
    args = ["--width", 20, "--height", 20, "--radius", 1, "--seed", 4, "--method", "rsa",
            "--target-fraction", target, "--dim", dim, "--format", "npy"]
    if dim == 3:
        kw["depth"] = 20
        args += ["--depth", 20]
    p = pourpack.generate(**kw)
    assert p.summary["parameters"]["method"] == "rsa"
    assert p.summary["rsa"]["target_reached"] is True
    assert_same_as_npy(p, cli_folder(cli, tmp_path, "rsa", *args))
    v = pourpack.validate(p)
    assert v["ok"], v
    with pytest.raises(ValueError, match="target"):
        pourpack.generate(**{**kw, "target_fraction": 1.5})


@pytest.mark.parametrize("args", [
    ["--width", 150, "--height", 150, "--radius", "3:7", "--seed", 5],
    ["--width", 120, "--radius", 5, "--periodic", "--count", 150, "--seed", 3],
    ["--dim", 3, "--width", 8, "--depth", 8, "--height", 8, "--radius", 1, "--seed", 2, "--zone", 1],
    ["--dim", 3, "--width", 8, "--depth", 6, "--radius", "0.5:1", "--periodic", "--count", 80, "--seed", 7,
     "--zone", 1],
])
def test_voronoi_is_cli(cli, tmp_path, args):
    # The module's tessellation is the program's: voronoi.json's figures and
    # voronoi.csv's columns bit for bit; the cells tile the box and every
    # contact pair is a pair of cell neighbours.
    folder = cli_folder(cli, tmp_path, "v", *args)
    run_cli(cli, "voronoi", folder)
    p = pourpack.load(folder)
    v = pourpack.voronoi(p, cells=True)
    j = json.loads((folder / "voronoi.json").read_text())
    assert plain({k: x for k, x in v.items() if k not in ("particles", "cells")}) == j
    q = v["particles"]
    csv = np.loadtxt(folder / "voronoi.csv", delimiter=",", skiprows=1)
    assert csv.shape == (p.n, 7)
    assert (csv[:, 0] == np.arange(1, p.n + 1)).all()
    for k, name in enumerate(("measure", "local_packing_fraction", "neighbours", "contacts", "contacts_shared",
                              "interior"), start=1):
        assert (csv[:, k] == q[name]).all(), name
    assert q["interior"].dtype == bool and q["interior"].any()
    box = j["tiling"]["box_measure"]
    assert abs(q["measure"].sum() - box) <= 1e-9 * box
    off, ids = q["neighbour_offsets"], q["neighbour_ids"]
    assert off[0] == 0 and off[-1] == len(ids) and (np.diff(off) == q["neighbours"]).all()
    neighbours = [set(ids[off[i]:off[i + 1]].tolist()) for i in range(p.n)]
    assert all(i in neighbours[k] for i in range(p.n) for k in neighbours[i])
    assert all(int(b) in neighbours[int(a)] for a, b in p.contacts)
    c = v["cells"]
    assert c["cell_faces"][0] == 0 and len(c["cell_faces"]) == p.n + 1
    assert len(c["face_neighbour"]) == len(c["face_extent"]) == c["cell_faces"][-1]
    assert c["vertices"].shape == (c["face_vertices"][-1], p.dimension)
    # Without cells: the same figures, no geometry.
    w = pourpack.voronoi(p)
    assert "cells" not in w and (w["particles"]["measure"] == q["measure"]).all()


def test_voronoi_bad_zone_is_the_cli_message(cli, small_folder):
    r = run_cli(cli, "voronoi", small_folder, "--zone", -2, check=False)
    assert r.returncode == 2 and r.stderr.count("\n") == 1
    with pytest.raises(ValueError) as e:
        pourpack.voronoi(pourpack.load(small_folder), zone=-2)
    assert r.stderr.strip() == "pourpack: " + str(e.value)
