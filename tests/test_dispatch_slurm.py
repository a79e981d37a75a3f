"""The slurm target for real: a single-node Slurm (Debian's slurm-wlm + munge) started by this test on
localhost, the study submitted as a job array with sbatch, then harvested. Skipped where Slurm's
daemons are not installed (apt-get install slurm-wlm) or not runnable (needs root for slurmd)."""

from __future__ import annotations

import os
import shutil
import signal
import socket
import subprocess
import sys
import time
from pathlib import Path

import pytest
from test_study_devmodel import dev_model, fake_febio, levels_csv

from tonguepipe.dispatch import run_study
from tonguepipe.store import open_results
from tonguepipe.studies import create_study, load_study, read_done

DAEMONS = ("munged", "slurmctld", "slurmd", "sbatch")


def _free_port() -> int:
    with socket.socket() as s:
        s.bind(("127.0.0.1", 0))
        return s.getsockname()[1]


def _conf(d: Path, host: str) -> str:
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
SelectTypeParameters=CR_Core
ReturnToService=2
MpiDefault=none
JobAcctGatherType=jobacct_gather/none
AccountingStorageType=accounting_storage/none
NodeName={host} CPUs={os.cpu_count() or 1} RealMemory=2000 State=UNKNOWN
PartitionName=debug Nodes={host} Default=YES MaxTime=INFINITE State=UP
"""


@pytest.fixture(scope="module")
def slurm_cluster(tmp_path_factory):
    exe = {name: shutil.which(name) or shutil.which(name, path="/usr/sbin:/usr/bin") for name in DAEMONS}
    if not all(exe.values()) or os.geteuid() != 0 or not Path("/etc/munge/munge.key").exists():
        pytest.skip("single-node Slurm needs slurm-wlm + munge installed and root")
    d = tmp_path_factory.mktemp("slurm")
    for sub in ("munge", "state", "spool"):
        (d / sub).mkdir()
    (d / "munge").chmod(0o700)
    shutil.copy("/etc/munge/munge.key", d / "munge" / "munge.key")
    (d / "munge" / "munge.key").chmod(0o600)
    conf = d / "slurm.conf"
    conf.write_text(_conf(d, socket.gethostname()))
    env = {**os.environ, "SLURM_CONF": str(conf)}
    started = []
    subprocess.run([exe["munged"], f"--key-file={d}/munge/munge.key", f"--socket={d}/munge/munge.socket",
                    f"--pid-file={d}/munge/munged.pid", f"--log-file={d}/munged.log", f"--seed-file={d}/munge/seed",
                    "--force"], check=True, env=env)
    started.append(d / "munge" / "munged.pid")
    subprocess.run([exe["slurmctld"], "-c"], check=True, env=env)
    started.append(d / "slurmctld.pid")
    subprocess.run([exe["slurmd"]], check=True, env=env)
    started.append(d / "slurmd.pid")
    try:
        deadline = time.time() + 30
        while time.time() < deadline:
            out = subprocess.run(["sinfo", "-h", "-o", "%t"], env=env, capture_output=True, text=True).stdout
            if "idle" in out:
                break
            time.sleep(0.5)
        else:
            pytest.fail(f"single-node Slurm did not come up: {(d / 'slurmctld.log').read_text()[-500:]}")
        yield conf
    finally:
        for pidfile in reversed(started):  # stop only the daemons this fixture started, by pid
            try:
                os.kill(int(pidfile.read_text().split()[0]), signal.SIGTERM)
            except (OSError, ValueError):
                pass


@pytest.mark.slow
def test_slurm_job_array_runs_the_study_and_harvest_collects_it(slurm_cluster, tmp_path, monkeypatch):
    monkeypatch.setenv("SLURM_CONF", str(slurm_cluster))
    exe = fake_febio(tmp_path / "bin")
    monkeypatch.setenv("TONGUEPIPE_FEBIO", str(exe))
    model = dev_model(tmp_path / "model")
    rows = [{"SL": 0.35}, {"GG": 0.35}, {"TV": 0.35, "VR": 0.35}, {"SL": 0.175}, {"TV": 0.175}]
    create_study("s", design="csv", csv_path=levels_csv(tmp_path / "d.csv", rows), model_dir=model,
                 root=tmp_path / "runs")
    st = load_study(tmp_path / "runs" / "s")
    summary = run_study(st, target="slurm", jobs=2, backend="febio")
    assert summary.job_id and summary.job_id.isdigit()
    deadline = time.time() + 120
    while time.time() < deadline and not all(read_done(st.run_dir(r)) for r in st.run_ids):
        time.sleep(0.5)
    outs = sorted((st.folder / "slurm").glob("task-*.out"))
    assert all(read_done(st.run_dir(r)) for r in st.run_ids), [p.read_text()[-300:] for p in outs]
    assert len(outs) == 2  # one output file per array task
    assert subprocess.run([str(Path(sys.executable).with_name("tonguepipe")), "harvest", str(st.folder), "-q"]
                          ).returncode == 0
    with open_results(st.folder) as r:
        assert list(r.status) == ["ok", "ok", "failed", "ok", "ok"]
