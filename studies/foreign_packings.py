"""What jns measures of packings made by other programs (e.g. the paper's authors' 2D and 3D
tiles, ColtonKawamura/GranMA `in/2D/...`, `in/3D/tile_15by15by15/*.mat`), beside what each
file says of itself: the pressure the file stores, jns' P_hat and mean contact number z of the
file as it is (rattlers included: the authors' convention), and after jns' import (:func:`jns.packings.sources.
import_packing`, rattlers removed) its P_hat, phi, mean contact number z, the rattlers removed
and the largest net force.

Usage: python studies/foreign_packings.py FILE [FILE ...]   (any format `jns import` reads)
"""

import sys
from pathlib import Path

from jns.contacts import find_contacts
from jns.errors import JnsError
from jns.packings.sources import import_packing, read_source

COLUMNS = (
    "file",
    "dim",
    "N",
    "P (file)",
    "P_hat (as is)",
    "z (as is)",
    "P_hat",
    "phi",
    "z",
    "rattlers",
    "max |F|",
)


def row(path: Path) -> tuple:
    source = read_source(path)
    packing = import_packing(source)
    a = packing.attrs
    contacts = find_contacts(source.position, source.diameter, source.box)  # rattlers included
    return (
        path.name,
        len(source.box),
        len(source.diameter),
        f"{a.get('source_pressure', float('nan')):.6g}",
        f"{a['source_P_hat']:.6g}",
        f"{2 * len(contacts) / len(source.diameter):.3f}",
        f"{a['P_hat']:.6g}",
        f"{a['phi']:.4f}",
        f"{a['z_mean']:.3f}",
        a["n_rattlers_removed"],
        f"{a['max_force']:.2g}",
    )


def main(paths: list[str]) -> int:
    if not paths:
        print(__doc__.strip().splitlines()[-1], file=sys.stderr)
        return 2
    print("\t".join(COLUMNS))
    for path in paths:
        try:
            print("\t".join(str(value) for value in row(Path(path))))
        except JnsError as err:
            print(f"{path}: {err}", file=sys.stderr)
            return 2
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
