"""The verdict rules: a measured value judged against a claim's rule (:mod:`jns.paper_claims`; pure).

One rule per kind of claim, tolerances absolute and given with the claim (sigma: the standard
error, seeds as replicates where there are several):

* a value: *reproduced* within its first tolerance, *partly* within its second, else *not
  reproduced*; when 2 sigma exceeds the first tolerance the measurement is too uncertain to
  tell: *inconclusive* if the 2-sigma band reaches within the first tolerance of the paper's
  value, else *partly* or *not reproduced* by how far the band stays off;
* a bound (measured < high, "<~" adding its allowance) or a lower bound: *reproduced* if it
  holds by 2 sigma, *not reproduced* if it fails by 2 sigma, else *inconclusive*;
* an interval: *reproduced* if it holds by 2 sigma, *inconclusive* if 2 sigma exceeds half the
  interval and the value is within them of it, *partly* if it holds within them, else *not
  reproduced*;
* a change or spread claimed small: *reproduced* under a threshold given with the claim,
  *partly* under a second one;
* a ratio claimed about v (v = 1: a crossover at omega_c): *reproduced* within a factor 2 of v,
  *partly* within 4;
* a measurement that could not be made (too few runs or modes): *not measured*; a reported
  inconsistency of the paper: *reported* (no verdict).
"""

from __future__ import annotations

import numpy as np

VERDICTS = ("reproduced", "partly", "not reproduced", "inconclusive", "not measured")
REPORTED = "reported"


def value_verdict(measured: float, stderr: float, paper: float, within: float, partly: float) -> str:
    """For a claim measured = ``paper``: reproduced ``within``, partly within ``partly``."""
    if not np.isfinite(measured):
        return "not measured"
    off = abs(measured - paper)
    if np.isfinite(stderr) and 2 * stderr > within:  # too uncertain to tell ``within``
        if off - 2 * stderr <= within:
            return "inconclusive"
        return "partly" if off - 2 * stderr <= partly else "not reproduced"
    return "reproduced" if off <= within else "partly" if off <= partly else "not reproduced"


def bound_verdict(measured: float, stderr: float, high: float, about: float = 0.0) -> str:
    """For a claim measured < ``high`` ("<~": ``about`` more is allowed)."""
    if not np.isfinite(measured):
        return "not measured"
    margin, limit = (2 * stderr if np.isfinite(stderr) else 0.0), high + about
    if measured + margin < limit:
        return "reproduced"
    return "not reproduced" if measured - margin >= limit else "inconclusive"


def exceeds_verdict(measured: float, stderr: float, low: float) -> str:
    """For a claim measured > ``low``."""
    if not np.isfinite(measured):
        return "not measured"
    margin = 2 * stderr if np.isfinite(stderr) else 0.0
    if measured - margin > low:
        return "reproduced"
    return "not reproduced" if measured + margin <= low else "inconclusive"


def smallness_verdict(measured: float, reproduced_below: float, partly_below: float) -> str:
    """For a claim that a change or spread is small: under ``reproduced_below`` reproduces it."""
    if not np.isfinite(measured):
        return "not measured"
    return (
        "reproduced"
        if measured < reproduced_below
        else "partly"
        if measured < partly_below
        else "not reproduced"
    )


def interval_verdict(measured: float, stderr: float, low: float, high: float) -> str:
    """For a claim low < measured < high."""
    if not np.isfinite(measured):
        return "not measured"
    margin = 2 * stderr if np.isfinite(stderr) else 0.0
    if low < measured - margin and measured + margin < high:
        return "reproduced"
    if margin > (high - low) / 2 and low - margin < measured < high + margin:
        return "inconclusive"  # the 2-sigma band is wider than the interval
    return "partly" if low < measured < high else "not reproduced"


def factor_verdict(ratio: float, about: float = 1.0) -> str:
    """For a ratio claimed about ``about``: within a factor 2 of it reproduces it, within 4 partly."""
    if not np.isfinite(ratio):
        return "not measured"
    off = ratio / about
    return "reproduced" if 0.5 <= off <= 2 else "partly" if 0.25 <= off <= 4 else "not reproduced"


def contrast_verdict(below: float, above: float, below_limit: float, above_limit: float) -> str:
    """For a claim that a quantity is on one side of ``below_limit`` below omega_c and on the
    other side of ``above_limit`` above it (rising if below_limit < above_limit, else falling):
    both limits met reproduce it, a change in the claimed direction partly."""
    if not (np.isfinite(below) and np.isfinite(above)):
        return "not measured"
    rising = below_limit < above_limit
    held = (
        (below < below_limit and above > above_limit)
        if rising
        else (below > below_limit and above < above_limit)
    )
    if held:
        return "reproduced"
    return "partly" if (above > below if rising else above < below) else "not reproduced"


def verdict(rule: tuple, measured: float, stderr: float, extra: float = np.nan) -> str:
    """The verdict of ``rule`` (:mod:`jns.paper_claims`) on a measurement; for the ``contrast``
    rule ``measured`` is the value above omega_c and ``extra`` the value below."""
    kind = rule[0]
    if kind == "value":
        return value_verdict(measured, stderr, *rule[1:])
    if kind == "interval":
        return interval_verdict(measured, stderr, rule[1], rule[2])
    if kind == "bound":
        return bound_verdict(measured, stderr, *rule[1:])
    if kind == "exceeds":
        return exceeds_verdict(measured, stderr, rule[1])
    if kind == "small":
        return smallness_verdict(measured, rule[1], rule[2])
    if kind == "factor":
        return factor_verdict(measured, rule[1])
    if kind == "reported":
        return REPORTED if np.isfinite(measured) else "not measured"
    if kind == "contrast":
        return contrast_verdict(extra, measured, rule[1], rule[2])
    raise ValueError(f"unknown verdict rule {rule!r}")
