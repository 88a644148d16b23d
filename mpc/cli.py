"""The ``mpc`` command line: run, sweep, show, plot, list and view scenarios.

Invalid input (a bad scenario file, field, flag or output path) prints one message
naming its source (the file, the ``--set`` or the flag), the field and what is allowed,
and exits with status 2 before any work; nothing of the user's is replaced or deleted
(:mod:`mpc.run.outdir`). Ctrl-C (or SIGTERM) exits with status 130 and leaves no partial
output; an interrupted sweep keeps its finished trials for ``--resume``.
"""

from __future__ import annotations

import argparse
import math
import os
import signal
import sys
from pathlib import Path

from mpc.analysis.engines import ENGINES, check_engine
from mpc.analysis.push_limit import (
    DEFAULT_PHASES,
    DEFAULT_PUSH_DURATION_S,
    DV_MAX_MPS,
    DV_RESOLUTION_MPS,
    SCAN_STEP_LIPM_MPS,
    SCAN_STEP_MULTIBODY_MPS,
)
from mpc.config.loader import (
    DEFAULT_SCENARIO,
    list_scenarios,
    load_scenario,
    scenario_description,
    scenario_to_yaml,
)
from mpc.config.schema import SIM_BACKENDS, TIMING_MODES, Scenario
from mpc.errors import ConfigError, MpcError

EXIT_OK = 0
EXIT_USAGE = 2
EXIT_INTERRUPTED = 130
VIDEO_FILE = "video.mp4"
LATEST_SWEEP_LINK = "latest-sweep"
# Sweep arguments' plausible ranges.
MAX_DIRECTIONS = 72
MAX_SWEEP_STEP = 200
# Range of --push-duration [s].
MIN_PUSH_DURATION_S = 0.001
MAX_PUSH_DURATION_S = 2.0


def _int_in(lo: int, hi: int):
    def convert(text: str) -> int:
        try:
            value = int(text)
        except ValueError:
            raise argparse.ArgumentTypeError(f"must be a whole number, got {text!r}") from None
        if not lo <= value <= hi:
            raise argparse.ArgumentTypeError(f"must be in [{lo}, {hi}], got {value}")
        return value

    convert.__name__ = "whole number"
    return convert


def _float_in(lo: float, hi: float, unit: str = ""):
    def convert(text: str) -> float:
        try:
            value = float(text)
        except ValueError:
            raise argparse.ArgumentTypeError(f"must be a number, got {text!r}") from None
        if not (math.isfinite(value) and lo <= value <= hi):
            raise argparse.ArgumentTypeError(f"must be in [{lo:g}, {hi:g}]{unit}, got {text}")
        return value

    convert.__name__ = "number"
    return convert


def _add_scenario_args(p: argparse.ArgumentParser) -> None:
    p.add_argument(
        "--set",
        dest="overrides",
        action="append",
        default=[],
        metavar="FIELD=VALUE",
        help="override a scenario field, e.g. --set gait.speed_mps=0.3 (repeatable)",
    )


def _parser() -> argparse.ArgumentParser:
    parser = argparse.ArgumentParser(
        prog="mpc", description="Mechanically-timed footsteps: capture-point-triggered walking."
    )
    sub = parser.add_subparsers(dest="command", required=True, metavar="COMMAND")

    run = sub.add_parser("run", help="run a scenario and write a run directory")
    run.add_argument(
        "scenario",
        nargs="?",
        default=DEFAULT_SCENARIO,
        help=f"shipped scenario name or path to a .yaml file (default: {DEFAULT_SCENARIO})",
    )
    run.add_argument("--sim", choices=SIM_BACKENDS, help="simulator backend")
    run.add_argument("--timing", choices=TIMING_MODES, help="touchdown timing rule")
    run.add_argument(
        "--out",
        type=Path,
        help="run directory: new or empty (default: runs/NAME-TIMING-SIM-TIME, runs/latest)",
    )
    run.add_argument(
        "--force", action="store_true", help="replace an earlier mpc run directory at --out"
    )
    run.add_argument("--seed", type=_int_in(0, 2**32 - 1), help="seed for measurement noise")
    run.add_argument("--no-plots", action="store_true", help="skip the PNG plots")
    run.add_argument(
        "--video",
        action="store_true",
        help="write video.mp4 with the plan drawn in the scene (MuJoCo; offscreen, MUJOCO_GL=egl)",
    )
    _add_scenario_args(run)

    view = sub.add_parser("view", help="watch a scenario in the interactive MuJoCo viewer")
    view.add_argument("scenario", nargs="?", default=DEFAULT_SCENARIO)
    view.add_argument("--timing", choices=TIMING_MODES, help="touchdown timing rule")
    _add_scenario_args(view)

    show = sub.add_parser("show", help="print a scenario with every default filled in")
    show.add_argument("scenario", nargs="?", default=DEFAULT_SCENARIO)
    show.add_argument("--sim", choices=SIM_BACKENDS, help="simulator backend")
    _add_scenario_args(show)

    sweep = sub.add_parser(
        "sweep", help="largest survivable push per direction and phase, against the ceiling"
    )
    sweep.add_argument("scenario", nargs="?", default=DEFAULT_SCENARIO)
    aim = sweep.add_mutually_exclusive_group()
    aim.add_argument(
        "--directions",
        type=_int_in(1, MAX_DIRECTIONS),
        default=8,
        help="push directions evenly around the circle (default 8)",
    )
    aim.add_argument(
        "--angles",
        type=_float_in(-360.0, 360.0, " deg"),
        nargs="+",
        metavar="DEG",
        help="push directions [deg] (walking frame, 0 forward, 90 left) instead of --directions",
    )
    sweep.add_argument("--out", type=Path, help="sweep folder (default: runs/sweep-NAME-TIME)")
    sweep.add_argument(
        "--force", action="store_true", help="replace an earlier mpc folder at --out"
    )
    sweep.add_argument(
        "--resume",
        type=Path,
        metavar="DIR",
        help="continue the sweep in DIR (stopped or crashed) with the same command",
    )
    sweep.add_argument(
        "--timing", choices=(*TIMING_MODES, "both"), default="both", help="timing rules to sweep"
    )
    sweep.add_argument("--sim", choices=SIM_BACKENDS, help="simulator backend")
    sweep.add_argument(
        "--jobs", type=_int_in(1, 1024), help="parallel workers (default: all cores)"
    )
    sweep.add_argument(
        "--engine",
        choices=ENGINES,
        default="local",
        help="where trials run: local processes (default) or Ray tasks",
    )
    sweep.add_argument(
        "--address",
        help="Ray cluster address (with --engine ray; default: start a local Ray)",
    )
    sweep.add_argument(
        "--phases",
        type=_float_in(0.0, 1.0),
        nargs="+",
        default=list(DEFAULT_PHASES),
        help="swing phases of the push, in [0, 1]",
    )
    sweep.add_argument(
        "--step",
        type=_int_in(0, MAX_SWEEP_STEP),
        default=8,
        help="index of the pushed step (default 8)",
    )
    how = sweep.add_mutually_exclusive_group()
    how.add_argument(
        "--push-duration",
        type=_float_in(MIN_PUSH_DURATION_S, MAX_PUSH_DURATION_S, " s"),
        default=DEFAULT_PUSH_DURATION_S,
        metavar="S",
        help=f"how long each push is held [s] (default {DEFAULT_PUSH_DURATION_S:g})",
    )
    how.add_argument(
        "--impulse",
        action="store_true",
        help="instantaneous velocity changes instead of held pushes",
    )
    sweep.add_argument(
        "--scan-step",
        type=_float_in(DV_RESOLUTION_MPS, DV_MAX_MPS, " m/s"),
        help="grid of pushes tried upward before the bisection [m/s] "
        f"(default {SCAN_STEP_MULTIBODY_MPS:g} on MuJoCo, {SCAN_STEP_LIPM_MPS:g} on the LIPM)",
    )
    _add_scenario_args(sweep)

    plot = sub.add_parser("plot", help="(re)draw the plots of a run directory")
    plot.add_argument("run_dir", type=Path)

    sub.add_parser("list", help="list the shipped scenarios")
    return parser


def _load(args: argparse.Namespace) -> Scenario:
    overrides = list(args.overrides)
    if getattr(args, "sim", None):
        overrides.append(f"simulator.backend={args.sim}")
    if getattr(args, "timing", None):
        overrides.append(f"controller.timing={args.timing}")
    if getattr(args, "seed", None) is not None:
        overrides.append(f"seed={args.seed}")
    return load_scenario(args.scenario, overrides)


def format_realtime(factor: float) -> str:
    """A real-time factor as people read it: ``120x``, ``2.4x``, ``0.35x``."""
    if not math.isfinite(factor):
        return "inf x"
    if factor >= 10.0:
        return f"{factor:.0f}x"
    return f"{factor:.1f}x" if factor >= 1.0 else f"{factor:.2f}x"


def _cmd_run(args: argparse.Namespace) -> int:
    from mpc.output import write_run_files
    from mpc.run.outdir import StagedDir, default_out_dir, point_latest
    from mpc.run.progress import ProgressBar
    from mpc.run.rundir import RUN_KIND
    from mpc.run.runner import run_scenario

    scenario = _load(args)
    if args.video:
        _check_video(scenario)
    stem = f"{scenario.name}-{scenario.controller.timing}-{scenario.simulator.backend}"
    out = args.out if args.out is not None else default_out_dir(stem)
    with StagedDir(out, RUN_KIND, force=args.force) as staged:
        bar = ProgressBar(scenario.duration_s, label=f"{scenario.name}", unit="s sim")
        if args.video:
            result = _run_with_video(scenario, bar, staged.path / VIDEO_FILE)
        else:
            result = run_scenario(scenario, progress=bar.update)
        bar.close()
        write_run_files(result, staged.path, plots=not args.no_plots)
        staged.commit()
    if args.out is None:
        point_latest(out)
    verdict = f"FELL ({result.fall_reason})" if result.fell else "no fall"
    adjusted = sum(td.adjusted for td in result.touchdowns)
    loop = "with video rendering, " if args.video else ""
    print(
        f"{scenario.name}: {scenario.controller.timing} timing on {scenario.simulator.backend}: "
        f"{verdict}; {len(result.touchdowns)} steps ({adjusted} adjusted), "
        f"{result.sim_time_s:.2f} s simulated in {result.wall_time_s:.2f} s "
        f"({loop}{format_realtime(result.realtime_factor)} real time)"
    )
    for when in [] if result.fell else result.missed_pushes:
        print(f"mpc: warning: the push at {when} never started (the run ended)", file=sys.stderr)
    files = "summary.json, timeseries.csv, scenario.yaml" + ("" if args.no_plots else ", plots")
    files += f", {VIDEO_FILE}" if args.video else ""
    print(f"wrote {out}/ ({files})")
    return EXIT_OK


def _sweep_spec(args: argparse.Namespace, scenario: Scenario, angles: list[float], timings):
    from mpc.config.loader import scenario_to_dict

    return {
        "scenario": scenario_to_dict(scenario),
        "angles_deg": angles,
        "phases": list(args.phases),
        "step": args.step,
        "timings": timings,
        "scan_step_mps": args.scan_step,
        "push_duration_s": 0.0 if args.impulse else args.push_duration,
        "impulse": args.impulse,
    }


def _check_sweep_step(scenario: Scenario, step: int) -> None:
    """The pushed step must come within the longest run a trial may take."""
    from mpc.analysis.push_limit import PushTrial, trial_scenario

    try:
        trial_scenario(scenario, PushTrial(0.0, step=step), 0.0, "mechanical")
    except ConfigError as err:
        raise ConfigError(
            f"step {step} cannot be pushed in a trial of this scenario ({err.reason})",
            source="--step",
        ) from None


def _cmd_sweep(args: argparse.Namespace) -> int:
    from mpc.analysis.journal import SweepJournal
    from mpc.analysis.sweep import evenly_spaced_deg, run_sweep, write_sweep
    from mpc.run.outdir import default_out_dir, point_latest
    from mpc.run.progress import ProgressBar

    # The sweep's own push replaces the scenario's pushes; the walk must not stop.
    args.overrides = ["pushes=[]", "gait.stop_s=null", *args.overrides]
    args.seed = None
    timing_rule, args.timing = args.timing, None
    scenario = _load(args)
    _check_sweep_step(scenario, args.step)
    check_engine(args.engine, args.address)
    if args.resume is not None and (args.force or args.out is not None):
        raise ConfigError(
            "continues the sweep in its own folder: drop --out and --force", source="--resume"
        )
    timings = list(TIMING_MODES) if timing_rule == "both" else [timing_rule]
    angles = [float(a) for a in args.angles] if args.angles else evenly_spaced_deg(args.directions)
    spec = _sweep_spec(args, scenario, angles, timings)
    if args.resume is not None:
        out = args.resume
    else:
        out = args.out if args.out is not None else default_out_dir(f"sweep-{scenario.name}")
    journal = SweepJournal(out, spec, resume=args.resume is not None, force=args.force)
    bar = ProgressBar(1.0, label="sweep", unit="trials")
    try:
        records = run_sweep(
            scenario,
            angles,
            timings,
            tuple(args.phases),
            step=args.step,
            jobs=args.jobs,
            progress=lambda done, total: bar.update_count(done, total),
            scan_step_mps=args.scan_step,
            journal=journal,
            engine=args.engine,
            address=args.address,
            duration_s=args.push_duration,
            impulse=args.impulse,
        )
    except KeyboardInterrupt:
        saved = len(journal.done())
        journal.close()
        trials = "1 finished trial is" if saved == 1 else f"{saved} finished trials are"
        print(
            f"\nmpc: interrupted; {trials} saved in {out}/: continue with "
            f"the same command and --resume {out}",
            file=sys.stderr,
        )
        return EXIT_INTERRUPTED
    journal.close()
    bar.close()
    pushes = "impulses" if args.impulse else f"{args.push_duration:g} s pushes"
    write_sweep(records, out, f"{scenario.name}: {pushes} at step {args.step}")
    if args.out is None and args.resume is None:
        point_latest(out, LATEST_SWEEP_LINK)
    print(
        "phase direction_deg " + " ".join(f"{t}_dv_mps" for t in timings) + " ceiling_dv_mps ratios"
    )
    for ph in args.phases:
        for d in sorted({r.direction_deg for r in records}):
            sel = {r.timing: r for r in records if r.phase == ph and r.direction_deg == d}
            dvs = " ".join(f"{sel[t].max_dv_mps:8.2f}" for t in timings)
            ceiling = next(iter(sel.values())).ceiling_dv_mps
            ratios = " ".join(f"{t}/ceiling {sel[t].ratio:.2f}" for t in timings)
            if len(timings) == 2 and sel["clock"].max_dv_mps > 0:
                vs_clock = sel["mechanical"].max_dv_mps / sel["clock"].max_dv_mps
                ratios += f", mechanical/clock {vs_clock:.2f}"
            print(f"{ph:5.2f} {d:13.1f} {dvs} {ceiling:8.2f}  {ratios}")
    print(f"wrote {out}/ (sweep.json, sweep.csv, sweep.png; trials.jsonl, spec.json)")
    return EXIT_OK


def _check_video(scenario: Scenario) -> None:
    if scenario.simulator.backend != "mujoco":
        raise ConfigError(
            "needs the MuJoCo simulator; add --sim mujoco",
            source="--video",
            field="simulator.backend",
        )


def _run_with_video(scenario: Scenario, bar, path: Path):
    """Run with a video recorder writing ``path`` (in the run's staging folder)."""
    from mpc.run.runner import build_simulation, run_simulation
    from mpc.viz.video import VideoRecorder

    sim = build_simulation(scenario)
    recorder = VideoRecorder(path, sim)
    try:
        result = run_simulation(sim, progress=bar.update, observer=recorder)
    except BaseException:
        recorder.abort()
        raise
    recorder.close()
    return result


def _cmd_view(args: argparse.Namespace) -> int:
    from mpc.viz.viewer import view_scenario

    args.sim = "mujoco"
    args.seed = None
    print(view_scenario(_load(args)).line())
    return EXIT_OK


def _cmd_show(args: argparse.Namespace) -> int:
    sys.stdout.write(scenario_to_yaml(_load(args)))
    return EXIT_OK


def _cmd_plot(args: argparse.Namespace) -> int:
    from mpc.plots import plot_run_dir

    for path in plot_run_dir(args.run_dir):
        print(f"wrote {path}")
    return EXIT_OK


def _cmd_list(args: argparse.Namespace) -> int:
    # Descriptions only: building every scenario's robot would take seconds (mpc show
    # NAME builds and checks one).
    for name in list_scenarios():
        try:
            desc = scenario_description(name)
        except MpcError as err:
            desc = f"(unreadable: {err})"
        print(f"{name:22s} {desc}")
    return EXIT_OK


COMMANDS = {
    "run": _cmd_run,
    "sweep": _cmd_sweep,
    "show": _cmd_show,
    "plot": _cmd_plot,
    "list": _cmd_list,
    "view": _cmd_view,
}


def _terminate(signum, frame) -> None:
    raise KeyboardInterrupt  # the same clean exit as Ctrl-C


def main(argv: list[str] | None = None) -> int:
    args = _parser().parse_args(argv)
    previous = signal.getsignal(signal.SIGTERM)
    try:
        signal.signal(signal.SIGTERM, _terminate)
    except ValueError:  # not the main thread (a test runner's worker)
        previous = None
    try:
        return COMMANDS[args.command](args)
    except MpcError as err:
        print(f"mpc: error: {err}", file=sys.stderr)
        return EXIT_USAGE
    except KeyboardInterrupt:
        print("\nmpc: interrupted; nothing was written", file=sys.stderr)
        return EXIT_INTERRUPTED
    except BrokenPipeError:
        # The reader of stdout left (``mpc run | head -1``): what was written stays; the
        # rest of the report goes nowhere, without a traceback at exit.
        os.dup2(os.open(os.devnull, os.O_WRONLY), sys.stdout.fileno())
        return EXIT_OK
    finally:
        if previous is not None:
            signal.signal(signal.SIGTERM, previous)


if __name__ == "__main__":
    sys.exit(main())
