# The software every rule uses: the cutterdyn package and its dependencies
# (pinned by compatible ranges in pyproject.toml).
channels:
  - conda-forge
dependencies:
  - python=3.11
  - pip
  - pip:
      - -e ../..
