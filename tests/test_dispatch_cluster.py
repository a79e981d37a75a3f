"""Cluster dispatch without a cluster: Slurm resources from the estimate, the job and harvest scripts
(quoting, refused values, what bash and sbatch see), sacct/squeue output read back, Dask's options.
The same paths run against a real single-node Slurm in test_dispatch_slurm.py (slow)."""

from __future__ import annotations

import os
import subprocess
import sys

import pytest
from _fixtures import dev_model, fake_febio, levels_csv

from tonguepipe.dispatch import ClusterResources, RunSettings, TargetSettings, run_study, solve_settings
from tonguepipe.dispatch.resources import format_time, parse_mem, parse_sbatch_opt, parse_time
from tonguepipe.dispatch.slurm import parse_sacct, parse_squeue, status_text
from tonguepipe.errors import DispatchError, UsageError
from tonguepipe.studies import CreateSettings, DesignChoice, ModelSource, create_study, load_study, read_done

ROWS = [{"SL": 0.35}, {"GG": 0.35}, {"TV": 0.35, "VR": 0.35}, {"SL": 0.175}]


@pytest.fixture
def odd_study(tmp_path, monkeypatch):
    """A 4-run DEV study in a folder whose path has spaces, quotes, a $ and a backtick."""
    monkeypatch.setenv("TONGUEPIPE_FEBIO", str(fake_febio(tmp_path / "bin")))
    root = tmp_path / "my runs" / "it's \"$(touch pwned)` x"
    create_study("s", CreateSettings(DesignChoice("csv", csv_path=levels_csv(tmp_path / "d.csv", ROWS)),
                                     ModelSource(model_dir=dev_model(tmp_path / "model"))), root=root)
    return load_study(root / "s")


def test_slurm_times_and_sizes():
    assert [parse_time(t) for t in ("90", "10:30", "1:30:00", "2-0", "1-02:03", "1-00:00:30")] == \
        [5400, 630, 5400, 172800, 93780, 86430]
    assert format_time(5400) == "01:30:00" and format_time(90061) == "1-01:02:00" and format_time(1) == "00:01:00"
    assert [parse_mem(m) for m in ("2500", "2500M", "4G", "4GB", "512K")] == [2500, 2500, 4096, 4096, 1]
    for bad in ("soon", "-5", "1:2:3:4", "0"):
        with pytest.raises(UsageError, match="--time"):
            parse_time(bad)
    with pytest.raises(UsageError, match="--mem"):
        parse_mem("lots")
    assert parse_sbatch_opt("--qos=long") == "--qos=long"
    assert parse_sbatch_opt("--exclusive") == "--exclusive"
    assert parse_sbatch_opt("--comment=two words") == '--comment="two words"'
    assert parse_sbatch_opt('--comment=say "hi"') == '--comment="say \\"hi\\""'
    assert parse_sbatch_opt("-C skylake|cascade") == '-C "skylake|cascade"'


def test_resources_come_from_the_estimate_with_a_margin_unless_given(odd_study):
    from tonguepipe.dispatch import resources

    r = ClusterResources().resolve(odd_study, runs_per_task=3)
    run_s, run_mb = resources.per_run_estimate(odd_study)
    assert run_mb == resources.MEM_BASE_MB + -(-1886 * resources.MEM_PER_NODE_KB // 1024)
    assert r["mem_mb"] >= run_mb * resources.MEM_MARGIN and r["mem_from"] == "estimate"
    assert r["time_s"] >= max(resources.MIN_TIME_S, resources.STARTUP_S + 3 * run_s * resources.TIME_MARGIN)
    big = ClusterResources().resolve(odd_study, runs_per_task=2000)
    assert big["time_s"] > r["time_s"]
    bounded = ClusterResources().resolve(odd_study, runs_per_task=2000, timeout=5)
    assert bounded["time_s"] == max(resources.MIN_TIME_S, resources.STARTUP_S + 2000 * 2 * 5)  # the exact bound
    given = ClusterResources.from_options(time="2:00:00", mem="3G").resolve(odd_study, runs_per_task=3)
    assert (given["time"], given["mem"], given["time_from"]) == ("02:00:00", "3G", "--time")


def test_job_script_quotes_every_value_and_runs_under_bash(odd_study):
    res = ClusterResources.from_options(partition="debug", account="lab-1", sbatch_opts=["--comment=a b"],
                                        throttle=2)
    s = run_study(odd_study, RunSettings(solve=solve_settings(backend="febio"), target=TargetSettings("slurm", submit=False, resources=res), jobs=3))
    text = open(s.script).read()
    assert "#SBATCH --array=0-2%2" in text and "#SBATCH --partition=debug" in text and "#SBATCH --account=lab-1" in text
    assert '#SBATCH --comment="a b"' in text and "#SBATCH --time=" in text and "#SBATCH --mem=" in text
    out_line = next(ln for ln in text.splitlines() if ln.startswith("#SBATCH --output="))
    assert out_line.startswith('#SBATCH --output="') and '\\"' in out_line  # sbatch's double-quote form
    subprocess.run(["bash", "-n", s.script], check=True)  # the script parses
    codes = []
    for i in range(3):
        env = {**os.environ, "SLURM_ARRAY_TASK_ID": str(i)}
        codes.append(subprocess.run(["bash", s.script], env=env, capture_output=True, text=True,
                                    cwd=odd_study.folder).returncode)
    assert sorted(codes) == [0, 0, 3]
    assert not list(odd_study.folder.rglob("pwned")) and not os.path.exists("pwned")  # nothing injected
    assert all(read_done(odd_study.run_dir(r)) for r in odd_study.run_ids)
    harvest = open(s.resources["harvest_script"]).read()
    assert "#SBATCH --job-name=tp-s-harvest" in harvest and "#SBATCH --partition=debug" in harvest
    subprocess.run(["bash", "-n", s.resources["harvest_script"]], check=True)
    proc = subprocess.run(["bash", s.resources["harvest_script"]], capture_output=True, text=True)
    assert proc.returncode == 0, proc.stderr  # the harvest job's command, run by hand
    assert (odd_study.folder / "results.h5").is_file()


def test_a_name_or_path_that_could_inject_is_refused(odd_study):
    odd_study.name = "evil\nrm -rf ~"
    with pytest.raises(UsageError, match="control characters"):
        run_study(odd_study, RunSettings(solve=solve_settings(backend="febio"), target=TargetSettings("slurm", submit=False), jobs=2))
    with pytest.raises(UsageError, match="control characters"):
        ClusterResources.from_options(sbatch_opts=["--comment=a\n#SBATCH --wrap=x"])


# sacct --parsable2 --noheader --format=JobID,State,ExitCode,ElapsedRaw,MaxRSS from the single-node Slurm
SACCT = """41_0|COMPLETED|0:0|3|
41_0.batch|COMPLETED|0:0|3|108592K
41_1|FAILED|3:0|5|
41_1.batch|FAILED|3:0|5|1.5G
41_2|TIMEOUT|0:0|600|
41_2.batch|CANCELLED|0:15|600|90M
41_3|RUNNING|0:0|12|
41_[4-9%2]|PENDING|0:0|0|
42|PENDING|0:0|0|
"""


def test_sacct_and_squeue_output_read_back():
    s = parse_sacct(SACCT, "41", "42")
    assert s["states"] == {"COMPLETED": 1, "FAILED": 1, "TIMEOUT": 1, "RUNNING": 1, "PENDING": 6}
    assert s["harvest_state"] == "PENDING" and s["max_elapsed_s"] == 600 and s["tasks_with_failed_runs"] == 1
    assert s["max_rss_mb"] == 1536.0
    text = status_text({"submission": 1, "array_job": "41", "harvest_job": "42", "n_tasks": 10, "runs": 30,
                        "time": "00:10:00", "mem": "2G", "source": "sacct", **s})
    assert "array job 41 (10 tasks, 30 runs): 6 PENDING" in text and "harvest job 42: PENDING" in text
    assert "stopped early (TIMEOUT 1)" in text and "exited 3" in text and "1536 MB of 2G" in text
    q = parse_squeue("41_3|RUNNING\n41_[4-9%2]|PENDING\n42|PENDING\n", "41", "42", 10)
    assert q["states"] == {"RUNNING": 1, "PENDING": 6, "ENDED": 3} and q["harvest_state"] == "PENDING"


def test_dask_without_the_extra_is_one_clear_error(odd_study, monkeypatch):
    monkeypatch.setitem(sys.modules, "distributed", None)  # as if `pip install tonguepipe` without [dask]
    with pytest.raises(DispatchError, match=r"pip install 'tonguepipe\[dask\]'"):
        run_study(odd_study, RunSettings(solve=solve_settings(backend="febio"), target=TargetSettings("dask")))
    assert all(read_done(odd_study.run_dir(r)) is None for r in odd_study.run_ids)
    monkeypatch.setitem(sys.modules, "dask_jobqueue", None)
    monkeypatch.delitem(sys.modules, "distributed")
    from tonguepipe.dispatch.dask_cluster import slurm_cluster

    with pytest.raises(DispatchError, match="needs dask-jobqueue"):
        slurm_cluster(name="x", jobs=1, threads=1, resources={}, log_dir=odd_study.folder)
