"""Workflow configs: read and validated the same way by the Snakefile and ``jns plan``.

A config is valid when it matches the package's schema (``config_schema.yaml``; integers must
be integers, not 40.0), every number is finite, and every run it makes passes the same checks
as the command that runs it (``jns packing``, ``jns modes``, ``jns wave``), so a config that
validates never fails a job on its parameters. Numbers in exponent form without a dot (1e-1),
which YAML 1.1 reads as strings, are read as numbers.
"""

from __future__ import annotations

import math
import re
from functools import cache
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
    _check_imported(config)
    _check_runs(config)
    return config


def _check_imported(config: dict) -> None:
    """The imported files: labels, their rule names and (N, P_hat, seed) unique (each names its
    files, its jobs and its cells of the cubes), and the sections of their stages present."""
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
    if "spectra" in c["stages"] and not config.get("spectra"):
        raise JnsError(
            "imported_packings.stages: spectra needs the spectra section (its gamma_hat, k_max, ...)"
        )


def _lookup(config, path):
    for key in path:
        config = config[key]
    return config


def _check_runs(config: dict) -> None:
    """Every run of the config through its command's checks (its packing's too); the first
    refusal, naming the run. Wave channels must fit in the memory of any plausible node."""
    from jns.modes.contour import MEMORY_FRACTION
    from jns.modes.solve import check_modes_size, validate_mode_request
    from jns.modes.spectrum import BROADENING, FREQUENCIES, check_spectrum_size, validate_spectrum_request
    from jns.packings.generator import validate_request
    from jns.plan import (
        imported_mode_runs,
        imported_spectrum_runs,
        imported_wave_runs,
        long_packing_runs,
        mode_runs,
        packing_runs,
        picture_runs,
        spectrum_runs,
        tile_side,
        wave_omega_hat,
        wave_runs,
    )
    from jns.waves.limits import (
        MAX_NODE_MEMORY,
        channel_particles,
        check_channel_particles,
        check_drive,
        planned_limits,
        validate_wave_request,
    )

    def packing(run):
        if "label" in run:  # an imported file: jns import checks it against its declarations
            return
        aspect = run.get("aspect", 1)
        validate_request(run["N"] * aspect, run["P_hat"], float(aspect), run["seed"])

    c, m = config["waves"], config["modes"]
    checks = [("packings", run, packing) for run in packing_runs(config)]
    checks += [("long_channels", run, packing) for run in long_packing_runs(config)]
    checks += [("modes", run, packing) for run in mode_runs(config)]

    def modes(run, method="auto", vectors=False):
        validate_mode_request(run["gamma_hat"], m["omega_max"], method, m["springs"])
        memory = MEMORY_FRACTION * MAX_NODE_MEMORY
        check_modes_size(run["N"], method, m["omega_max"], vectors, memory, planned=True)

    checks += [("modes", run, modes) for run in mode_runs(config)]
    checks += [("imported_packings", run, modes) for run in imported_mode_runs(config)]
    checks += [("modes", run, lambda run: modes(run, "dense", True)) for run in picture_runs(config)]

    def wave(run):
        packing(run)
        omega_hat = wave_omega_hat(run["P_hat"], run["ratio"])
        validate_wave_request(
            run["polarization"],
            run["gamma_hat"],
            omega_hat,
            c["tiles"],
            c["springs"],
            c["dt"],
            run["solver"],
            c["unwrap"],
        )
        # the job's stability check, on the limits of every packing (this one does not exist yet)
        dt = c["dt"] if run["solver"] == "lammps" else None
        check_drive(run["gamma_hat"], omega_hat, dt, planned_limits(run["gamma_hat"]), planned=True)
        aspect = run.get("aspect", 1)
        tile = (run["N"] * aspect, aspect * tile_side(run["N"], run["P_hat"]))
        check_channel_particles(channel_particles(*tile, omega_hat, c["tiles"]), MAX_NODE_MEMORY)

    checks += [("waves", run, wave) for run in wave_runs(config)]
    checks += [("imported_packings", run, wave) for run in imported_wave_runs(config)]
    spectra = config.get("spectra") or {}

    def spectrum(run):
        packing(run)
        k_max = spectra["k_max"]
        validate_spectrum_request(
            run["gamma_hat"],
            run["polarization"],
            k_max,
            None,
            m["springs"],
            run["dashpots"],
            spectra.get("broadening", BROADENING),
        )
        # the packing's side is within 1% of the guess: a k_max this close to 2 pi / L may miss
        side = 0.98 * tile_side(run["N"], run["P_hat"])
        check_spectrum_size(run["N"], (side, side), k_max, FREQUENCIES, MAX_NODE_MEMORY)

    checks += [("spectra", run, spectrum) for run in spectrum_runs(config)]
    checks += [("imported_packings", run, spectrum) for run in imported_spectrum_runs(config)]
    for section, run, check in checks:
        try:
            check(run)
        except JnsError as err:
            name = ", ".join(f"{key} {value}" for key, value in run.items())
            raise JnsError(f"{section} (run {name}): {err}") from None
