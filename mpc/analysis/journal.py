"""A sweep's folder: what was asked (``spec.json``), each task's result as it finishes
(``trials.jsonl``, one JSON line each, flushed to disk), and the final tables.

A sweep that is stopped or crashes keeps every finished task; ``--resume DIR`` runs only
the rest, after checking that DIR was a sweep of the same settings.
"""

from __future__ import annotations

import json
import os
import shutil
from pathlib import Path
from typing import Any

from mpc.errors import OutputError
from mpc.run.outdir import atomic_write_text, check_target, marker_kind, write_marker

SWEEP_KIND = "sweep"
SPEC_FILE = "spec.json"
TRIALS_FILE = "trials.jsonl"
# A task's key in the journal: (kind, direction_deg, phase, timing).
TaskKey = tuple[str, float, float, str]


def _diff(a: Any, b: Any, path: str = "") -> list[str]:
    """Dotted paths where two JSON values differ."""
    if isinstance(a, dict) and isinstance(b, dict):
        out = []
        for k in sorted(set(a) | set(b)):
            out += _diff(a.get(k), b.get(k), f"{path}.{k}" if path else str(k))
        return out
    return [] if a == b else [path or "(all)"]


class SweepJournal:
    """The folder of one sweep, open for recording results.

    Args:
        folder: the sweep's directory.
        spec: what the sweep computes (JSON-able); recorded, or compared on resume.
        resume: continue the sweep already in ``folder``.
        force: replace an earlier ``mpc`` folder at ``folder`` (without ``resume``).
    """

    def __init__(
        self, folder: Path, spec: dict[str, Any], resume: bool = False, force: bool = False
    ) -> None:
        self.folder = Path(folder)
        self.spec = json.loads(json.dumps(spec))  # as it will read back
        if resume:
            self._open_existing()
        else:
            self._create(force)
        self._file = (self.folder / TRIALS_FILE).open("a")
        if self._file.tell() > 0 and not (self.folder / TRIALS_FILE).read_text().endswith("\n"):
            self._file.write("\n")  # end a line a crash cut short, so the next one is whole

    def _open_existing(self) -> None:
        folder = self.folder
        if marker_kind(folder) != SWEEP_KIND or not (folder / SPEC_FILE).is_file():
            raise OutputError(f"{folder} is not a sweep folder written by mpc", source="--resume")
        stored = json.loads((folder / SPEC_FILE).read_text())
        differs = _diff(stored, self.spec)
        if differs:
            shown = ", ".join(differs[:6]) + (", ..." if len(differs) > 6 else "")
            raise OutputError(
                f"{folder} holds a sweep of other settings (they differ in: {shown}); resume "
                "it with the command that started it, or start a new sweep",
                source="--resume",
            )

    def _create(self, force: bool) -> None:
        folder = self.folder
        if marker_kind(folder) == SWEEP_KIND and not force:
            raise OutputError(
                f"{folder} holds an earlier sweep; add --resume {folder} to continue it or "
                "--force to start over",
                source="--out",
            )
        check_target(folder, "--out", force)
        if folder.exists():
            shutil.rmtree(folder)  # an earlier mpc folder (force), or an empty one
        folder.mkdir(parents=True)
        write_marker(folder, SWEEP_KIND)
        atomic_write_text(folder / SPEC_FILE, json.dumps(self.spec, indent=2) + "\n")

    def done(self) -> dict[TaskKey, float]:
        """Results recorded so far (a line cut short by a crash is ignored)."""
        out: dict[TaskKey, float] = {}
        for line in (self.folder / TRIALS_FILE).read_text().splitlines():
            try:
                rec = json.loads(line)
                key = (rec["kind"], rec["direction_deg"], rec["phase"], rec["timing"])
                out[key] = float(rec["value"])
            except (ValueError, KeyError, TypeError):
                continue
        return out

    def record(self, key: TaskKey, value: float) -> None:
        kind, direction, phase, timing = key
        line = {
            "kind": kind,
            "direction_deg": direction,
            "phase": phase,
            "timing": timing,
            "value": value,
        }
        self._file.write(json.dumps(line) + "\n")
        self._file.flush()
        os.fsync(self._file.fileno())

    def close(self) -> None:
        self._file.close()
