# Checks before any job, in the main process only (a job's own process, on a cluster, may
# meet a result file mid-write): every result file as its stage wrote it, and the running
# packages against the lock.
from cutterdyn.files import verify_tree
from cutterdyn.intermediates import IntermediateError
from cutterdyn.pipeline.environment import EnvironmentMismatch, check_environment

if workflow.is_main_process:
    try:
        # A file changed behind Snakemake's back (which an unchanged modification time hides
        # from it) stops the run here, naming the file.
        verify_tree("results")
        # One line per package that differs from the lock; an error when strict.
        for _line in check_environment(Path(workflow.basedir) / "requirements.lock",
                                       bool(CONFIG["run"].get("strict_environment", False))):
            print(_line, file=sys.stderr)
    except (IntermediateError, EnvironmentMismatch) as _err:
        sys.stderr.write(f"{_err}\n")
        sys.exit(1)
