#!/usr/bin/python3
"""bboe's sharded sweeps on a real SLURM, brought up on this machine for the test.

As root it installs Debian's slurmctld, slurmd, slurm-client and munge when missing (services
kept from starting), starts munged, slurmctld and slurmd on a one-node cluster configured in a
temporary folder, and checks:
  - a 4-shard job array of a small manifest, submitted by `bboe slurm --submit`, merges into the
    same outcomes as a local `bboe sweep` of it (wall times aside), with shard sizes within one
    trial of each other;
  - a task cancelled mid-run (scancel) and resubmitted with `--only` resumes its shard: no trial
    lost or repeated;
  - `bboe merge` refuses a shard of another manifest (exit 2, one line).
It stops the daemons by the PIDs they recorded. Without root it skips (exit 77) with one line.

    slurm_test.py BBOE_EXECUTABLE SOURCE_DIR
"""
import os
import pathlib
import shutil
import signal
import socket
import sqlite3
import subprocess
import sys
import tempfile
import time

SKIP = 77
ENDED = {"COMPLETED", "FAILED", "CANCELLED", "TIMEOUT", "NODE_FAIL", "PREEMPTED", "OUT_OF_MEMORY", "BOOT_FAIL", "DEADLINE"}
PACKAGES = ["slurmctld", "slurmd", "slurm-client", "munge"]
OUTCOMES = ("SELECT r.run_key, r.seed, r.solved, r.status, r.cost, r.solution_segments, r.graph_states, r.iterations, "
            "r.propagation_attempts, r.collision_checks, r.validated, r.verdict, r.solution_file, e.name, p.name FROM runs r "
            "JOIN experiments e ON e.id = r.experimentid JOIN plannerConfigs p ON p.id = r.plannerid ORDER BY r.run_key")


def log(message):
    print(message, flush=True)


def run(command, env, check=True, **kwargs):
    result = subprocess.run(command, env=env, capture_output=True, text=True, **kwargs)
    if check and result.returncode != 0:
        raise RuntimeError(f"{' '.join(map(str, command))} exited {result.returncode}: {result.stdout}{result.stderr}")
    return result


def install_packages():
    if all(shutil.which(tool) for tool in ("slurmctld", "slurmd", "sbatch", "munged")):
        return True
    # Debian's policy-rc.d convention: exit 101 keeps package scripts from starting services.
    policy = pathlib.Path("/usr/sbin/policy-rc.d")
    created = not policy.exists()
    if created:
        policy.write_text("#!/bin/sh\nexit 101\n")
        policy.chmod(0o755)
    try:
        env = dict(os.environ, DEBIAN_FRONTEND="noninteractive")
        result = subprocess.run(["apt-get", "install", "-y", *PACKAGES], env=env, capture_output=True, text=True)
    finally:
        if created:
            policy.unlink()
    return result.returncode == 0 and all(shutil.which(tool) for tool in ("slurmctld", "slurmd", "sbatch", "munged"))


class Cluster:
    """munged, slurmctld and slurmd, each stopped by the PID it recorded."""

    def __init__(self, work):
        self.work = work
        self.pid_files = []
        self.env = dict(os.environ, SLURM_CONF=str(work / "slurm.conf"))

    def start(self):
        self._start_munge()
        host = socket.gethostname().split(".")[0]
        node = subprocess.run(["slurmd", "-C"], capture_output=True, text=True, check=True).stdout.splitlines()[0]
        for folder in ("state", "spool"):
            (self.work / folder).mkdir()
        (self.work / "slurm.conf").write_text("\n".join([
            "ClusterName=bboe-test", f"SlurmctldHost={host}", "SlurmUser=root", "SlurmdUser=root",
            "AuthType=auth/munge", "CredType=cred/munge",
            "ProctrackType=proctrack/linuxproc", "TaskPlugin=task/none",
            "SelectType=select/cons_tres", "SelectTypeParameters=CR_Core",
            "AccountingStorageType=accounting_storage/none", "JobAcctGatherType=jobacct_gather/none",
            f"StateSaveLocation={self.work}/state", f"SlurmdSpoolDir={self.work}/spool",
            f"SlurmctldPidFile={self.work}/slurmctld.pid", f"SlurmdPidFile={self.work}/slurmd.pid",
            f"SlurmctldLogFile={self.work}/slurmctld.log", f"SlurmdLogFile={self.work}/slurmd.log",
            "SchedulerParameters=batch_sched_delay=0", "MinJobAge=4", "ReturnToService=2",
            f"{node} State=UNKNOWN",
            "PartitionName=test Nodes=ALL Default=YES MaxTime=INFINITE State=UP", ""]))
        run(["slurmctld", "-c"], self.env)
        self.pid_files.append(self.work / "slurmctld.pid")
        run(["slurmd"], self.env)
        self.pid_files.append(self.work / "slurmd.pid")
        deadline = time.monotonic() + 60
        while time.monotonic() < deadline:
            state = run(["sinfo", "-h", "-o", "%T"], self.env, check=False).stdout.strip()
            if state == "idle":
                return
            time.sleep(0.2)
        raise RuntimeError(f"the node never became idle (sinfo: {state!r}); see {self.work}/slurmctld.log")

    def _start_munge(self):
        if subprocess.run("munge -n | unmunge", shell=True, capture_output=True).returncode == 0:
            return  # a munged already runs: use it, leave it
        key = pathlib.Path("/etc/munge/munge.key")
        if not key.exists():
            run(["mungekey", "--create", "--keyfile", str(key)], None)
            shutil.chown(key, "munge", "munge")
            key.chmod(0o400)
        run_dir = pathlib.Path("/run/munge")
        run_dir.mkdir(parents=True, exist_ok=True)
        shutil.chown(run_dir, "munge", "munge")
        pid_file = run_dir / "bboe-test-munged.pid"
        run(["runuser", "-u", "munge", "--", "munged", f"--pid-file={pid_file}"], None)
        self.pid_files.append(pid_file)

    def stop(self):
        for pid_file in reversed(self.pid_files):
            try:
                pid = int(pid_file.read_text().split()[0])
            except (OSError, ValueError, IndexError):
                continue
            try:
                os.kill(pid, signal.SIGTERM)
            except ProcessLookupError:
                continue
            deadline = time.monotonic() + 10
            while time.monotonic() < deadline:
                try:
                    os.kill(pid, 0)
                except ProcessLookupError:
                    break
                time.sleep(0.1)
            else:
                os.kill(pid, signal.SIGKILL)

    def wait_for(self, job, timeout=300):
        """Until every task of the job has ended (or its record expired, MinJobAge after it did)."""
        deadline = time.monotonic() + timeout
        while time.monotonic() < deadline:
            shown = run(["scontrol", "-o", "show", "job", job], self.env, check=False)
            if shown.returncode != 0 and "Invalid job id" in shown.stdout + shown.stderr:
                return
            if shown.returncode == 0:
                states = [word.split("=", 1)[1] for word in shown.stdout.split() if word.startswith("JobState=")]
                if states and all(state in ENDED for state in states):
                    return
            time.sleep(0.2)
        raise RuntimeError(f"job {job} has not ended after {timeout} s")


def manifest(path, name, source, body):
    scenarios = pathlib.Path(source) / "experiments" / "scenarios"
    path.write_text(f"name: {name}\n" + body.format(scenarios=scenarios))
    return path


TINY = """scenarios: [{scenarios}/easy.yaml, {scenarios}/unicycle.yaml]
planners:
  - {{name: bboe, params: {{k_bias: [0.75, 0.85]}}}}
  - {{name: bboe_uni, params: {{k_bias: 0.85}}}}
  - {{name: rrt}}
trials: 3
time_limit_s: 60
max_iterations: 300
seed: 3
"""
# Iteration-bound trials of about 0.4 s each, so a task can be cancelled mid-run.
SLOW = """scenarios: [{scenarios}/easy.yaml]
planners:
  - {{name: rrt_star, params: {{continue_after_first: true}}}}
trials: 10
time_limit_s: 60
max_iterations: 1500
seed: 4
"""


def rows(db, sql=OUTCOMES):
    with sqlite3.connect(f"file:{db}?mode=ro", uri=True) as connection:
        return connection.execute(sql).fetchall()


def committed(db):
    """Runs committed so far; 0 while the task has not yet created the database or its tables."""
    try:
        return rows(db, "SELECT COUNT(*) FROM runs")[0][0] if db.exists() else 0
    except sqlite3.OperationalError:
        return 0


def submit(bboe, cluster, manifest_path, out, shards, *extra):
    output = run([bboe, "slurm", str(manifest_path), "--out", str(out), "--shards", str(shards), "--cpus-per-task", "1",
                  "--submit", *extra], cluster.env).stdout
    words = output.split("submitted array job ")[1].split()
    return words[0], words[4]  # "<array> and merge job <merge> ..."


def check(condition, message):
    if not condition:
        raise AssertionError(message)


def main():
    if len(sys.argv) != 3:
        sys.exit(__doc__)
    bboe, source = sys.argv[1], sys.argv[2]
    if os.geteuid() != 0:
        log("SKIP: the SLURM test needs root (it installs and starts munged, slurmctld and slurmd)")
        return SKIP
    if not install_packages():
        log(f"SKIP: cannot install {' '.join(PACKAGES)} with apt-get")
        return SKIP
    work = pathlib.Path(tempfile.mkdtemp(prefix="bboe-slurm-"))
    os.chmod(work, 0o755)
    cluster = Cluster(work)
    try:
        started = time.monotonic()
        cluster.start()
        log(f"bring-up: {time.monotonic() - started:.1f} s (munged, slurmctld -c, slurmd, node idle)")

        tiny = manifest(work / "tiny.yaml", "tiny", source, TINY)
        slow = manifest(work / "slow.yaml", "slow", source, SLOW)
        for path, trials in ((tiny, 24), (slow, 10)):
            started = time.monotonic()
            local = work / f"local_{path.stem}"
            run([bboe, "--threads", "2", "sweep", str(path), "--out", str(local)], cluster.env)
            local_s = time.monotonic() - started
            started = time.monotonic()
            out = work / f"cluster_{path.stem}"
            array, merge = submit(bboe, cluster, path, out, 4)
            cluster.wait_for(array)
            cluster.wait_for(merge)
            cluster_s = time.monotonic() - started
            log(f"{path.stem}, {trials} trials: local sweep (2 threads) {local_s:.1f} s; "
                f"4-shard SLURM array (1 CPU per task, 2 at a time) and merge {cluster_s:.1f} s")
            merged = out / "results.db"
            check(merged.exists(), f"the merge job wrote no results.db; see {out}/slurm/merge.out")
            check(rows(merged) == rows(local / "results.db"), f"{path.stem}: the merged outcomes differ from the local sweep's")
            check(len(rows(merged)) == trials, f"{len(rows(merged))} merged runs, expected {trials}")
            sizes = [rows(out / "shards" / f"{i}.db", "SELECT COUNT(*) FROM bboe_shard_trials")[0][0] for i in range(4)]
            check(max(sizes) - min(sizes) <= 1, f"shard sizes {sizes} differ by more than one trial")
            log(f"{path.stem}: the merged database equals the local one ({trials} runs); shard sizes {sizes}")

        out = work / "cancelled"
        array, merge = submit(bboe, cluster, slow, out, 2)
        shard = out / "shards" / "1.db"
        deadline = time.monotonic() + 120
        while committed(shard) < 1:
            check(time.monotonic() < deadline, "shard 1 committed nothing within 120 s")
            time.sleep(0.05)
        run(["scancel", f"{array}_1"], cluster.env)
        cluster.wait_for(array)
        before = rows(shard, "SELECT run_key, seed, cost FROM runs ORDER BY run_key")
        planned = rows(shard, "SELECT COUNT(*) FROM bboe_shard_trials")[0][0]
        check(len(before) < planned, f"shard 1 finished ({len(before)} of {planned}) before it was cancelled")
        run(["scancel", merge], cluster.env)  # its dependency can no longer be met
        array, merge = submit(bboe, cluster, slow, out, 2, "--only", "1")
        cluster.wait_for(array)
        cluster.wait_for(merge)
        after = rows(shard, "SELECT run_key, seed, cost FROM runs ORDER BY run_key")
        check(len(after) == planned and len({r[0] for r in after}) == planned, f"shard 1 holds {len(after)} runs, planned {planned}")
        check(all(r in after for r in before), "a run committed before the cancel changed or vanished")
        total = rows(out / "results.db", "SELECT COUNT(*), COUNT(DISTINCT run_key) FROM runs")[0]
        check(total == (10, 10), f"the merged database holds {total} runs (distinct keys), expected 10")
        log(f"cancelled task: {len(before)} of {planned} trials committed; resubmitted with --only 1; merged 10 runs, none repeated")

        foreign = work / "foreign"
        run([bboe, "sweep", str(tiny), "--out", str(foreign), "--shard", "0/2"], cluster.env)
        shutil.copy(foreign / "shards" / "0.db", out / "shards" / "0.db")
        refused = run([bboe, "merge", str(out)], cluster.env, check=False)
        lines = (refused.stdout + refused.stderr).strip().splitlines()
        check(refused.returncode == 2 and len(lines) == 1 and "manifest" in lines[0], f"merge of a foreign shard: {refused}")
        log(f"a shard of another manifest is refused: {lines[0]}")
        return 0
    except Exception as error:  # noqa: BLE001 - report, then tear down
        log(f"FAILED: {error}")
        for name in ("slurmctld.log", "slurmd.log"):
            path = work / name
            if path.exists():
                log(f"--- {name} (last lines)\n" + "\n".join(path.read_text().splitlines()[-15:]))
        return 1
    finally:
        cluster.stop()


if __name__ == "__main__":
    sys.exit(main())
