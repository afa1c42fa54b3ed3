"""The ``jns`` command line. Bad input exits with status 2 and one line on stderr."""

from __future__ import annotations

import argparse
import sys
import time

from jns.errors import JnsError


class _Parser(argparse.ArgumentParser):
    def error(self, message):  # one line, not argparse's usage block
        self.exit(2, f"{self.prog}: error: {message}\n")


def _progress(line: str) -> None:
    print(line, file=sys.stderr, flush=True)


def _cmd_packing(args) -> None:
    from jns.io import check_output_path, write_packing
    from jns.packing_generator import generate_packing, validate_request

    validate_request(args.n, args.p_hat)
    check_output_path(args.out)
    start = time.perf_counter()
    packing = generate_packing(args.n, args.p_hat, args.seed, log=_progress)
    config = {"command": "packing", "N": args.n, "P_hat": args.p_hat, "seed": args.seed}
    write_packing(packing, args.out, config)
    a = packing.attrs
    _progress(
        f"wrote {args.out}: N {packing.n} (removed {a['n_rattlers_removed']} rattlers), P_hat {a['P_hat']:.6g}, "
        f"phi {a['phi']:.4f}, z {a['z_mean']:.3f}, {time.perf_counter() - start:.1f} s"
    )


def build_parser() -> argparse.ArgumentParser:
    parser = _Parser(prog="jns", description="Acoustic attenuation in damped jammed disk packings.")
    sub = parser.add_subparsers(dest="command", required=True, parser_class=_Parser)

    p = sub.add_parser("packing", help="make a jammed bidisperse packing in LAMMPS")
    p.add_argument("--n", type=int, required=True, help="number of disks before rattler removal (even, >= 10)")
    p.add_argument("--p-hat", type=float, required=True, help="target dimensionless pressure P_hat, in (0, 0.5]")
    p.add_argument("--seed", type=int, required=True, help="random seed of the initial positions")
    p.add_argument("--out", required=True, help="output NetCDF file")
    p.set_defaults(func=_cmd_packing)
    return parser


def main(argv: list[str] | None = None) -> int:
    args = build_parser().parse_args(argv)
    try:
        args.func(args)
    except JnsError as err:
        print(f"jns {args.command}: error: {err}", file=sys.stderr)
        return 2
    return 0


if __name__ == "__main__":
    sys.exit(main())
