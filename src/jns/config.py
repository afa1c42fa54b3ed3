"""Workflow configs: read and validated the same way by the Snakefile and ``jns plan``.

A config is valid when it matches the package's schema (``config_schema.yaml``; integers must
be integers, not 40.0), every number is finite, and every run it makes passes the same checks
as the command that runs it: the run's request (:mod:`jns.requests`, built as the command
builds it) and, on the packing the config plans, the request's size and band checks; so a
config that validates never fails a job on its parameters. Numbers in exponent form without a dot (1e-1),
which YAML 1.1 reads as strings, are read as numbers.
"""

from __future__ import annotations

import math
import re
from collections.abc import Callable
from functools import cache, partial
from pathlib import Path

import yaml

from jns.errors import JnsError

SCHEMA = Path(__file__).with_name("config_schema.yaml")
# YAML 1.1's floats need a dot; YAML 1.2 and JSON also read these as numbers
_EXPONENT_NUMBER = re.compile(r"^[-+]?([0-9]+|[0-9]*\.[0-9]+)[eE][-+]?[0-9]+$")


MAX_CONFIG_BYTES = 2**20  # a study's config is a few kB; YAML parses a MB in about a second


class _ConfigLoader(yaml.SafeLoader):
    """YAML without anchors or aliases (a 1 kB file of nested aliases expands to billions of
    values in whatever walks it) and without a key written twice (YAML keeps the last)."""

    def compose_node(self, parent, index):
        event = self.peek_event()
        if isinstance(event, yaml.AliasEvent) or getattr(event, "anchor", None) is not None:
            raise _Refused(f"anchors and aliases (&, *) are not allowed, line {event.start_mark.line + 1}")
        return super().compose_node(parent, index)

    def construct_mapping(self, node, deep=False):
        seen = set()
        for key_node, _ in node.value:
            key = self.construct_object(key_node, deep=deep)
            try:
                if key in seen:
                    raise _Refused(
                        f"the key {key!r} is given twice (again on line {key_node.start_mark.line + 1})"
                    )
                seen.add(key)
            except TypeError:  # an unhashable key: SafeLoader refuses it
                pass
        return super().construct_mapping(node, deep)


class _Refused(yaml.YAMLError):
    pass


def load_config(path: str | Path) -> dict:
    """The config in the YAML file ``path``, or a one-line JnsError (missing, above
    MAX_CONFIG_BYTES, not UTF-8, not YAML, with anchors or aliases, a key twice, not a mapping)."""
    path = Path(path)
    if not path.is_file():
        raise JnsError(f"config file not found: {path}")
    size = path.stat().st_size
    if size > MAX_CONFIG_BYTES:
        raise JnsError(
            f"{path}: a config is at most {MAX_CONFIG_BYTES // 2**10} kB, this one is {size:,} bytes"
        )
    try:
        text = path.read_bytes().decode("utf-8")
    except UnicodeDecodeError as err:
        raise JnsError(f"cannot read {path}: not UTF-8 text (at byte offset {err.start})") from None
    try:
        config = yaml.load(text, Loader=_ConfigLoader)
    except _Refused as err:
        raise JnsError(f"{path}: {err}") from None
    except yaml.YAMLError as err:
        raise JnsError(f"cannot read {path}: not YAML ({' '.join(str(err).split())})") from None
    if not isinstance(config, dict):
        got = "an empty file" if config is None else f"{type(config).__name__} {str(config)[:40]!r}"
        raise JnsError(f"{path}: a config must be a mapping of sections (packings, modes, waves), got {got}")
    return config


def _numbers(value):
    """``value`` with exponent-form strings read as numbers, throughout."""
    if isinstance(value, dict):
        return {key: _numbers(item) for key, item in value.items()}
    if isinstance(value, list):
        return [_numbers(item) for item in value]
    if isinstance(value, str) and _EXPONENT_NUMBER.match(value):
        return float(value)
    return value


def _non_finite(value, where=()):
    """The path of the first NaN or infinite number in ``value``, else None."""
    if isinstance(value, dict):
        items = value.items()
    elif isinstance(value, list):
        items = enumerate(value)
    else:
        return where if isinstance(value, float) and not math.isfinite(value) else None
    for key, item in items:
        found = _non_finite(item, (*where, key))
        if found is not None:
            return found
    return None


@cache
def _validator():
    import jsonschema

    base = jsonschema.Draft202012Validator
    strict = base.TYPE_CHECKER.redefine(
        "integer", lambda _, x: isinstance(x, int) and not isinstance(x, bool)
    )
    return jsonschema.validators.extend(base, type_checker=strict)(yaml.safe_load(SCHEMA.read_text()))


def _where(path) -> str:
    return ".".join(map(str, path)) or "config"


def validate_config(config: dict) -> dict:
    """The config with exponent-form strings read as numbers, or a one-line JnsError
    ``<key>: <problem>`` (module docstring)."""
    if not isinstance(config, dict):
        raise JnsError("config: a config must be a mapping of sections (packings, modes, waves)")
    config = _numbers(config)
    bad = _non_finite(config)
    if bad is not None:
        raise JnsError(f"{_where(bad)}: {_lookup(config, bad)} is not a finite number")
    error = next(_validator().iter_errors(config), None)  # the first, in the schema's order
    if error is not None:
        raise JnsError(f"{_where(error.absolute_path)}: {error.message}")
    _check_dim(config)
    _check_imported(config)
    _check_runs(config)
    return config


# the sections a 3D study cannot run yet, and why
NOT_IN_3D = {
    "imported_packings": "the imported files are 2D disk packings",
}


def _check_dim(config: dict) -> None:
    """A config is of one dimension (``packings.dim``): the second shear (polarization 2) is
    3D's, and a 3D study has no section that is 2D only (``NOT_IN_3D``)."""
    from jns.plan import study_dim

    dim = study_dim(config)
    for section in ("waves", "spectra"):
        if dim == 2 and 2 in (config.get(section) or {}).get("polarizations", []):
            raise JnsError(
                f"{section}.polarizations: 2 (the second shear) is an axis of 3D packings: packings.dim is 2"
            )
    for section, why in NOT_IN_3D.items():
        if dim == 3 and config.get(section):
            raise JnsError(f"{section}: not in a 3D study (packings.dim 3): {why}")


def _check_imported(config: dict) -> None:
    """The imported files: labels, their rule names and (N, P_hat, seed) unique (each names its
    files, its jobs and its cells of the cubes), the sections of their stages present, and what
    each declares as jns import checks it (:class:`jns.requests.ImportRequest`)."""
    from jns.requests import ImportRequest
    from jns.workflow_select import rule_name

    c = config.get("imported_packings")
    if not c:
        return
    labels, rules, cells = {}, {}, {}
    for k, f in enumerate(c["files"]):
        where = f"imported_packings.files.{k}"
        if f["label"] in labels:
            raise JnsError(f"{where}: the label {f['label']!r} is also file {labels[f['label']]}'s")
        rule = rule_name("imported", f["label"])  # a rule name keeps no . or -
        if rule in rules:
            k_other = rules[rule]
            raise JnsError(
                f"{where}: the label {f['label']!r} and file {k_other}'s "
                f"{c['files'][k_other]['label']!r} give their jobs one name ({rule})"
            )
        rules[rule] = k
        cell = (f["N"], f["P_hat"], f.get("seed", -1))
        if cell in cells:
            raise JnsError(
                f"{where}: N {cell[0]}, P_hat {cell[1]:g} and seed {cell[2]} are also file {cells[cell]}'s: "
                "give the replicates distinct seeds"
            )
        labels[f["label"]], cells[cell] = k, k
        extra = set(f.get("stages", [])) - set(c["stages"])
        if extra:
            raise JnsError(
                f"{where}.stages: {', '.join(sorted(extra))} is not among imported_packings.stages"
            )
        if f.get("x_period") is not None and f.get("aspect", 1) <= 1:
            raise JnsError(f"{where}.x_period: a repeat length is for a long packing (aspect above 1)")
        try:
            ImportRequest.from_entry(f)  # what jns import checks of its declarations
        except JnsError as err:
            raise JnsError(f"{where}: {err}") from None
    if "spectra" in c["stages"] and not config.get("spectra"):
        raise JnsError(
            "imported_packings.stages: spectra needs the spectra section (its gamma_hat, k_max, ...)"
        )


def _lookup(config, path):
    for key in path:
        config = config[key]
    return config


def _check_runs(config: dict) -> None:
    """Every run of the config through its command's request (:mod:`jns.requests`) and the
    checks of the packing it plans (:func:`_run_checks`); the first refusal, naming the run."""
    for section, run, check in _run_checks(config):
        try:
            check(config, run)
        except JnsError as err:
            name = ", ".join(f"{key} {value}" for key, value in run.items())
            raise JnsError(f"{section} (run {name}): {err}") from None


def _run_checks(config: dict) -> list[tuple[str, dict, Callable]]:
    """(section, run, check) of every run of the config, in the order its refusals are reported."""
    from jns.plan import (
        imported_mode_runs,
        imported_spectrum_runs,
        imported_wave_runs,
        long_packing_runs,
        mode_runs,
        packing_runs,
        picture_runs,
        spectrum_runs,
        wave_runs,
    )

    pictures = partial(_check_modes, pictures=True)
    return [
        *(("packings", run, _check_packing) for run in packing_runs(config)),
        *(("long_channels", run, _check_packing) for run in long_packing_runs(config)),
        *(("modes", run, _check_packing) for run in mode_runs(config)),
        *(("modes", run, _check_modes) for run in mode_runs(config)),
        *(("imported_packings", run, _check_modes) for run in imported_mode_runs(config)),
        *(("modes", run, pictures) for run in picture_runs(config)),
        *(("waves", run, _check_wave) for run in wave_runs(config)),
        *(("imported_packings", run, _check_wave) for run in imported_wave_runs(config)),
        *(("spectra", run, _check_spectrum) for run in spectrum_runs(config)),
        *(("imported_packings", run, _check_spectrum) for run in imported_spectrum_runs(config)),
    ]


def _check_packing(config: dict, run: dict) -> None:
    """The request of a run's generated packing (an imported file's own: jns import checks it
    against its declarations)."""
    from jns.requests import PackingRequest

    if "label" not in run:
        PackingRequest.from_run(run)


def _check_modes(config: dict, run: dict, pictures: bool = False) -> None:
    """A modes run's request (``pictures``: a mode picture's), its solve within the memory of
    any plausible node."""
    from jns.modes.contour import MEMORY_FRACTION
    from jns.requests import ModesRequest
    from jns.waves.limits import MAX_NODE_MEMORY

    request = ModesRequest.from_run(config, run, pictures)
    request.check_size(run["N"], run.get("dim", 2), MEMORY_FRACTION * MAX_NODE_MEMORY, planned=True)


def _check_wave(config: dict, run: dict) -> None:
    """A wave run's packing and request: its drive below every packing's highest frequency at a
    stable time step (its packing does not exist yet), its channel within the memory of any
    plausible node."""
    from jns.plan import tile_box
    from jns.requests import WaveRequest
    from jns.waves.limits import MAX_NODE_MEMORY

    _check_packing(config, run)
    request = WaveRequest.from_run(config, run)
    request.check_drives()
    aspect, length = run.get("aspect", 1), tile_box(run["N"], run["P_hat"], run.get("dim", 2))[0]
    request.check_size(run["N"] * aspect, aspect * length, MAX_NODE_MEMORY)


def _check_spectrum(config: dict, run: dict) -> None:
    """A spectrum run's packing and request, within the memory of any plausible node."""
    from jns.plan import tile_box
    from jns.requests import SpectrumRequest
    from jns.waves.limits import MAX_NODE_MEMORY

    _check_packing(config, run)
    # the packing's side is within 1% of the guess: a k_max this close to 2 pi / L may miss
    box = tuple(0.98 * side for side in tile_box(run["N"], run["P_hat"], run.get("dim", 2)))
    SpectrumRequest.from_run(config, run).check_size(run["N"], box, MAX_NODE_MEMORY)
