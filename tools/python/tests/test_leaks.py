"""Repeated calls do not grow the process: the resident set after many calls stays within a
few MiB of the one after a warm-up (a leak of one result per call would be megabytes)."""
import json

import spinfin


def rss_kib():
    with open("/proc/self/status") as f:
        for line in f:
            if line.startswith("VmRSS:"):
                return int(line.split()[1])
    raise AssertionError("no VmRSS")


def test_repeated_calls_keep_a_stable_resident_set(tmp_path):
    def round_of_calls():
        for _ in range(1000):
            spinfin.shock(mach=3.0, deflection=10.0)
        for _ in range(10):
            spinfin.crossflow(mach=8.0, half_angle=10.0, bluntness=0.1, alpha=5.0, step=1)  # 181 roll nodes
        for bad in range(50):
            try:
                spinfin.cone(mach=0.5 + bad * 1e-3, half_angle=10.0)
            except ValueError:
                pass
        spinfin.study({"name": "leak", "kind": "sleep", "parameters": [{"path": "x", "range": {"from": 0, "to": 999, "step": 1}}]},
                      threads=2, quiet=True)

    for _ in range(3):
        round_of_calls()  # warm-up: allocator pools, TBB's threads, pandas' caches
    before = rss_kib()
    for _ in range(10):
        round_of_calls()
    grown = rss_kib() - before
    print(f"resident set: {before} KiB after the warm-up, grown by {grown} KiB over 10 rounds")
    # 10 rounds are 10,000 shocks, 100 cross-flows and 10 studies of 1000 rows: keeping one
    # shock's result (~300 B) or one study's rows (~20 kB) per call would be 3 MiB or more.
    assert grown < 2 * 1024, f"resident set grew by {grown} KiB over 10 rounds"
