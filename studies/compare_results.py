"""Whether two results trees hold the same results: every NetCDF file equal by
``xr.testing.assert_identical`` once the ``jns_git_commit`` attribute is set aside, every CSV and
Markdown table equal as text. For refactorings (the same config at two commits) and for
determinism. Usage: compare_results.py RESULTS_A RESULTS_B; exit 1 on the first difference."""

import sys
from pathlib import Path

import xarray as xr


def files(root: Path) -> list[Path]:
    return sorted(p.relative_to(root) for p in root.rglob("*") if p.is_file())


def without_commit(ds: xr.Dataset) -> xr.Dataset:
    ds.attrs.pop("jns_git_commit", None)
    return ds


if len(sys.argv) != 3 or not all(Path(arg).is_dir() for arg in sys.argv[1:]):
    print("usage: compare_results.py RESULTS_A RESULTS_B (two results folders)", file=sys.stderr)
    sys.exit(2)
a, b = (Path(arg) for arg in sys.argv[1:3])
if files(a) != files(b):
    sys.exit(f"the trees hold different files: {sorted(set(files(a)) ^ set(files(b)))}")
counts = {"NetCDF": 0, "tables": 0}
for rel in files(a):
    if rel.suffix == ".nc":
        with xr.open_dataset(a / rel) as x, xr.open_dataset(b / rel) as y:
            try:
                xr.testing.assert_identical(without_commit(x.load()), without_commit(y.load()))
            except AssertionError as err:
                sys.exit(f"{rel} differs:\n{err}")
        counts["NetCDF"] += 1
    elif rel.suffix in (".csv", ".md"):
        if (a / rel).read_text() != (b / rel).read_text():
            sys.exit(f"{rel} differs")
        counts["tables"] += 1
print(f"identical: {counts['NetCDF']} NetCDF files, {counts['tables']} tables")
