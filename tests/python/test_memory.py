"""Repeated runs do not grow the process: each run's state and results are freed."""

import intgrl
from conftest import FAMILY


def resident_kib():
    with open("/proc/self/statm") as f:
        pages = int(f.read().split()[1])
    return pages * 4


def test_repeated_runs_do_not_grow():
    m = intgrl.loads("family.csmp", FAMILY)
    for _ in range(300):  # warm up: allocator pools, numpy's caches
        m.run().to_pandas()
    before = resident_kib()
    for _ in range(3000):
        m.run().to_pandas()
    grown = resident_kib() - before
    # 3000 runs of ~1 KiB of results each: a leak of one run's results
    # would show as megabytes.
    assert grown < 1024, f"grew {grown} KiB"
