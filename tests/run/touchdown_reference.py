"""The stored touchdowns that refactors of the controller must reproduce.

    python -m tests.run.touchdown_reference   # rewrite tests/run/reference/*.json

Run it only when a change is meant to change behaviour, and say so in the commit.
"""

from __future__ import annotations

import json
from pathlib import Path

from mpc.config.loader import load_scenario
from mpc.config.schema import Scenario
from mpc.run.runner import RunResult, run_scenario

REFERENCE_DIR = Path(__file__).with_name("reference")
# (scenario, simulator): the biped's walk on both simulators and a push on the LIPM.
REFERENCE_RUNS = (("walk", "lipm"), ("walk", "mujoco"), ("push_inward", "lipm"))
# What of each touchdown is compared.
FIELDS = ("t", "foot", "swing_duration_s", "commanded_xy", "actual_xy", "threshold_xy", "cp_xy")


def reference_path(scenario: str, sim: str) -> Path:
    return REFERENCE_DIR / f"{scenario}-{sim}.json"


def reference_run(scenario: str, sim: str) -> tuple[Scenario, RunResult]:
    """The scenario and its run (the deadline off: a loaded machine must not change it)."""
    sc = load_scenario(scenario, [f"simulator.backend={sim}", "controller.mpc.budget_us=0"])
    return sc, run_scenario(sc)


def touchdowns(result: RunResult) -> list[dict]:
    """The run's touchdowns, the compared fields only."""
    return [{k: getattr(td, k) for k in FIELDS} for td in result.touchdowns]


def main() -> None:
    REFERENCE_DIR.mkdir(exist_ok=True)
    for scenario, sim in REFERENCE_RUNS:
        path = reference_path(scenario, sim)
        _, result = reference_run(scenario, sim)
        path.write_text(json.dumps(touchdowns(result), indent=1) + "\n")
        print(f"wrote {path}")


if __name__ == "__main__":
    main()
