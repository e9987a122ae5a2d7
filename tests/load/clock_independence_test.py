#!/usr/bin/python3
"""Iteration-bound trials give the same results whatever the machine's load or clock (issue 27).

One iteration-bound sweep (every planner family, OMPL's included, shortcut smoothing on, two
threads) runs three
times: on a quiet machine; beside busy processes on every core; and under faketime with the
clock running ten times fast, so that every clock read in planning, smoothing or the sweep sees
a machine ten times slower. Every recorded outcome except the timings must be identical.

    tests/load/clock_independence_test.py BBOE_BINARY [--slurm SLURM_TEST ROOT]

With --slurm it instead runs the SLURM end-to-end test (tests/slurm/slurm_test.py BBOE ROOT)
beside the same busy processes, and passes its exit code on (77: skipped).
"""
import multiprocessing
import os
import pathlib
import shutil
import sqlite3
import subprocess
import sys
import tempfile

ROOT = pathlib.Path(__file__).resolve().parents[2]
SCENARIOS = ROOT / "experiments" / "scenarios"
MANIFEST = f"""name: clock_independence
scenarios: [{SCENARIOS / 'medium.yaml'}, {SCENARIOS / 'unicycle.yaml'}, {SCENARIOS / 'car_with_trailer.yaml'}]
planners:
  - {{name: bboe}}
  - {{name: bboe_official}}
  - {{name: gbrrt}}
  - {{name: rrt}}
  - {{name: rrt_star}}
  - {{name: db_rrt_c}}
  - {{name: bboe+connect}}
  - {{name: sst}}
  - {{name: ompl.rrt}}
trials: 2
time_limit_s: 300
max_iterations: 1500
seed: 3
smooth: {{shortcut: true, shortcut_time: 0.05}}
"""
# Everything a trial records except how long it took.
OUTCOME = """SELECT run_key, status, solved, cost, iterations, propagation_attempts, collision_checks, verdict,
                  solution_segments, graph_states, travel_time, smoothed, shortcut_length, path_length_after,
                  travel_time_after, max_acceleration_after
             FROM runs ORDER BY run_key"""


def busy(stop):
    x = 0
    while not stop.is_set():
        for i in range(100000):
            x += i * i


class Load:
    """Two busy processes per core for the duration of a `with` block."""

    def __enter__(self):
        self.stop = multiprocessing.Event()
        self.workers = [multiprocessing.Process(target=busy, args=(self.stop,)) for _ in range(2 * os.cpu_count())]
        for w in self.workers:
            w.start()
        return self

    def __exit__(self, *exc):
        self.stop.set()
        for w in self.workers:
            w.join()


def sweep(binary, manifest, out, prefix=()):
    run = subprocess.run([*prefix, binary, "--threads", "2", "sweep", str(manifest), "--out", str(out)],
                         capture_output=True, text=True)
    if run.returncode != 0:
        sys.exit(f"sweep into {out} failed ({run.returncode}): {run.stdout[-2000:]} {run.stderr[-2000:]}")
    with sqlite3.connect(out / "results.db") as db:
        return db.execute(OUTCOME).fetchall()


def differences(label, quiet, other):
    found = [f"{label}: {len(other)} trials, quiet {len(quiet)}"] if len(quiet) != len(other) else []
    return found + [f"{label}: {x} != quiet {y}" for x, y in zip(other, quiet) if x != y]


def main():
    if len(sys.argv) == 5 and sys.argv[2] == "--slurm":
        with Load():
            return subprocess.run(["/usr/bin/python3", sys.argv[3], sys.argv[1], sys.argv[4]]).returncode
    if len(sys.argv) != 2:
        sys.exit(__doc__)
    binary = sys.argv[1]
    faketime = shutil.which("faketime")
    if faketime is None:
        sys.exit("faketime is not installed (Debian package faketime; scripts/setup installs it)")
    with tempfile.TemporaryDirectory() as tmp:
        manifest = pathlib.Path(tmp) / "clock_independence.yaml"
        manifest.write_text(MANIFEST)
        quiet = sweep(binary, manifest, pathlib.Path(tmp) / "quiet")
        with Load():
            loaded = sweep(binary, manifest, pathlib.Path(tmp) / "loaded")
        slowed = sweep(binary, manifest, pathlib.Path(tmp) / "slowed", (faketime, "-f", "+0 x10"))
    solved = sum(1 for row in quiet if row[2])
    smoothed = sum(1 for row in quiet if row[11])
    print(f"{len(quiet)} trials, {solved} solved, {smoothed} smoothed")
    found = differences("under load", quiet, loaded) + differences("clock x10", quiet, slowed)
    for line in found[:20]:
        print(line)
    if solved == 0:
        found.append("no trial solved: the comparison would prove nothing")
    print("identical in all three runs" if not found else f"{len(found)} differences")
    return 1 if found else 0


if __name__ == "__main__":
    sys.exit(main())
