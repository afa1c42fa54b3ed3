# Software of every rule, for `--sw-deployment-method conda`. The default route (`make reproduce`)
# uses the project's .venv instead, installed from the same pinned requirements.lock.
channels:
  - conda-forge
dependencies:
  - python=3.11
  - pip
  - pip:
      - -r ../../requirements.lock
      - -e ../..
