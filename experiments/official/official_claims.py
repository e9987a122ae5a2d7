"""The official Table II claims (the official BBoE repository's README), tested as the seed
paper's are (experiments/report/verdicts.py): once on the official published success counts
(transcribed in published_results.yaml; they hold no per-trial times), once on our rerun of the
official benchmark (experiments/official_table2*.yaml), where our bboe_official stands for BBoE
and each official row is matched to ours as side_by_side.py matches them."""

import os
import sys

import yaml

HERE = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, os.path.join(HERE, "..", "report"))
sys.path.insert(0, HERE)
from side_by_side import COLUMNS, ROWS, column_of, matches, official_row, row_params  # noqa: E402
from verdicts import Arm, Claim, compare  # noqa: E402

PUBLISHED = os.path.join(HERE, "published_results.yaml")
SOURCE = "official repository README, Table II"


def published_arms(path=PUBLISHED):
    """{(column, official row): Arm} of success counts only."""
    with open(path, encoding="utf-8") as f:
        data = yaml.safe_load(f)
    return {(column, row): Arm(f"{row} (published)", cell["trials"], cell["successes"])
            for column, rows in data["from_logs"].items() for row, cell in rows.items()}


def rerun_arms(runs):
    """{(column, official row): Arm} of our rerun (the official_table2* sweeps only: this
    project's own unicycle and car scenes share those names); our bboe_official is the row BBoE."""
    arms = {}
    runs = [r for r in runs if r.sweep.startswith("official_table2")]
    for column in COLUMNS:
        in_column = [r for r in runs if column_of(r.experiment) == column]
        for names, planner, params in ROWS:
            row = official_row(names, column)
            if row is None or planner == "bboe":
                continue
            chosen = [r for r in in_column if matches(r, planner, row_params(params, column))]
            if chosen and (column, row) not in arms:
                arms[(column, row)] = Arm.of_runs(f"{chosen[0].config} (ours as {row})", chosen)
    return arms


def _cells(arms, metric, peers_of):
    cells = []
    for column in COLUMNS:
        bboe = arms.get((column, "BBoE"))
        for row in peers_of(column):
            cells.append(compare(column, metric, bboe, arms[(column, row)]))
    return cells


def gbrrt_row(arms, column):
    """The row of the planner BBoE extends in a column: GBRRT-MC where the table splits GBRRT into
    variants, else GBRRT; never GBRRT-EB, whatever order the rows come in."""
    rows = {r for (c, r) in arms if c == column}
    return [r for r in ("GBRRT-MC", "GBRRT") if r in rows][:1]


def official_claims(runs):
    published, ours = published_arms(), rerun_arms(runs)
    peers = lambda arms: (lambda column: sorted(r for (c, r) in arms if c == column and r != "BBoE"))
    gbrrt = lambda arms: (lambda column: gbrrt_row(arms, column))
    return [
        Claim(f"{SOURCE}, as published", "BBoE's success rate is the highest in every column (published counts)",
              _cells(published, "success", peers(published))),
        Claim(f"{SOURCE}, our rerun", "BBoE's success rate is the highest in every column (our rerun)",
              _cells(ours, "success", peers(ours))),
        Claim(f"{SOURCE}, our rerun", "BBoE is faster than GBRRT(-MC), the planner it extends, in every column (our rerun)",
              _cells(ours, "time", gbrrt(ours))),
    ]
