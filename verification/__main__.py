"""``python -m verification``: see :mod:`verification.cli`."""

from .cli import main

__all__: list[str] = []

raise SystemExit(main())
