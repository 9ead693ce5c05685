"""TMP interface: injected failures (``faults:``): a grasp that closes on nothing, a carried object that slips.

The paper claims robustness to grasp and actuation failures; the simulated grasp never fails on its
own (it is a fixed constraint once both fingers touch), so failures are injected here, at the
moments a real one would strike.  Draws come from a generator of their own, seeded by the
scenario, and happen in execution order, so a run with the same seed meets the same faults.
"""

from __future__ import annotations

import random

from tmp_idan_cli.schema.scenario import Faults

FAULT_KINDS = ("grasp_miss", "slip")


class FaultInjector:
    def __init__(self, spec: Faults, seed: int):
        """``seed``: the scene's ``fault_seed`` (``faults.seed``, else the scenario's)."""
        self.spec = spec
        # One generator per kind (string seeds hash deterministically): adding slips to a run
        # leaves its grasp misses' draws as they were.
        self._rngs = {kind: random.Random(f"{seed}:{kind}") for kind in FAULT_KINDS}

    def strikes(self, kind: str) -> bool:
        """Whether a fault of ``kind`` strikes now (nothing is drawn when its probability is zero)."""
        p = getattr(self.spec, kind)
        return p > 0 and self._rngs[kind].random() < p
