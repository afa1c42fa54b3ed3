# Snakemake's workflow profile: read by every `snakemake` run from the repository root (a
# cluster profile given with --profile included: this one overrides it).
#
# The greedy scheduler: Snakemake's default ILP one solves a linear program at each of the
# study's scheduling rounds, which on 2 cores costs more CPU than it saves.
scheduler: greedy
# Snakemake's job rate limit (default 100/1s) re-checks the queue once per timespan, and every
# finished job starts one more such chain of checks: by the end of the default study's 144
# jobs, about 100 scheduling rounds a second, each one stat-ing the inputs of every ready job
# (the cubes' thousands), took about a quarter of both cores. The same average rate checked
# every 10 s costs a tenth of that; a longer timespan would also hold Snakemake's exit back
# (its last check runs out first).
max-jobs-per-timespan: "1000/10s"
