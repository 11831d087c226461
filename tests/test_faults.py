"""Faults (issue 17, item 6): an unreadable cached run (summary.json not JSON, a truncated
forces.csv) or an unreadable packing (cache or committed) is named in one line, kept aside
(<name>.corrupt-<time>) and treated as missing: the sweep runs or builds it again, never stops
with a traceback. No code runs: impact.run_case and slug.build are replaced."""
import glob
import gzip
import json
import os

import pytest

from harness.slug import build as slug
from harness.studies import sweep
from harness.slug.packing import Packing, sidecar_path, single_grain, stem
from harness.model.params import make_model

from test_sweep import runs  # noqa: F401  (the fixture: a fake run_case, results in tmp_path)

QUIET = dict(progress=lambda s: None)


def _unreadable_lines(capsys):
    return [l for l in capsys.readouterr().err.splitlines() if l.startswith("unreadable ")]


def _truncate(path, keep=0.5):
    data = open(path, "rb").read()
    open(path, "wb").write(data[:int(len(data) * keep)])
    return data


def test_truncated_summary_is_kept_aside_and_rerun(runs, capsys):
    c = sweep.case("yade", "sphere", 90, 1.0, "smoke")
    sweep.run([c], **QUIET)
    path = os.path.join(c.out_dir, "summary.json")
    _truncate(path)
    cut = open(path, "rb").read()
    s = sweep.run([c], **QUIET)[0]                     # no JSONDecodeError
    assert len(runs) == 2 and s["status"] == "ok"      # run again
    lines = _unreadable_lines(capsys)
    assert len(lines) == 1 and path in lines[0] and "JSONDecodeError" in lines[0], lines
    kept = glob.glob(path + ".corrupt-*")
    assert len(kept) == 1 and open(kept[0], "rb").read() == cut
    assert json.load(open(path))["case_key"] == c.key()
    sweep.run([c], **QUIET)
    assert len(runs) == 2                              # and now it is cached again


def test_truncated_forces_is_kept_aside_and_rerun(runs, capsys):
    c = sweep.case("liggghts", "sphere", 45, 1.0, "smoke")
    sweep.run([c], **QUIET)
    forces = os.path.join(c.out_dir, "forces.csv")
    with open(forces, "w") as f:
        f.write("t,iTz_over_I0,iTy_over_I0,Fz,Fy\n" + "".join(
            f"{i * 1e-7},{i * 1e-3},{i * 5e-4},1.0,0.5\n" for i in range(200)))
    sweep.run([c], **QUIET)
    assert len(runs) == 1 and not _unreadable_lines(capsys)   # a whole forces.csv: cached
    _truncate(forces, 0.73)                                   # cut inside a row
    sweep.run([c], **QUIET)
    assert len(runs) == 2
    lines = _unreadable_lines(capsys)
    assert len(lines) == 1 and "forces.csv is truncated" in lines[0], lines
    assert len(glob.glob(forces + ".corrupt-*")) == 1
    assert len(glob.glob(os.path.join(c.out_dir, "summary.json.corrupt-*"))) == 1
    assert sweep.cached(c) is not None


@pytest.fixture
def packings(tmp_path, monkeypatch):
    """the packing cache and the committed packings in tmp_path; slug.build gives a one-grain
    packing with the spec's key (no real build)."""
    monkeypatch.setattr(slug, "CACHE", str(tmp_path / "cache"))
    monkeypatch.setattr(slug, "COMMITTED", str(tmp_path / "committed"))
    built = []

    def fake_build(spec, progress=print):
        built.append(spec)
        m = make_model(grain=spec.grain)
        return single_grain(spec.grain, m.d_p, m.rho_p, (0, 0, 0), (1, 0, 0, 0), (0, 0, 0),
                            meta={"key": spec.key(), "seed": spec.seed, "d_p": m.d_p})
    monkeypatch.setattr(slug, "build", fake_build)
    return built


def _plant(path, spec, grain="rod3"):
    m = make_model(grain=grain)
    pk = single_grain(grain, m.d_p, m.rho_p, (0, 0, 0), (1, 0, 0, 0), (0, 0, 0),
                      meta={"key": spec.key(), "seed": spec.seed, "d_p": m.d_p})
    assert pk.store(stem(path)) == path
    assert Packing.fault(path) is None


def test_truncated_cached_packing_is_kept_aside_and_rebuilt(runs, packings, capsys):
    c = sweep.case("yade", "rod3", 45, 1.0, "smoke", seed=7)
    path = slug.cache_path(c.spec)
    _plant(path, c.spec)
    _truncate(path, 0.6)
    s = sweep.run([c], **QUIET)[0]
    assert s["status"] == "ok" and packings == [c.spec] and len(runs) == 1
    lines = _unreadable_lines(capsys)
    assert len(lines) == 1 and "packing.grains.csv.gz: truncated" in lines[0], lines
    assert len(glob.glob(os.path.dirname(path) + ".corrupt-*")) == 1    # the folder, kept
    assert slug.find(c.spec) == path and Packing.read(path).n_grains == 1


def test_committed_packing_cut_at_a_line_is_kept_aside(packings, capsys):
    """cut at a line end (numpy would read it as a smaller packing): the sidecar's row count
    tells; the packing's files are kept aside together and it is built again."""
    spec = slug.spec_for("rod3", "smoke", 1)
    c = slug.committed_path(spec, "smoke")
    _plant(c, spec)
    with gzip.open(c, "rt") as f:
        lines = f.readlines()
    with gzip.open(c, "wt") as f:
        f.writelines(lines[:-1])
    assert slug.find(spec) is None
    (line,) = _unreadable_lines(capsys)
    assert c in line and "0 rows, not 1" in line
    assert not os.path.exists(sidecar_path(c))
    assert sorted(os.path.basename(p).split(".corrupt-")[0]
                  for p in glob.glob(stem(c) + "*.corrupt-*")) == [
        "rod3_seed1.grains.csv.gz", "rod3_seed1.json"]
    assert slug.get(spec, progress=lambda s: None).startswith(slug.CACHE)
    assert packings == [spec]


def test_unreadable_committed_sidecar_is_kept_aside(packings, capsys):
    spec = slug.spec_for("sphere", "smoke", 1)
    c = slug.committed_path(spec, "smoke")
    _plant(c, spec, grain="sphere")
    _truncate(sidecar_path(c), 0.5)
    assert slug.find(spec) is None
    (line,) = _unreadable_lines(capsys)
    assert sidecar_path(c) in line and "JSONDecodeError" in line
