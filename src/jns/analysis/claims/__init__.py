"""The claims table: each claim (:mod:`jns.paper_claims`) measured by jns and judged (pure).

By job: :mod:`~jns.analysis.claims.routes`, the ways of measuring the wave claims (the headline
and the others); :mod:`~jns.analysis.claims.measure`, what each claim measures from the cubes and
tables; :mod:`~jns.analysis.claims.verdicts`, the rules judging a measured value against its
claim; :mod:`~jns.analysis.claims.report`, the long table and the Markdown tables.
"""

from jns.analysis.claims.report import (
    LONG_COLUMNS,
    cell,
    claims_long,
    claims_markdown,
    claims_table,
    glance_table,
    headline,
    summary_line,
)
from jns.analysis.claims.routes import Route, routes
from jns.analysis.claims.verdicts import VERDICTS, verdict

__all__ = [
    "LONG_COLUMNS",
    "VERDICTS",
    "Route",
    "cell",
    "claims_long",
    "claims_markdown",
    "claims_table",
    "glance_table",
    "headline",
    "routes",
    "summary_line",
    "verdict",
]
