# Two entry points, each creating .venv/ at the repository root when it is missing:
#   make reproduce   run the study on config/config.yaml (snakemake --cores 2 ...)
#   make test        run the test suite
VENV   := .venv
BIN    := $(VENV)/bin
STAMP  := $(VENV)/.jns-installed
CORES  ?= 2

.PHONY: reproduce test bench lint clean-results

$(STAMP): requirements.lock pyproject.toml
	test -x $(BIN)/python || python3 -m venv $(VENV)
	$(BIN)/python -m pip install --quiet --upgrade pip
	$(BIN)/python -m pip install --quiet -r requirements.lock
	$(BIN)/python -m pip install --quiet --no-deps -e ".[test]"
	touch $(STAMP)

# The greedy scheduler: Snakemake's default ILP one solves a linear program at each scheduling
# round, which on 2 cores costs more CPU than it saves. The job rate limit checked every 10 s:
# with Snakemake's default (100/1s) every finished job starts one more chain of once-a-second
# rechecks, each stat-ing the inputs of every ready job (the cubes' thousands): by the end of the
# default study, hundreds of rounds a second (py-spy on Snakemake's own process shows them).
reproduce: $(STAMP)
	$(BIN)/snakemake --cores $(CORES) --scheduler greedy --max-jobs-per-timespan 1000/10s

test: $(STAMP) lint
	$(BIN)/pytest

bench: $(STAMP)
	$(BIN)/python bench/bench_packings.py
	$(BIN)/python bench/bench_modes.py
	$(BIN)/python bench/bench_waves.py
	$(BIN)/python bench/bench_tail.py
	$(BIN)/python bench/bench_wave_sweep.py
	$(BIN)/python bench/bench_frequency_grid.py

# formatting and lint of the code and the rules (make test runs it first)
lint: $(STAMP)
	$(BIN)/ruff check --quiet .
	$(BIN)/ruff format --check --quiet .
	$(BIN)/snakefmt --check Snakefile workflow

clean-results:
	rm -rf results logs benchmarks
