"""How a workflow run spent its time: each stage's summed job wall time (Snakemake's
``benchmarks/**/*.tsv``, column ``s``) and, from the run's Snakemake log, its span and the
seconds in which only one job was running (a core idle on a 2-core machine, if the job had one
thread). For comparing two runs of `make reproduce`. Usage: job_times.py WORKFLOW_FOLDER
[WORKFLOW_FOLDER ...] (folders holding benchmarks/ and .snakemake/log/)."""

import csv
import re
import sys
from collections import defaultdict
from datetime import datetime
from pathlib import Path

STAMP = re.compile(r"\[(\w{3} \w{3} +\d+ [\d:]+ \d{4})\]")


def stage_seconds(folder: Path) -> dict[str, float]:
    """Summed job wall seconds by stage (waves split by solver)."""
    totals = defaultdict(float)
    for path in (folder / "benchmarks").rglob("*.tsv"):
        parts = path.relative_to(folder / "benchmarks").parts
        stage = "/".join(parts[:2]) if parts[0] == "waves" else parts[0]
        with open(path) as table:
            totals[stage] += sum(float(row["s"]) for row in csv.DictReader(table, delimiter="\t"))
    return dict(sorted(totals.items()))


def job_intervals(log: Path) -> list[tuple[datetime, datetime]]:
    """(start, end) of every job in a Snakemake log."""
    started, intervals, now, pending = {}, [], None, False
    for line in log.read_text().splitlines():
        if stamp := STAMP.match(line):
            now = datetime.strptime(stamp.group(1), "%a %b %d %H:%M:%S %Y")
        elif re.match(r"(local)?rule \S+:", line):
            pending = True
        elif pending and (job := re.match(r"\s+jobid: (\d+)", line)):
            started[job.group(1)], pending = now, False
        elif (done := re.match(r"Finished jobid: (\d+)", line)) and done.group(1) in started:
            intervals.append((started.pop(done.group(1)), now))
    return intervals


def one_job_seconds(intervals) -> tuple[int, int]:
    """The span of the run and the whole seconds in which exactly one job was running."""
    first = min(start for start, _ in intervals)
    span = int((max(end for _, end in intervals) - first).total_seconds())
    running = [0] * (span + 1)
    for start, end in intervals:
        for second in range(int((start - first).total_seconds()), int((end - first).total_seconds())):
            running[second] += 1
    return span, sum(1 for count in running if count == 1)


if len(sys.argv) < 2 or not all((Path(arg) / "benchmarks").is_dir() for arg in sys.argv[1:]):
    print("usage: job_times.py WORKFLOW_FOLDER [...] (folders holding benchmarks/)", file=sys.stderr)
    sys.exit(2)
for folder in map(Path, sys.argv[1:]):
    totals = stage_seconds(folder)
    print(f"{folder}: jobs' wall time {sum(totals.values()):.0f} s")
    for stage, seconds in totals.items():
        print(f"  {stage:18s} {seconds:8.1f} s")
    logs = sorted((folder / ".snakemake" / "log").glob("*.snakemake.log"))
    if logs:
        span, alone = one_job_seconds(job_intervals(logs[-1]))
        print(f"  span of {logs[-1].name}: {span} s, one job running for {alone} s")
