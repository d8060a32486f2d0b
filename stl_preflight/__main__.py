"""``python -m stl_preflight`` is the ``stl-preflight`` console script."""

from stl_preflight.cli import main

if __name__ == "__main__":
    raise SystemExit(main())
