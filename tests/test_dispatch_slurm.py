"""The slurm target for real: a single-node Slurm (Debian's slurm-wlm + munge, with slurmdbd on a private
MariaDB for sacct) started by this module's fixture on localhost. The demo-sized DEV study goes through
`tonguepipe study run --target slurm` with resources, the harvest job runs after the array
(--dependency=afterany), `study status` reads sacct, a half-finished study resumes, and Dask gets its
workers from Slurm through dask-jobqueue. Skipped where Slurm's daemons are not installed
(apt-get install slurm-wlm slurmdbd mariadb-server munge) or not runnable (slurmd needs root)."""

from __future__ import annotations

import json
import os
import shutil
import signal
import socket
import subprocess
import time
from pathlib import Path

import pytest
from _fixtures import dev_model, fake_febio, levels_csv

from tonguepipe.cli import main
from tonguepipe.dispatch.slurm import slurm_status
from tonguepipe.store import open_results
from tonguepipe.studies import CreateSettings, DesignChoice, ModelSource, create_study, load_study, read_done

DAEMONS = ("munged", "slurmctld", "slurmd", "sbatch")
ACCOUNTING = ("slurmdbd", "mariadbd", "mariadb-install-db", "sacct")
ROWS = [{"SL": 0.35}, {"GG": 0.35}, {"TV": 0.35, "VR": 0.35}, {"SL": 0.175}, {"TV": 0.175}]

pytestmark = pytest.mark.slow


def _free_port() -> int:
    with socket.socket() as s:
        s.bind(("127.0.0.1", 0))
        return s.getsockname()[1]


def _exe(name: str) -> str | None:
    return shutil.which(name) or shutil.which(name, path="/usr/sbin:/usr/bin")


def _slurm_conf(d: Path, host: str, dbd_port: int | None) -> str:
    accounting = (f"AccountingStorageType=accounting_storage/slurmdbd\nAccountingStorageHost=localhost\n"
                  f"AccountingStoragePort={dbd_port}\nAccountingStoragePass={d}/munge/munge.socket\n"
                  "JobAcctGatherType=jobacct_gather/linux\nJobAcctGatherFrequency=task=1\n"
                  if dbd_port else "AccountingStorageType=accounting_storage/none\nJobAcctGatherType=jobacct_gather/none\n")
    return f"""ClusterName=tptest
SlurmctldHost={host}
SlurmUser=root
SlurmdUser=root
AuthType=auth/munge
AuthInfo=socket={d}/munge/munge.socket
CredType=cred/munge
SlurmctldPort={_free_port()}
SlurmdPort={_free_port()}
StateSaveLocation={d}/state
SlurmdSpoolDir={d}/spool
SlurmctldPidFile={d}/slurmctld.pid
SlurmdPidFile={d}/slurmd.pid
SlurmctldLogFile={d}/slurmctld.log
SlurmdLogFile={d}/slurmd.log
ProctrackType=proctrack/linuxproc
TaskPlugin=task/none
SelectType=select/cons_tres
SelectTypeParameters=CR_Core_Memory
ReturnToService=2
MpiDefault=none
{accounting}NodeName={host} CPUs={os.cpu_count() or 1} RealMemory=6000 State=UNKNOWN
PartitionName=debug Nodes={host} Default=YES MaxTime=INFINITE State=UP
"""


def _start_database(d: Path, exe: dict, started: list) -> int:
    """A private MariaDB (own data folder, port on 127.0.0.1, no grant tables) and slurmdbd on it."""
    db = d / "db"
    subprocess.run([exe["mariadb-install-db"], f"--datadir={db}", "--user=root", "--skip-test-db",
                    "--auth-root-authentication-method=normal"], check=True, capture_output=True)
    port = _free_port()
    subprocess.Popen([exe["mariadbd"], "--no-defaults", f"--datadir={db}", "--user=root", f"--socket={d}/mysql.sock",
                      f"--port={port}", "--bind-address=127.0.0.1", f"--pid-file={d}/mariadb.pid",
                      f"--log-error={d}/mariadb.err", "--skip-grant-tables", "--innodb-buffer-pool-size=16M"],
                     stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
    started.append(d / "mariadb.pid")
    deadline = time.time() + 60
    while time.time() < deadline and "ready for connections" not in _read(d / "mariadb.err"):
        time.sleep(0.3)
    dbd_port = _free_port()
    conf = d / "slurmdbd.conf"  # slurmdbd reads it from the folder of $SLURM_CONF
    conf.write_text(f"AuthType=auth/munge\nAuthInfo=socket={d}/munge/munge.socket\nDbdHost=localhost\n"
                    f"DbdPort={dbd_port}\nSlurmUser=root\nPidFile={d}/slurmdbd.pid\nLogFile={d}/slurmdbd.log\n"
                    f"StorageType=accounting_storage/mysql\nStorageHost=127.0.0.1\nStoragePort={port}\n"
                    "StorageUser=root\nStorageLoc=slurm_acct_db\n")
    conf.chmod(0o600)
    return dbd_port


def _read(p: Path) -> str:
    try:
        return p.read_text(errors="replace")
    except OSError:
        return ""


@pytest.fixture(scope="module")
def slurm_cluster(tmp_path_factory):
    """SLURM_CONF of a running single-node cluster; with accounting (sacct) where slurmdbd and MariaDB are
    installed. Every daemon is stopped by its pid at the end."""
    exe = {name: _exe(name) for name in DAEMONS + ACCOUNTING}
    if not all(exe[n] for n in DAEMONS) or os.geteuid() != 0 or not Path("/etc/munge/munge.key").exists():
        pytest.skip("single-node Slurm needs slurm-wlm + munge installed and root")
    d = tmp_path_factory.mktemp("slurm")
    for sub in ("munge", "state", "spool"):
        (d / sub).mkdir()
    (d / "munge").chmod(0o700)
    shutil.copy("/etc/munge/munge.key", d / "munge" / "munge.key")
    (d / "munge" / "munge.key").chmod(0o600)
    conf = d / "slurm.conf"
    started: list[Path] = []
    env = {**os.environ, "SLURM_CONF": str(conf)}
    try:
        subprocess.run([exe["munged"], f"--key-file={d}/munge/munge.key", f"--socket={d}/munge/munge.socket",
                        f"--pid-file={d}/munge/munged.pid", f"--log-file={d}/munged.log",
                        f"--seed-file={d}/munge/seed", "--force"], check=True, env=env)
        started.append(d / "munge" / "munged.pid")
        dbd_port = _start_database(d, exe, started) if all(exe[n] for n in ACCOUNTING) else None
        conf.write_text(_slurm_conf(d, socket.gethostname(), dbd_port))
        if dbd_port:
            subprocess.run([exe["slurmdbd"]], check=True, env=env)
            started.append(d / "slurmdbd.pid")
            time.sleep(2)
        subprocess.run([exe["slurmctld"], "-c"], check=True, env=env)
        started.append(d / "slurmctld.pid")
        subprocess.run([exe["slurmd"]], check=True, env=env)
        started.append(d / "slurmd.pid")
        deadline = time.time() + 60
        while time.time() < deadline:
            out = subprocess.run(["sinfo", "-h", "-o", "%t"], env=env, capture_output=True, text=True).stdout
            if "idle" in out:
                break
            time.sleep(0.5)
        else:
            pytest.fail(f"single-node Slurm did not come up: {_read(d / 'slurmctld.log')[-800:]}")
        yield {"conf": conf, "accounting": bool(dbd_port), "dir": d}
    finally:
        for pidfile in reversed(started):  # stop only the daemons this fixture started, by pid
            try:
                os.kill(int(pidfile.read_text().split()[0]), signal.SIGTERM)
            except (OSError, ValueError):
                pass


@pytest.fixture
def cluster_study(slurm_cluster, tmp_path, monkeypatch):
    """The 5-run DEV study (one run crashes) in a folder whose path has a space and a quote in it."""
    monkeypatch.setenv("SLURM_CONF", str(slurm_cluster["conf"]))
    monkeypatch.setenv("TONGUEPIPE_FEBIO", str(fake_febio(tmp_path / "bin")))
    root = tmp_path / "shared fs" / "it's here"
    model = dev_model(tmp_path / "model")
    create_study("s", CreateSettings(DesignChoice("csv", csv_path=levels_csv(tmp_path / "d.csv", ROWS)),
                                     ModelSource(model_dir=model)), root=root)
    return load_study(root / "s")


def _wait(pred, seconds: float, what: str):
    deadline = time.time() + seconds
    while time.time() < deadline:
        if pred():
            return
        time.sleep(0.5)
    pytest.fail(f"timed out waiting for {what}")


def _job_state(job: str) -> str:
    out = subprocess.run(["scontrol", "show", "job", job], capture_output=True, text=True).stdout
    for part in out.split():
        if part.startswith("JobState="):
            return part.split("=", 1)[1]
    return "GONE"


def test_job_array_with_resources_then_harvest_job_then_sacct_status(cluster_study, slurm_cluster, capsys):
    st = cluster_study
    code = main(["study", "run", str(st.folder), "--target", "slurm", "--jobs", "2", "--backend", "febio",
                 "--time", "0:10:00", "--mem", "600M", "--partition", "debug", "--throttle", "2",
                 "--sbatch-opt=--comment=tonguepipe test study", "--json"])
    out = capsys.readouterr().out
    assert code == 0, out
    sub = json.loads(out)
    assert sub["job_id"].isdigit() and sub["harvest_job_id"].isdigit()
    script = Path(sub["script"]).read_text()
    for line in ("#SBATCH --time=00:10:00", "#SBATCH --mem=600M", "#SBATCH --partition=debug",
                 "#SBATCH --array=0-1%2", '#SBATCH --comment="tonguepipe test study"'):
        assert line in script
    # the harvest job waits for the whole array (afterany), then fills the store
    info = subprocess.run(["scontrol", "show", "job", sub["harvest_job_id"]], capture_output=True, text=True).stdout
    assert f"afterany:{sub['job_id']}" in info or _job_state(sub["harvest_job_id"]) in ("COMPLETED", "GONE")
    _wait(lambda: _job_state(sub["harvest_job_id"]) in ("COMPLETED", "FAILED", "GONE"), 180, "the harvest job")
    assert all(read_done(st.run_dir(r)) for r in st.run_ids)
    outs = sorted((st.folder / "slurm").glob("task-*.out"))
    assert len(outs) == 2  # one output file per array task, in the folder with a space and a quote
    assert len(list((st.folder / "slurm").glob("harvest-*.out"))) == 1
    with open_results(st.folder) as r:
        assert r.completed == 5 and list(r.status) == ["ok", "ok", "failed", "ok", "ok"]
    # status: the runs, and the jobs as sacct (or squeue) reports them
    def settled() -> bool:  # slurmctld sends job records to slurmdbd asynchronously: wait for all of them
        s = slurm_status(st) or {}
        return (s.get("harvest_state") in ("COMPLETED", "ENDED") and sum(s["states"].values()) == 2
                and not {"PENDING", "RUNNING"} & set(s["states"]))

    _wait(settled, 60, "sacct")
    assert main(["study", "status", str(st.folder), "--json"]) == 0
    doc = json.loads(capsys.readouterr().out)
    assert doc["counts"] == {"ok": 4, "failed": 1, "pending": 0}
    slurm = doc["slurm"]
    assert slurm["array_job"] == sub["job_id"] and slurm["n_tasks"] == 2
    assert slurm["source"] == ("sacct" if slurm_cluster["accounting"] else "squeue")
    if slurm["source"] == "sacct":
        # the task that held the crashing run exited 3 (finished, some runs failed): FAILED in sacct's words
        raw = subprocess.run(["sacct", "-j", sub["job_id"], "--noheader", "--parsable2",
                              "--format=JobID,State,ExitCode,ElapsedRaw,MaxRSS"], capture_output=True, text=True).stdout
        assert slurm["states"] == {"COMPLETED": 1, "FAILED": 1} and slurm["tasks_with_failed_runs"] == 1, raw
        assert slurm["max_elapsed_s"] >= 0 and slurm["max_rss_mb"] > 0
    assert main(["study", "status", str(st.folder)]) == 0
    text = capsys.readouterr().out
    assert f"array job {sub['job_id']} (2 tasks, 5 runs)" in text and f"harvest job {sub['harvest_job_id']}" in text


def test_a_half_finished_study_resumes_with_only_its_unfinished_runs(cluster_study, capsys):
    st = cluster_study
    assert main(["study", "run", str(st.folder), "--backend", "febio", "--slice", "0/2", "-q"]) == 3  # 3 of 5 done
    capsys.readouterr()
    todo = [r for r in st.run_ids if not (read_done(st.run_dir(r)) or {}).get("status") == "ok"]
    assert len(todo) == 3  # two runs never ran, the crashed one failed
    assert main(["study", "run", str(st.folder), "--target", "slurm", "--jobs", "8", "--backend", "febio",
                 "--no-harvest", "--json"]) == 0
    sub = json.loads(capsys.readouterr().out)
    assert sub["selected"] == 3 and sub["resources"]["n_tasks"] == 3 and sub["harvest_job_id"] is None
    assert Path(sub["resources"]["run_list"]).read_text().split() == todo
    _wait(lambda: _job_state(sub["job_id"] + "_2") in ("COMPLETED", "FAILED", "GONE")
          and all(read_done(st.run_dir(r)) for r in st.run_ids), 180, "the resumed array")
    assert main(["harvest", str(st.folder), "-q"]) == 0
    with open_results(st.folder) as r:
        assert list(r.status) == ["ok", "ok", "failed", "ok", "ok"]


def test_dask_workers_from_slurm_run_the_study(cluster_study, capsys):
    import dask_jobqueue  # noqa: F401  the [dask] extra, which make setup installs: missing = a failure
    st = cluster_study
    code = main(["study", "run", str(st.folder), "--target", "dask", "--cluster", "slurm", "--jobs", "2",
                 "--backend", "febio", "--time", "15", "--mem", "800M", "--json"])
    doc = json.loads(capsys.readouterr().out)
    assert code == 3 and (doc["ok"], doc["failed"]) == (4, 1)  # the crashing run fails, as everywhere
    assert doc["resources"]["time"] == "00:15:00" and doc["resources"]["mem"] == "800M"
    assert doc["store"]["ok"] == 4
    assert list((st.folder / "slurm" / "dask").glob("*.out"))  # the workers' job logs
    hosts = {read_done(st.run_dir(r))["pid"] for r in st.run_ids}
    assert os.getpid() not in hosts  # solved in the Slurm jobs' workers, not here
