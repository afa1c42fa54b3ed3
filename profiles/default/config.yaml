# The workflow's own profile, which Snakemake applies to every run of this Snakefile (override
# with --workflow-profile none). The greedy scheduler: the default ILP scheduler solves a
# linear program at each of the study's ~300 scheduling rounds, which on 2 cores costs more
# CPU than it saves (measured on the tiny study: 26 s of Snakemake's own CPU for 44 jobs with
# ILP, 18 s greedy). Greedy still runs jobs by their priority.
scheduler: greedy
