#!/usr/bin/python3
"""Smoothing benchmark on fixed inputs: `bboe smooth` on every saved solution of
experiments/smoothing/inputs/ (20 bboe solutions per shipped scenario, written by
make_inputs.py and checked first to be what the binary under test plans), without and with
shortcuts; per scenario, the median times, travel times and path lengths beside the disc lower
bound (path_lower_bound.py), as a markdown table. Times are each call's own (printed by bboe
smooth); "smoothing" is the whole time scaling with its validation, shortcuts excluded.

    experiments/smoothing/bench_smoothing.py BBOE_BINARY [--shortcut-time S] [--out FILE.md]
"""
import argparse
import json
import pathlib
import re
import statistics
import subprocess
import sys
import tempfile

sys.path.insert(0, str(pathlib.Path(__file__).resolve().parent))
import make_inputs  # noqa: E402
import path_lower_bound  # noqa: E402

ROOT = pathlib.Path(__file__).resolve().parents[2]
INPUTS = ROOT / "experiments" / "smoothing" / "inputs"
SCENARIOS = ROOT / "experiments" / "scenarios"
SHIPPED = ["easy", "medium", "hard", "very_hard", "unicycle", "car_with_trailer"]
TIME_LINE = re.compile(r"time: scaling (\S+) s, refinement (\S+) s, smoothing (\S+) s, shortcuts (\S+) s")


def smooth(binary, scenario, solution, extra):
    with tempfile.TemporaryDirectory() as tmp:
        out = pathlib.Path(tmp) / "smoothed.json"
        run = subprocess.run([binary, "smooth", str(scenario), str(solution), "--out", str(out), *extra],
                             capture_output=True, text=True)
        match = TIME_LINE.search(run.stdout)
        if run.returncode not in (0, 1) or not match:
            sys.exit(f"{solution}: bboe smooth failed ({run.returncode}): {run.stderr.strip() or run.stdout.strip()}")
        result = json.loads(out.read_text())
    report = result["statistics"].get("smoothing", {}) if run.returncode == 0 else {}
    scaling, refinement, smoothing, shortcuts = (float(v) for v in match.groups())
    return {"smoothed": run.returncode == 0, "scaling": scaling, "refinement": refinement,
            "smoothing": smoothing, "shortcuts": shortcuts, "report": report,
            "message": next((line for line in run.stdout.splitlines() if line.startswith(("smoothed", "input unchanged"))), "")}


def median(values):
    return statistics.median(values) if values else float("nan")


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("binary")
    parser.add_argument("--shortcut-time", default="0.05")
    parser.add_argument("--out")
    args = parser.parse_args()
    stale = make_inputs.stale_inputs(args.binary)
    if stale:
        sys.exit(f"{len(stale)} inputs are not what {args.binary} plans ({', '.join(stale[:5])}, ...): "
                 "rerun experiments/smoothing/make_inputs.py with it")
    # The shipped scenarios in their order of difficulty, then any other inputs by name.
    names = {p.name.rsplit("_seed", 1)[0] for p in INPUTS.glob("*.json")}
    scenarios = [s for s in SHIPPED if s in names] + sorted(names - set(SHIPPED))
    lines = ["| scenario | paths | smoothed | smoothing ms | scaling + refinement ms | scaling ms | refinement ms | "
             "refined | jerk cut | travel time s: input | time-optimal | result | with shortcuts: smoothed | "
             "shortcut ms | length m: input | after shortcuts | cut | lower bound | unchanged |",
             "|" + "---|" * 19]
    for name in scenarios:
        scenario = SCENARIOS / f"{name}.yaml"
        files = sorted(INPUTS.glob(f"{name}_seed*.json"), key=lambda p: int(p.stem.rsplit("seed", 1)[1]))
        plain = [smooth(args.binary, scenario, f, []) for f in files]
        cut = [smooth(args.binary, scenario, f, ["--shortcut", "--shortcut-time", args.shortcut_time, "--seed", "1"])
               for f in files]
        before = [json.loads(f.read_text()) for f in files]
        ok = [r for r in plain if r["smoothed"]]
        ok_cut = [r for r in cut if r["smoothed"]]
        refined = [r for r in ok if r["report"]["refined"]]
        jerk_cuts = [1.0 - r["report"]["jerk_refined"] / r["report"]["jerk_time_optimal"] for r in refined
                     if r["report"]["jerk_time_optimal"] > 0]
        # The shortcut's own lengths: time scaling re-integrates at other step lengths, which
        # moves the per-step chord sum by millimetres.
        cuts = [1.0 - r["report"]["shortcut"]["path_length_after"] / r["report"]["shortcut"]["path_length_before"]
                for r in ok_cut]
        unchanged = sorted({r["message"] for r in plain + cut if not r["smoothed"]})
        bound = path_lower_bound.lower_bound(scenario)[0]
        lines.append(
            f"| {name} | {len(files)} | {len(ok)} | {median([r['smoothing'] * 1e3 for r in plain]):.2f} | "
            f"{median([(r['scaling'] + r['refinement']) * 1e3 for r in plain]):.2f} | "
            f"{median([r['scaling'] * 1e3 for r in plain]):.2f} | {median([r['refinement'] * 1e3 for r in plain]):.2f} | "
            f"{len(refined)} | {100 * median(jerk_cuts):.0f} % | "
            f"{median([sum(s['duration'] for s in b['segments']) for b in before]):.1f} | "
            f"{median([r['report']['time_optimal_travel_time'] for r in ok]):.1f} | "
            f"{median([r['report']['travel_time_after'] for r in ok]):.1f} | {len(ok_cut)} | "
            f"{median([r['shortcuts'] * 1e3 for r in cut]):.1f} | {median([b['cost'] for b in before]):.2f} | "
            f"{median([r['report']['shortcut']['path_length_after'] for r in ok_cut]):.2f} | {100 * median(cuts):.1f} % | "
            f"{bound:.2f} | {'; '.join(unchanged) if unchanged else 'none'} |")
    text = "\n".join(lines) + "\n"
    if args.out:
        pathlib.Path(args.out).write_text(text)
    print(text, end="")


if __name__ == "__main__":
    main()
