"""The workflow itself: lint-clean, and the SLURM profile builds the DAG without a code change."""

import re
import subprocess
import sys
from pathlib import Path

import pytest
import yaml

ROOT = Path(__file__).resolve().parents[1]
PROFILE = ROOT / "workflow" / "profiles" / "slurm"


def _snakemake(*args, cwd=ROOT):
    return subprocess.run([sys.executable, "-m", "snakemake", *args], capture_output=True, text=True, cwd=cwd,
                          timeout=300)


def test_slurm_profile_parses():
    prof = yaml.safe_load((PROFILE / "config.yaml").read_text())
    assert prof["executor"] == "slurm"
    assert {"runtime", "mem_mb"} <= set(prof["default-resources"])
    # The partition and account come from the cluster or the environment (workflow/profiles/slurm/run).
    assert not {"slurm_partition", "slurm_account"} & set(prof["default-resources"])


@pytest.mark.slow
def test_slurm_profile_dry_run_builds_the_dag(tmp_path):
    pytest.importorskip("snakemake_executor_plugin_slurm", reason="the SLURM executor plugin is not installed")
    proc = _snakemake("-s", str(ROOT / "Snakefile"), "-d", str(tmp_path), "--workflow-profile", str(PROFILE),
                      "--configfile", str(ROOT / "tests" / "config" / "ci.yaml"), "-n")
    assert proc.returncode == 0, proc.stderr[-2000:]
    out = proc.stdout + proc.stderr
    for rule in ("derive", "stability", "nonlinear", "simulate", "continuation", "chi_sweep", "claims"):
        assert rule in out
    assert "slurm" in out.lower()


@pytest.mark.slow
def test_lint_is_clean():
    proc = _snakemake("--lint")
    assert "Congratulations, your workflow is in a good condition" in proc.stdout + proc.stderr, proc.stdout[-3000:]


def _rules_listed(*config_args):
    proc = _snakemake("--list", *config_args)
    assert proc.returncode == 0, proc.stderr[-2000:]
    return [line.split()[0] for line in proc.stdout.splitlines() if line.strip()]


@pytest.mark.slow
def test_every_config_has_the_same_rules():
    """One workflow: the paper's config and a study of configured models list the same rules
    (the config selects the jobs, not the rules), none of them a study's own."""
    paper = _rules_listed()
    assert {"derive", "stability", "continuation", "report", "model_record", "scenario_analysis",
            "model_report"} <= set(paper)
    for example in ("pmsm_li2002", "gear_drive", "lorenz"):
        config = ROOT / "workflow" / "examples" / example / "config.yaml"
        assert _rules_listed("--configfile", str(config)) == paper, example
    assert not [r for r in paper if r.startswith("study")]
    assert "if " not in (ROOT / "Snakefile").read_text().split("rule all")[0]  # no fork in the Snakefile


@pytest.mark.slow
def test_a_study_dry_run_has_only_its_own_jobs(tmp_path):
    """A study's config schedules its configured models' jobs and none of the paper's."""
    config = ROOT / "workflow" / "examples" / "pmsm_li2002" / "config.yaml"
    proc = _snakemake("-s", str(ROOT / "Snakefile"), "-d", str(tmp_path), "--configfile", str(config), "-n")
    assert proc.returncode == 0, proc.stderr[-2000:]
    jobs = {line.split()[0] for line in proc.stdout.split("Job stats:")[1].split("total")[0].splitlines()[3:]
            if line.strip()}
    assert jobs == {"model_record", "scenario_analysis", "simulate_case", "scenario_uncertainty", "model_claims",
                    "model_report", "all"}


@pytest.mark.parametrize("config, cores, threads", [("tests/config/shifted_hopf_study.yaml", 2, 2),
                                                    ("tests/config/shifted_hopf_study.yaml", 1, 1),
                                                    ("workflow/examples/gear_drive/config.yaml", 2, 1)])
def test_a_studys_analyses_share_the_cores(tmp_path, config, cores, threads):
    """Rule scenario_analysis takes the run's cores shared among the study's scenarios (AUTO's
    cross-check runs on them): one scenario on two cores both, two scenarios one each."""
    proc = _snakemake("-s", str(ROOT / "Snakefile"), "-d", str(tmp_path), "--configfile", str(ROOT / config), "-n",
                      "--cores", str(cores))
    assert proc.returncode == 0, proc.stderr[-2000:]
    blocks = [b for b in re.split(r"\n(?=rule )", proc.stdout) if b.startswith("rule scenario_analysis:")]
    assert blocks
    for block in blocks:
        found = re.search(r"threads: (\d+)", block)
        assert (int(found.group(1)) if found else 1) == threads, block


def test_a_cluster_run_without_a_total_of_cores_builds_its_jobs(tmp_path):
    """Under the SLURM executor no --cores is given: the threads of rule scenario_analysis do not
    ask for a total (Snakemake would stop before any job). The job summary builds the jobs, as a
    cluster run does, without submitting them."""
    pytest.importorskip("snakemake_executor_plugin_slurm")
    proc = _snakemake("-s", str(ROOT / "Snakefile"), "-d", str(tmp_path), "--configfile",
                      str(ROOT / "tests" / "config" / "ci.yaml"), "--executor", "slurm", "--jobs", "1", "--summary")
    assert proc.returncode == 0 and "requires a total number of cores" not in proc.stdout + proc.stderr, \
        proc.stderr[-2000:]


@pytest.mark.parametrize("storage, partition, expect, refuse", [
    ("accounting_storage/none", "", ["--slurm-status-command squeue", "--slurm-no-account"], ["slurm_partition"]),
    ("accounting_storage/slurmdbd", "gpu2", ["--slurm-status-command sacct", "slurm_partition=gpu2"],
     ["--slurm-no-account"]),
])
def test_the_slurm_launcher_fits_the_profile_to_the_cluster(tmp_path, storage, partition, expect, refuse):
    """workflow/profiles/slurm/run asks the cluster (scontrol) whether it keeps accounting, and takes
    the partition from the environment; stand-ins for scontrol and snakemake show what it runs."""
    import os

    bin_ = tmp_path / "bin"
    bin_.mkdir()
    (bin_ / "scontrol").write_text(f"#!/bin/sh\necho 'AccountingStorageType   = {storage}'\n")
    (bin_ / "snakemake").write_text("#!/bin/sh\nprintf '%s ' \"$@\"\n")  # echo would eat a leading -n
    for f in bin_.iterdir():
        f.chmod(0o755)
    env = {**os.environ, "PATH": f"{bin_}:{Path(sys.executable).parent}:{os.environ['PATH']}",
           "CUTTERDYN_SLURM_PARTITION": partition}
    out = subprocess.run([str(PROFILE / "run"), "-n"], capture_output=True, text=True, env=env, timeout=60,
                         check=True).stdout
    for e in expect:
        assert e in out, out
    for r in refuse:
        assert r not in out, out
    assert "runtime=30" in out and "mem_mb=4000" in out and out.startswith("-n ")


def test_the_provenance_records_the_executor_and_the_slurm_job_ids(tmp_path):
    from cutterdyn.report.provenance import executor_record

    logs = tmp_path / ".snakemake" / "slurm_logs"
    for rel in ("rule_derive/3.log", "rule_stability/stated/7.log", "rule_stability/stated/12.log",
                "rule_claims/20.log"):
        (logs / rel).parent.mkdir(parents=True, exist_ok=True)
        (logs / rel).write_text("")
    assert executor_record(tmp_path, {}) == {"executor": "local", "jobs": []}
    rec = executor_record(tmp_path, {"SLURM_JOB_ID": "21"})
    assert rec["executor"] == "slurm" and rec["report_job"] == "21"
    assert rec["jobs"] == [{"job": "claims", "slurm_job_id": "20"}, {"job": "derive", "slurm_job_id": "3"},
                           {"job": "stability/stated", "slurm_job_id": "12"}]


@pytest.mark.parametrize("scontrol, code, says", [
    (None, 2, "scontrol not found: this machine is not a SLURM submit host"),
    ("#!/bin/sh\necho 'slurm_load_ctl_conf error: Unable to contact slurm controller' >&2\nexit 1\n", 2,
     "scontrol show config failed: slurm_load_ctl_conf error"),
    ("#!/bin/sh\necho 'AccountingStorageType   = accounting_storage/none'\n", 0, None),
])
def test_the_slurm_launcher_takes_targets_anywhere_and_says_why_it_cannot_run(tmp_path, scontrol, code, says):
    """Targets and options in any order reach snakemake before the resource list (a target after
    it was read as a resource: a 54-line traceback); without a working scontrol, one line, exit 2
    (127 or 1 in silence before)."""
    import os

    bin_ = tmp_path / "bin"
    bin_.mkdir()
    if scontrol is not None:
        (bin_ / "scontrol").write_text(scontrol)
    (bin_ / "snakemake").write_text("#!/bin/sh\nprintf '%s ' \"$@\"\n")  # echo would eat a leading -n
    for f in bin_.iterdir():
        f.chmod(0o755)
    import shutil

    # Only the tools the launcher uses (a real scontrol elsewhere on PATH is not seen).
    for tool in ("bash", "dirname", "awk", "tr", "head", "basename"):
        (bin_ / tool).symlink_to(shutil.which(tool))
    env = {**os.environ, "PATH": f"{bin_}:{Path(sys.executable).parent}"}
    proc = subprocess.run([str(PROFILE / "run"), "results/claims.csv", "-n"], env=env, capture_output=True, text=True,
                          timeout=60)
    assert proc.returncode == code, proc.stderr
    if says:
        assert proc.stderr.strip().splitlines() == [proc.stderr.strip()] and says in proc.stderr
    else:
        args = proc.stdout.split()
        assert args[:2] == ["results/claims.csv", "-n"]
        assert "results/claims.csv" not in args[args.index("--default-resources"):]


def test_the_main_process_checks_the_config_without_the_numeric_libraries():
    """What every run's main process does before any job (the rules' own imports, the config
    check with the default config's uncertainty section, the start-up checks) loads none of the
    heavy numeric libraries: they would cost every run, a no-change rerun included, seconds."""
    imports = sorted({line.strip() for f in [ROOT / "Snakefile", *sorted((ROOT / "workflow" / "rules").glob("*.smk"))]
                      for line in f.read_text().splitlines() if line.startswith("from cutterdyn")})
    assert any("validate_config" in line for line in imports) and any("verify_tree" in line for line in imports)
    heavy = ("scipy.stats", "scipy.optimize", "sympy", "matplotlib", "pandas", "numba")
    code = "\n".join(["import sys", *imports,
                      f"cfg = validate_config(load_yaml({str(ROOT / 'config.yaml')!r}))",
                      "assert cfg['uncertainty']['scenarios']",
                      f"print(' '.join(m for m in {heavy!r} if m in sys.modules))"])
    proc = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, timeout=120)
    assert proc.returncode == 0, proc.stderr[-2000:]
    assert proc.stdout.strip() == "", f"the main process loads {proc.stdout.strip()}"


@pytest.mark.slow
def test_a_failed_jobs_one_line_error_is_said_on_the_console(tmp_path):
    """A model whose derivation fails passes the config check (which does not derive) and its
    job's one-line error, left in the job's log, is said at the end of the run."""
    config = tmp_path / "singular.yaml"
    config.write_text(yaml.safe_dump({
        "title": "a singular mass matrix",
        "models": {"two": {"coordinates": {"x": "v", "y": "w"}, "parameters": {"c": 1.0, "k": 1.0, "m": 1.0},
                           "energies": {"kinetic": "m*(v + w)**2/2", "potential": "k*x**2/2 + k*y**2/2",
                                        "dissipation": "c*v**2/2"},
                           "states": {"x": "x", "y": "y", "v": "v", "w": "w"}}},
        "scenarios": {"s": {"model": "two", "continuation_parameter": "c", "range": [0.5, 2.0]}},
        "run": {"scenarios": ["s"]}}))
    proc = _snakemake("-s", str(ROOT / "Snakefile"), "-d", str(tmp_path), "--configfile", str(config), "--cores", "1")
    assert proc.returncode != 0
    said = [ln for ln in proc.stderr.splitlines() if ln.startswith("logs/study/model_two.log: ")]
    assert said == ["logs/study/model_two.log: config error: models.two.energies = '...': give a singular mass "
                    "matrix (det ∂²L/∂v² = 0 for the rates v, w)"], proc.stderr[-2000:]
    assert "Traceback" not in proc.stderr
