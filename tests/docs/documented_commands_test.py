#!/usr/bin/python3
"""The documentation as a test: every shell block of the project's Markdown runs, command by
command, as a reader would type it, in one scratch folder and in the order the pages are read, so
that each command works on what the commands before it wrote.

    documented_commands_test.py BINARY_DIR SOURCE_DIR

The scratch folder mirrors the checkout (symlinks), with `build/release` the build under test and
`bboe` on PATH. Every experiment manifest there is a smaller copy of the shipped one (its first
scenario, one trial, a budget of at most one second), so the sweeps the pages show run in seconds.
A command runs as written, and must exit 0, unless it is listed below: NOT_RUN with the reason,
SMALLER with the replacement text, or EXPECTED_EXIT with its code and why. An entry that names no documented command fails the test, so that the tables
follow the pages. After each command, every file it was told to write (--out, -o, --svg,
--ompl-log, --dynobench) must exist.
"""
import os
import pathlib
import re
import shlex
import shutil
import subprocess
import sys
import time

import yaml

# The pages, in reading order: the README first, as a new user reads it.
PAGES = ["README.md", "experiments/README.md", "docs/sanitizers.md", "paper/speed.md",
         "paper/official_benchmark/README.md"]
SHELL_FENCES = {"sh", "bash", "shell"}

# (page, command as written) -> why it is not run.
NOT_RUN = {
    ("README.md", "scripts/test   # every test (GoogleTest unit tests and end-to-end tests, via ctest)"):
        "the test command itself: it runs this test",
    ("README.md", "bboe --plugin libmine.so list          # its planners beside ours; also for plan, bench and sweep"):
        "libmine.so stands for the reader's plug-in; Package.ExampleConsumerBuildsAgainstTheInstallAndPlans builds "
        "examples/custom_strategy's plug-in and plans through `bboe --plugin`",
    ("docs/sanitizers.md", "cmake --preset debug && cmake --build --preset debug && ctest --preset debug"):
        "a second whole build and suite under AddressSanitizer (docs/sanitizers.md gives its time); run by hand",
    ("docs/sanitizers.md", "cmake --preset tsan && cmake --build --preset tsan && ctest --preset tsan"):
        "a third whole build under ThreadSanitizer with clang-14 (docs/sanitizers.md gives its time); run by hand",
    ("paper/official_benchmark/README.md",
     "bboe bench experiments/scenarios/official/{unicycle,car_with_trailer,treaded}.yaml "
     "experiments/scenarios/official/tiers/{easy_15795,medium_16795,hard_17797,very_hard_18795}.yaml "
     "--planner P ... --seeds 1 --time-limit 5"):
        "a template: P ... stands for each planner of the table",
}
# (page, command as written) -> the command run instead: the same command, smaller.
SMALLER = {
    ("README.md", "scripts/main   # the main job on the embedded defaults"):
        # Set-up already ran (ctest runs on the build); one bench seed and 2 s plans; the quick
        # manifest of the scratch folder (shrunk like every other manifest).
        'BBOE_NO_SETUP=1 BBOE_OUT="$PWD/out/main" BBOE_MAIN_SEEDS=1 BBOE_MAIN_TIME_LIMIT=2 '
        'BBOE_MAIN_MANIFEST="$PWD/experiments/quick.yaml" scripts/main',
    ("README.md", "bboe slurm experiments/main_results.yaml --out out/main --shards 8 --cpus-per-task 4 "
                  "--partition short --time 02:00:00 --submit                        # array job + a merge job after it succeeds"):
        # Without --submit it writes the job scripts only: submitting needs a SLURM controller,
        # which Slurm.ShardedSweepsMergeToTheLocalResults brings up and submits to.
        "bboe slurm experiments/main_results.yaml --out out/main --shards 8 --cpus-per-task 4 "
        "--partition short --time 02:00:00",
    ("README.md", "bboe slurm experiments/main_results.yaml --out out/main --shards 8 --cpus-per-task 4 --only 3,7 "
                  "--submit   # resubmit two shards"):
        "bboe slurm experiments/main_results.yaml --out out/main --shards 8 --cpus-per-task 4 --only 3,7",
    ("paper/speed.md",
     "bboe bench experiments/scenarios/{easy,hard,very_hard}.yaml --planner bboe --planner bboe_table --planner bboe_uni "
     "--planner bboe_directed --planner gbrrt --planner rrt --planner ompl.rrt --planner ompl.sst --planner ompl.kpiece1 "
     "--seeds 20 --time-limit 10"):
        "bboe bench experiments/scenarios/{easy,hard,very_hard}.yaml --planner bboe --planner bboe_table --planner bboe_uni "
        "--planner bboe_directed --planner gbrrt --planner rrt --planner ompl.rrt --planner ompl.sst --planner ompl.kpiece1 "
        "--seeds 1 --time-limit 2",
    ("paper/speed.md",
     "bboe bench experiments/scenarios/{unicycle,car_with_trailer}.yaml --planner bboe --planner bboe_table "
     "--planner bboe_uni --planner gbrrt --planner rrt --seeds 20 --time-limit 10"):
        "bboe bench experiments/scenarios/{unicycle,car_with_trailer}.yaml --planner bboe --planner bboe_table "
        "--planner bboe_uni --planner gbrrt --planner rrt --seeds 1 --time-limit 2",
    ("README.md", "build/release/framework/bundle/bboe_bundle_benchmark   # incl. beta_biased queries at 10k/100k/1M "
                  "edges, index and rank-table build, lookup, rank error"):
        # The 1M-edge fixtures take most of a minute to build; the 10k ones show the binary runs.
        "build/release/framework/bundle/bboe_bundle_benchmark --benchmark_min_time=0.01 --benchmark_filter=/10000$",
    ("README.md", "build/release/systems/bboe_systems_benchmark        # one RK4 step per system"):
        "build/release/systems/bboe_systems_benchmark --benchmark_min_time=0.01",
    ("README.md", "build/release/framework/world/collision_benchmark   # one footprint check per system"):
        "build/release/framework/world/collision_benchmark --benchmark_min_time=0.01",
}
# (page, command as written) -> (the exit code it must give, why it is not 0).
EXPECTED_EXIT = {
    ("README.md", "bboe merge out/main                                                   # shards/*.db -> out/main/results.db (idempotent)"):
        (1, "the page runs shard 3 of 8 only, so merge merges it and names the seven missing shards"),
}
WRITTEN_FILE_FLAGS = {"--out", "-o", "--svg", "--ompl-log", "--dynobench"}
COMMAND_TIMEOUT_S = 600


def shell_blocks(page_text):
    """The (first line number, lines) of every shell-fenced block."""
    blocks, current, start = [], None, 0
    for number, line in enumerate(page_text.splitlines(), 1):
        fence = re.match(r"^```(\S*)", line)
        if fence and current is None:
            current, start = ([] if fence.group(1) in SHELL_FENCES else "other"), number
        elif fence:
            if current != "other":
                blocks.append((start, current))
            current = None
        elif current not in (None, "other"):
            current.append(line)
    return blocks


def commands(lines):
    """A block's commands: continuation lines joined with a space; a loop or a quoted multi-line
    argument kept whole, its lines joined with newlines."""
    result, pending, continued = [], "", False
    for line in lines:
        if not pending and not line.strip():
            continue
        if not pending:
            pending = line
        elif continued:
            pending = f"{pending} {line.strip()}"
        else:
            pending = f"{pending}\n{line}"
        continued = pending.endswith("\\")
        if continued:
            pending = pending[:-1].rstrip()
            continue
        opens_loop = re.match(r"\s*(for|while|until)\b", pending) and not re.search(r"\bdone\b", pending)
        if not complete(pending) or opens_loop:
            continue
        result.append(pending if "\n" in pending else re.sub(r"\s+", " ", pending).strip())
        pending = ""
    assert not pending, f"unterminated command: {pending}"
    return result


def complete(text):
    """Whether shell text closes every quote it opens (a quote inside a comment opens none)."""
    try:
        shlex.split(text, comments=True)
        return True
    except ValueError:
        return False


def key_text(command):
    return re.sub(r"[ \t]+", " ", command).strip()


def written_files(command):
    try:
        tokens = shlex.split(command, comments=True)
    except ValueError:
        return []
    return [tokens[i + 1] for i, t in enumerate(tokens[:-1]) if t in WRITTEN_FILE_FLAGS and "$" not in tokens[i + 1]]


def shrink_manifest(source, target):
    manifest = yaml.safe_load(source.read_text())
    first = manifest["scenarios"][0]
    if isinstance(first, dict) and "path" in first:
        first = first["path"]
    elif isinstance(first, dict) and "random" in first:
        first["random"]["count"] = 1
    manifest["scenarios"] = [first]
    manifest["trials"] = 1
    manifest["time_limit_s"] = min(float(manifest.get("time_limit_s", 1)), 1.0)
    target.write_text(yaml.safe_dump(manifest, sort_keys=False))


def pages_with_commands(source_dir):
    """Every Markdown page of the checkout (git's tracked files) that holds a shell block."""
    listed = subprocess.run(["git", "-C", str(source_dir), "ls-files", "*.md"], capture_output=True, text=True)
    if listed.returncode != 0:  # not a git checkout (an exported tree): every page below the source
        names = [str(p.relative_to(source_dir)) for p in source_dir.rglob("*.md") if "build" not in p.parts]
    else:
        names = listed.stdout.split()
    return {name for name in names if shell_blocks((source_dir / name).read_text())}


def scratch_checkout(source_dir, binary_dir, work):
    work.mkdir(parents=True)
    for entry in source_dir.iterdir():
        if entry.name not in ("build", "out", "results", "report", ".git", "experiments"):
            (work / entry.name).symlink_to(entry)
    (work / "build").mkdir()
    (work / "build" / "release").symlink_to(binary_dir)
    experiments = work / "experiments"
    experiments.mkdir()
    for entry in (source_dir / "experiments").iterdir():
        if entry.suffix == ".yaml":
            shrink_manifest(entry, experiments / entry.name)
        else:
            (experiments / entry.name).symlink_to(entry)


def main():
    not_run = {(page, key_text(command)): why for (page, command), why in NOT_RUN.items()}
    smaller = {(page, key_text(command)): text for (page, command), text in SMALLER.items()}
    expected_exit = {(page, key_text(command)): code for (page, command), (code, _) in EXPECTED_EXIT.items()}
    binary_dir, source_dir = (pathlib.Path(p).resolve() for p in sys.argv[1:3])
    work = binary_dir / "documented_commands" / str(os.getpid())
    scratch_checkout(source_dir, binary_dir, work)
    env = dict(os.environ, PATH=f"{binary_dir}:{os.environ['PATH']}")
    env.setdefault("BBOE_CACHE_DIR", str(binary_dir / "bundle-cache"))
    failures, used, ran, skipped = [], set(), 0, []
    for page in PAGES:
        for start, lines in shell_blocks((source_dir / page).read_text()):
            for command in commands(lines):
                key = (page, key_text(command))
                if key in not_run:
                    used.add(key)
                    skipped.append(f"{page}:{start}: {key[1]}\n    not run: {not_run[key]}")
                    continue
                run_text = smaller.get(key, command)
                if key in smaller:
                    used.add(key)
                # The scratch folder's build/release is the build under test: a configure there
                # would point that build at the scratch folder.
                if (re.search(r"(^|[;&|\s])scripts/(setup|test|main)\b", run_text) and "BBOE_NO_SETUP=1" not in run_text
                        or re.search(r"\bcmake\b", run_text)):
                    failures.append(f"{page}:{start}: `{run_text}` would set up and build again under the test; "
                                    "list it in NOT_RUN or SMALLER")
                    continue
                began = time.monotonic()
                try:
                    run = subprocess.run(["bash", "-euo", "pipefail", "-c", run_text], cwd=work, env=env,
                                         capture_output=True, text=True, timeout=COMMAND_TIMEOUT_S)
                    code, output = run.returncode, (run.stdout + run.stderr)
                except subprocess.TimeoutExpired:
                    code, output = "timeout", ""
                ran += 1
                print(f"[{time.monotonic() - began:6.1f} s] {page}:{start}: {run_text}", flush=True)
                missing = [f for f in written_files(run_text) if not (work / f).exists()]
                if key in expected_exit:
                    used.add(key)
                if code != expected_exit.get(key, 0) or missing:
                    tail = "\n      ".join(output.strip().splitlines()[-8:])
                    failures.append(f"{page}:{start}: `{run_text}` exit {code}"
                                    + (f", did not write {missing}" if missing else "") + f"\n      {tail}")
    for page in pages_with_commands(source_dir) - set(PAGES):
        failures.append(f"{page}: a page with shell blocks that the test does not read; add it to PAGES")
    for page, command in sorted((set(not_run) | set(smaller) | set(expected_exit)) - used):
        failures.append(f"{page}: the test's table names `{command}`, which the page no longer documents")
    print(f"\n{ran} documented commands run; {len(skipped)} not run:")
    for line in skipped:
        print("  " + line)
    if failures:
        print(f"\n{len(failures)} failed:\n" + "\n".join(failures) + f"\n(the scratch checkout is kept: {work})")
        return 1
    shutil.rmtree(work)
    return 0


if __name__ == "__main__":
    sys.exit(main())
