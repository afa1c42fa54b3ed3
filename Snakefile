# jns: the study as a Snakemake workflow. Run `make reproduce` (or `snakemake --cores 2`).
import sys

from snakemake.utils import min_version, update_config

from jns.config import load_config, validate_config
from jns.errors import JnsError

min_version("9.0")


report: "workflow/report/workflow.rst"


# The config: config/config.yaml, unless --configfile names one; then that file alone (with
# any --config values), nothing of the default merged in. Validated like `jns plan` does it
# (jns.config): a bad config is one line, `jns config error: <key>: <problem>`, exit status 2.
try:
    if not workflow.overwrite_configfiles:
        default = load_config("config/config.yaml")
        update_config(default, workflow.config_settings.overwrite_config)
        config.update(default)
    # a --configfile again, for what Snakemake's reader lets through: aliases, keys twice, size
    for path in workflow.overwrite_configfiles:
        load_config(path)
    config.update(validate_config(config))
except JnsError as err:
    print(f"jns config error: {err}", file=sys.stderr)
    sys.exit(2)


include: "workflow/rules/common.smk"
include: "workflow/rules/packings.smk"
include: "workflow/rules/modes.smk"
include: "workflow/rules/waves.smk"
include: "workflow/rules/spectra.smk"
include: "workflow/rules/cubes.smk"
include: "workflow/rules/imported.smk"
include: "workflow/rules/figures.smk"


wildcard_constraints:
    N=r"\d+",
    tile=r"N\d+(_A\d+)?",
    P_hat=r"[0-9.e+-]+",
    seed=r"\d+",
    polarization="compression|shear|2",
    dashpots="full|normal",
    ratio=r"[0-9.e+-]+",
    label=IMPORTED_LABELS,
    name=r"[^/]+",


rule all:
    default_target: True
    input:
        rules.packing_summary.output,
        rules.modes_cube.output,
        rules.waves_cube.output,
        SPECTRA_CUBE,
        rules.figures.input,
        rules.imported.input,
