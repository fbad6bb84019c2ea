"""Print the Markdown table of the peer libraries against symgeom's exact oracle (README, "Peer libraries against
the oracle"): for every operation of splipy, geomdl and OCCT that is installed, the object kinds, the number of
samples, the maximum relative error against the oracle's scale, and the defect (the strict expected-failure test
of tests/peers/test_defects.py that reproduces it). The comparisons are those of the peers suite
(tests/peers/compare.py), on its fixed seeded set of exact objects (seed 0).

    .venv/bin/python tools/peers_table.py
"""

from __future__ import annotations

import sys
import warnings
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
if str(ROOT) not in sys.path:
    sys.path.insert(0, str(ROOT))

from tests.peers import compare  # noqa: E402


def main(argv: list[str] | None = None) -> int:
    args = sys.argv[1:] if argv is None else argv
    if args:
        print(f"peers_table: error: takes no arguments (got {' '.join(args)!r})", file=sys.stderr)
        return 2
    with warnings.catch_warnings():
        warnings.simplefilter("ignore")  # splipy's own numpy warnings (division by zero in its defects)
        print(compare.table(0))
    missing = [p for p in compare.PEERS if not compare.available(p)]
    if missing:
        print(f"\n(not installed, so not in the table: {', '.join(missing)})")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
