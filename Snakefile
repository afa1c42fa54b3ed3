# jns: the study as a Snakemake workflow. Run `make reproduce` (or `snakemake --cores 2`).
import sys

from snakemake.exceptions import WorkflowError
from snakemake.utils import min_version, validate

min_version("9.0")


configfile: "config/config.yaml"


report: "workflow/report/workflow.rst"


try:
    validate(config, "config/schema.yaml")
except WorkflowError as err:
    # one line naming the offending key, exit status 2; the jsonschema error is the context
    detail = err.__context__
    where = ".".join(map(str, getattr(detail, "absolute_path", []))) or "config"
    print(f"jns config error: {where}: {getattr(detail, 'message', err)}", file=sys.stderr)
    sys.exit(2)


include: "workflow/rules/common.smk"
include: "workflow/rules/packings.smk"
include: "workflow/rules/modes.smk"
include: "workflow/rules/waves.smk"
include: "workflow/rules/spectra.smk"
include: "workflow/rules/cubes.smk"
include: "workflow/rules/figures.smk"

wildcard_constraints:
    N=r"\d+",
    tile=r"N\d+(_A\d+)?",
    P_hat=r"[0-9.e+-]+",
    seed=r"\d+",
    polarization="compression|shear",
    dashpots="full|normal",
    ratio=r"[0-9.e+-]+",


rule all:
    input:
        rules.packing_summary.output,
        rules.modes_cube.output,
        rules.waves_cube.output,
        SPECTRA_CUBE,
        rules.figures.input,
    default_target: True
