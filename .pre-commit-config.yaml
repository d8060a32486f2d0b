# pre-commit hooks (https://pre-commit.com): `pip install pre-commit && pre-commit install`.
# Every hook is local (language: system or pygrep), so nothing is downloaded: they run the
# ruff and mypy of the environment you develop in (`make dev`, then activate .venv), the
# same versions `make check` and CI use.
repos:
  - repo: local
    hooks:
      - id: ruff
        name: ruff check
        entry: ruff check --force-exclude --fix
        language: system
        types_or: [python, pyi]
      - id: ruff-format
        name: ruff format
        entry: ruff format --force-exclude
        language: system
        types_or: [python, pyi]
      - id: mypy
        name: mypy (the package, as configured in pyproject.toml)
        entry: mypy
        language: system
        types: [python]
        files: ^stl_preflight/
        pass_filenames: false
      - id: debug-statements
        name: no breakpoint() or pdb left in
        entry: '^\s*(breakpoint\(\)|import i?pdb\b|from i?pdb import|import pudb\b)'
        language: pygrep
        types: [python]
      - id: check-added-large-files
        name: no file over 500 kB (data and pictures stay small; bench/results are JSON)
        entry: bash -c 'rc=0; for f in "$@"; do s=$(wc -c < "$f"); if [ "$s" -gt 512000 ]; then echo "$f is $s bytes (limit 512000)"; rc=1; fi; done; exit $rc' --
        language: system
        stages: [pre-commit]
