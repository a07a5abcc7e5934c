"""Damaged intermediate files, changed results and an unusable kernel cache: one clear line each."""

import os
import random
import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest

from cutterdyn.intermediates import IntermediateError, read_document, read_table
from cutterdyn.files import read_json, verify_tree, write_csv, write_json


HOPF = ("variant", "system", "Kc", "R0", "omega0", "kind", "boundary")


def _hopf(path: Path) -> Path:
    write_csv([{"variant": "printed", "system": "controlled", "Kc": 1.5, "R0": 0.0565, "omega0": 6.12,
                "kind": "hopf", "boundary": True}], HOPF, path)
    return path


def test_a_good_table_and_a_legitimately_empty_one(tmp_path):
    assert read_table(_hopf(tmp_path / "h.csv"), "hopf_points")[0]["kind"] == "hopf"
    write_csv([], HOPF, tmp_path / "none.csv")  # a stage that found nothing writes the header
    assert read_table(tmp_path / "none.csv", "hopf_points") == []


@pytest.mark.parametrize("damage, message", [
    (lambda t: "", "is empty"),
    (lambda t: t[: len(t) // 2], "cells or fewer|not a finite|is empty"),
    (lambda t: "\x00garbage;;;\n1,2\n", "lacks the column"),
    (lambda t: t.replace("0.0565", "nan"), "column R0 = 'nan' is not a finite number"),
    (lambda t: t.replace("0.0565", ""), "column R0 = '' is not a finite number"),
])
def test_each_kind_of_damage_to_a_table_names_the_file(tmp_path, damage, message):
    p = _hopf(tmp_path / "hopf_points.csv")
    p.write_text(damage(p.read_text()))
    with pytest.raises(IntermediateError, match=message) as exc:
        read_table(p, "hopf_points")
    assert str(p) in str(exc.value) and "\n" not in str(exc.value)


@pytest.mark.parametrize("damage, message", [
    (lambda t: "", "is empty"),
    (lambda t: t[: len(t) // 2], "not valid JSON at line"),
    (lambda t: "[1, 2]", "must hold a JSON object"),
    (lambda t: t.replace('"K": 4.0', '"K": NaN'), "parameters.K = nan is not a finite number"),
])
def test_each_kind_of_damage_to_a_document_names_the_file(tmp_path, damage, message):
    from cutterdyn.model.symbols import PARAMETER_NAMES

    p = tmp_path / "parameters.json"
    write_json({"parameters": {n: 4.0 if n == "K" else 1.0 for n in PARAMETER_NAMES}, "provenance": {},
                "title": "t"}, p)
    p.write_text(damage(p.read_text()))
    with pytest.raises(IntermediateError, match=message) as exc:
        read_document(p, "parameters")
    assert str(p) in str(exc.value)


def test_the_generic_json_reader_names_a_truncated_file(tmp_path):
    write_json({"a": [1, 2, 3]}, tmp_path / "fit.json")
    (tmp_path / "fit.json").write_text((tmp_path / "fit.json").read_text()[:5])
    with pytest.raises(IntermediateError, match="fit.json: is not valid JSON"):
        read_json(tmp_path / "fit.json")


def test_a_file_changed_behind_snakemakes_back_is_found(tmp_path):
    results = tmp_path / "results" / "stability"
    results.mkdir(parents=True)
    p = _hopf(results / "hopf_points.csv")
    verify_tree(tmp_path / "results")  # as written: passes
    st = p.stat()
    p.write_text(p.read_text().replace("6.12", "6.13"))
    os.utime(p, ns=(st.st_atime_ns, st.st_mtime_ns))  # the modification time kept
    with pytest.raises(IntermediateError, match="hopf_points.csv: was changed after its stage wrote it"):
        verify_tree(tmp_path / "results")


@pytest.mark.parametrize("value", ["", "FILE", "/proc/no/such/dir"])
@pytest.mark.slow
def test_an_unusable_kernel_cache_warns_and_compiles_elsewhere(tmp_path, value):
    if value == "FILE":
        value = str(tmp_path / "a-file")
        Path(value).write_text("")
    env = dict(os.environ, CUTTERDYN_CACHE=value)
    code = ("from cutterdyn.model.derivation.results import build_state_model\n"
            "from cutterdyn.simulation.kernels.compiled import compiled_rhs, cache_dir\n"
            "import numpy as np\n"
            "f = compiled_rhs(build_state_model('printed', 'controlled'))\n"
            "p = np.full(16, 2.0); p[2] = 1.0  # H < L\n"
            "out = np.empty(4); f(np.zeros(4), p, out); print(cache_dir())\n")
    proc = subprocess.run([sys.executable, "-c", code], cwd=tmp_path, env=env, capture_output=True, text=True,
                          timeout=300)
    assert proc.returncode == 0, proc.stderr
    warnings = [l for l in proc.stderr.splitlines() if l.startswith("warning: kernel cache")]
    assert len(warnings) == 1 and "Traceback" not in proc.stderr
    assert not Path(proc.stdout.strip()).is_relative_to(tmp_path)
    assert sorted(p.name for p in tmp_path.iterdir()) == (["a-file"] if "a-file" in value else [])


@pytest.mark.parametrize("damage", ["scramble", "truncate"])
@pytest.mark.slow
def test_a_damaged_numba_cache_entry_is_removed_and_recompiled(tmp_path, damage):
    """Scrambled or emptied *.nbi / *.nbc files: one warning line, the entries removed and the
    kernel compiled afresh, with the same values; the next process finds the cache whole."""
    env = dict(os.environ, CUTTERDYN_CACHE=str(tmp_path / "cache"))
    code = ("from cutterdyn.model.derivation.results import build_state_model\n"
            "from cutterdyn.simulation.kernels.compiled import compiled_rhs\n"
            "import numpy as np\n"
            "f = compiled_rhs(build_state_model('printed', 'controlled'))\n"
            "p = np.full(16, 2.0); p[2] = 1.0  # H < L\n"
            "out = np.empty(4); f(np.full(4, 0.3), p, out); print(repr(list(out)))\n")

    def run():
        return subprocess.run([sys.executable, "-c", code], env=env, capture_output=True, text=True, timeout=300)

    first = run()
    assert first.returncode == 0, first.stderr
    entries = sorted((tmp_path / "cache" / "__pycache__").glob("*.nb[ic]"))
    assert entries
    for i, p in enumerate(entries):  # seeded, so a failure reproduces
        p.write_bytes(random.Random(13 + i).randbytes(64) if damage == "scramble" else b"")
    healed = run()
    assert healed.returncode == 0 and "Traceback" not in healed.stderr, healed.stderr
    assert [l for l in healed.stderr.splitlines() if l.startswith("warning: kernel cache")] != []
    assert len(healed.stderr.strip().splitlines()) == 1 and healed.stdout == first.stdout
    again = run()
    assert again.stderr == "" and again.stdout == first.stdout


def test_any_unpickling_failure_of_a_scrambled_entry_is_healed(tmp_path, monkeypatch, capsys):
    """Unpickling random bytes raises nearly anything: these seeds' bytes raise MemoryError or
    UnpicklingError or load as a foreign version (numba recompiles); each is healed in-process."""
    monkeypatch.setenv("CUTTERDYN_CACHE", str(tmp_path / "cache"))
    import cutterdyn.simulation.kernels.compiled as C

    monkeypatch.setattr(C, "_FALLBACK", [])
    text = "import numba\n\n@numba.njit('float64(float64)', cache=True)\ndef f(x):\n    return 2.0 * x + 1.0\n"
    assert C._load_cached_module(text, prefix="probe").f(1.0) == 3.0
    pycache = C.cache_dir() / "__pycache__"
    for seed in (0, 1, 13, 86, 147, 234):  # 13, 86, 147, 234: MemoryError in numba 0.68's index load
        rng = random.Random(seed)
        for p in sorted(pycache.glob("probe_*.nb[ic]")):
            p.write_bytes(rng.randbytes(64))
        assert C._load_cached_module(text, prefix="probe").f(1.0) == 3.0, seed
    assert "Traceback" not in capsys.readouterr().err


def test_the_default_cache_follows_xdg_cache_home(tmp_path):
    env = {k: v for k, v in os.environ.items() if k != "CUTTERDYN_CACHE"}
    env["XDG_CACHE_HOME"] = str(tmp_path / "xdg")
    proc = subprocess.run([sys.executable, "-c", "from cutterdyn.simulation.kernels.compiled import cache_dir; print(cache_dir())"],
                          env=env, capture_output=True, text=True, timeout=60)
    assert Path(proc.stdout.strip()) == tmp_path / "xdg" / "cutterdyn" / "kernels"


@pytest.mark.slow
def test_a_damaged_intermediate_stops_the_pipeline_with_one_line(pipeline_run, tmp_path):
    """An emptied hopf_points.csv in a finished run: a rule that reads it (the nonlinear stage,
    asked for alone so that the test costs one job, not the rerun of every stage after it) reruns
    and fails, its log holding the one line that names the file, and no traceback anywhere."""
    import shutil

    from conftest import snakemake

    work = tmp_path / "run"
    shutil.copytree(pipeline_run, work, symlinks=True)
    hopf = next((work / "results" / "stability").glob("*/hopf_points.csv"))
    hopf.write_text("")
    (work / "results" / "stability" / hopf.parent.name / f".{hopf.name}.sha256").unlink()  # damage, not a change
    proc = snakemake(work, f"results/nonlinear/{hopf.parent.name}/normal_form.json")
    assert proc.returncode != 0
    logs = [p.read_text() for p in (work / "logs").rglob("*.log")]
    hits = [t for t in logs if "damaged intermediate file: results/stability/" in t and "is empty" in t]
    assert hits and not any("Traceback" in t for t in logs)


def test_an_unlocatable_root_is_reported_not_raised(monkeypatch):
    import cutterdyn.linear.crossings as L
    from cutterdyn.model.derivation.results import build_state_model
    from cutterdyn.linear.numeric import LinearModel
    from cutterdyn.linear.crossings import find_crossings
    from cutterdyn.parameters import parameter_vector

    def fail(*a, **k):
        raise RuntimeError("Failed to converge after 200 iterations")

    monkeypatch.setattr(L, "brentq", fail)
    P = dict(R=0.1, L=2.3e-3, H=6.2e-5, K=6533.67, J1=200.921, J2=956.987, psi_f=3.8, C=156.175, kappa=0.0,
             gamma=-266.288, chi=10.0, T_L=0.0, u_d=0.0, u_q=0.0, Kc=1.5, Kn=0.0)
    crossings, _ = find_crossings(LinearModel(build_state_model("printed", "controlled")), parameter_vector(P),
                                  (0.03, 0.1), 100)
    assert crossings and {c.kind for c in crossings} == {"unresolved"}
    assert all(0.03 < c.value < 0.1 and np.isnan(c.omega0) for c in crossings)


def test_a_full_disk_is_one_line_and_leaves_no_temporary_file(tmp_path, monkeypatch):
    """ENOSPC while a result or a figure is written: a DiskFullError naming the file and the free
    space, no '*.tmp' or '*.tmp.png' left behind (a 0-byte fig5_printed.png.tmp.png before), and
    the file's earlier version kept."""
    import errno

    import matplotlib.pyplot as plt

    from cutterdyn.files import DiskFullError, write_text
    from cutterdyn.figures.style import save_figure

    target = tmp_path / "table.csv"
    write_text("a\n1\n", target)
    real = Path.write_bytes

    def full(self, data):
        real(self, data[:0])  # the file is created, then the disk fills
        raise OSError(errno.ENOSPC, "No space left on device")

    monkeypatch.setattr(Path, "write_bytes", full)
    with pytest.raises(DiskFullError, match=r"disk full: .*table.csv cannot be written \(\d+ MB free\)"):
        write_text("a\n2\n", target)
    monkeypatch.undo()
    assert target.read_text() == "a\n1\n"
    fig = plt.figure(figsize=(3, 2))

    def savefig(path, **kw):
        Path(path).write_bytes(b"")
        raise OSError(errno.ENOSPC, "No space left on device")

    monkeypatch.setattr(fig, "savefig", savefig)
    with pytest.raises(DiskFullError, match="fig5_printed.png cannot be written"):
        save_figure(fig, [tmp_path / "fig5_printed.png"])
    assert sorted(p.name for p in tmp_path.iterdir() if "tmp" in p.name) == []


def test_too_little_disk_space_is_said_before_any_job(tmp_path):
    """The start-up check: a need above the free space is one line with both figures."""
    import shutil

    from cutterdyn.pipeline.environment import check_disk_space, run_size_mb
    from cutterdyn.pipeline.loader import ConfigError

    free = shutil.disk_usage(tmp_path).free / 1e6
    check_disk_space(tmp_path, min(run_size_mb(4), free / 2))
    with pytest.raises(ConfigError, match=r"disk space: the run needs about \d+ MB in .*, \d+ MB free"):
        check_disk_space(tmp_path, 2 * free)
    # The rerun after a full disk keeps what is written: only the rest must fit.
    (tmp_path / "results").mkdir()
    with open(tmp_path / "results" / "written.csv", "wb") as fh:
        fh.truncate(int(1.5 * free * 1e6))  # sparse: its size counts, it takes no space
    check_disk_space(tmp_path, 2 * free)
    with pytest.raises(ConfigError, match=r"needs about \d+ MB in .*, \d+ MB free \(\d+ of its \d+ MB are written"):
        check_disk_space(tmp_path, 4 * free)
