"""The ``mpc`` command line: run, sweep, show, plot, list and view scenarios.

Invalid input (a bad scenario file, field or flag) prints one message naming the file,
the field and what is allowed, and exits with status 2, leaving no run directory.
"""

from __future__ import annotations

import argparse
import sys
from pathlib import Path

from mpc.analysis.push_limit import SCAN_STEP_LIPM_MPS, SCAN_STEP_MULTIBODY_MPS
from mpc.analysis.sweep import DEFAULT_PHASES
from mpc.config.loader import DEFAULT_SCENARIO, list_scenarios, load_scenario, scenario_to_yaml
from mpc.config.schema import SIM_BACKENDS, TIMING_MODES, Scenario
from mpc.errors import ConfigError, MpcError

EXIT_OK = 0
EXIT_USAGE = 2
DEFAULT_RUNS_DIR = Path("runs")
VIDEO_FILE = "video.mp4"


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
    run.add_argument("--out", type=Path, help="run directory (default: runs/NAME-TIMING)")
    run.add_argument("--seed", type=int, help="seed for measurement noise")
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
    _add_scenario_args(show)

    sweep = sub.add_parser(
        "sweep", help="largest survivable push per direction and phase, against the ceiling"
    )
    sweep.add_argument("scenario", nargs="?", default=DEFAULT_SCENARIO)
    sweep.add_argument(
        "--directions", type=_positive_int, default=8, help="push directions (default 8)"
    )
    sweep.add_argument("--out", type=Path, help="output folder (default: runs/sweep-NAME)")
    sweep.add_argument(
        "--timing", choices=(*TIMING_MODES, "both"), default="both", help="timing rules to sweep"
    )
    sweep.add_argument("--sim", choices=SIM_BACKENDS, help="simulator backend")
    sweep.add_argument("--jobs", type=_positive_int, help="parallel processes (default: all cores)")
    sweep.add_argument(
        "--phases",
        type=float,
        nargs="+",
        default=list(DEFAULT_PHASES),
        help="swing phases of the push",
    )
    sweep.add_argument("--step", type=int, default=8, help="index of the pushed step (default 8)")
    sweep.add_argument(
        "--scan-step",
        type=_positive_float,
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


def _cmd_run(args: argparse.Namespace) -> int:
    from mpc.run.output import write_run
    from mpc.run.progress import ProgressBar
    from mpc.run.runner import run_scenario

    scenario = _load(args)
    out = args.out or DEFAULT_RUNS_DIR / f"{scenario.name}-{scenario.controller.timing}"
    bar = ProgressBar(scenario.duration_s, label=f"{scenario.name}", unit="s sim")
    if args.video:
        result, video = _run_with_video(scenario, bar)
    else:
        result, video = run_scenario(scenario, progress=bar.update), None
    bar.close()
    write_run(result, out, plots=not args.no_plots)
    if video is not None:
        video.replace(out / VIDEO_FILE)
    verdict = f"FELL ({result.fall_reason})" if result.fell else "no fall"
    adjusted = sum(td.adjusted for td in result.touchdowns)
    print(
        f"{scenario.name}: {scenario.controller.timing} timing on {scenario.simulator.backend}: "
        f"{verdict}; {len(result.touchdowns)} steps ({adjusted} adjusted), "
        f"{result.sim_time_s:.2f} s simulated in {result.wall_time_s:.2f} s "
        f"({result.realtime_factor:.0f}x real time)"
    )
    files = "summary.json, timeseries.csv, scenario.yaml" + ("" if args.no_plots else ", plots")
    files += f", {VIDEO_FILE}" if video is not None else ""
    print(f"wrote {out}/ ({files})")
    return EXIT_OK


def _cmd_sweep(args: argparse.Namespace) -> int:
    from mpc.analysis.sweep import run_sweep, write_sweep
    from mpc.run.progress import ProgressBar

    # The sweep's own push replaces the scenario's pushes; the walk must not stop.
    args.overrides = ["pushes=[]", "gait.stop_s=null", *args.overrides]
    args.seed = None
    args.timing_rule = args.timing
    args.timing = None
    scenario = _load(args)
    for ph in args.phases:
        if not 0.0 <= ph <= 1.0:
            raise ConfigError(f"swing phases must be in [0, 1], got {ph}", source="--phases")
    timings = list(TIMING_MODES) if args.timing_rule == "both" else [args.timing_rule]
    out = args.out or DEFAULT_RUNS_DIR / f"sweep-{scenario.name}"
    bar = ProgressBar(1.0, label="sweep", unit="trials")
    records = run_sweep(
        scenario,
        args.directions,
        timings,
        tuple(args.phases),
        step=args.step,
        jobs=args.jobs,
        progress=lambda done, total: bar.update_count(done, total),
        scan_step_mps=args.scan_step,
    )
    bar.close()
    write_sweep(records, out, f"{scenario.name}: 0.1 s pushes at step {args.step}")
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
    print(f"wrote {out}/ (sweep.json, sweep.csv, sweep.png)")
    return EXIT_OK


def _run_with_video(scenario: Scenario, bar):
    """Run with a video recorder; the MP4 goes to a temporary file first."""
    import tempfile

    from mpc.run.runner import build_simulation, run_simulation
    from mpc.viz.video import VideoRecorder

    if scenario.simulator.backend != "mujoco":
        raise ConfigError(
            "--video needs the MuJoCo simulator; add --sim mujoco",
            source="--video",
            field="simulator.backend",
        )
    sim = build_simulation(scenario)
    tmp = Path(tempfile.mkdtemp(prefix="mpc-video-")) / VIDEO_FILE
    recorder = VideoRecorder(tmp, sim)
    try:
        result = run_simulation(sim, progress=bar.update, observer=recorder)
    finally:
        recorder.close()
    return result, tmp


def _cmd_view(args: argparse.Namespace) -> int:
    from mpc.viz.viewer import view_scenario

    args.sim = "mujoco"
    args.out = None
    args.seed = None
    view_scenario(_load(args))
    return EXIT_OK


def _positive_int(text: str) -> int:
    value = int(text)
    if value < 1:
        raise argparse.ArgumentTypeError(f"must be >= 1, got {value}")
    return value


def _positive_float(text: str) -> float:
    value = float(text)
    if not value > 0.0:
        raise argparse.ArgumentTypeError(f"must be > 0, got {value}")
    return value


def _cmd_show(args: argparse.Namespace) -> int:
    sys.stdout.write(scenario_to_yaml(_load(args)))
    return EXIT_OK


def _cmd_plot(args: argparse.Namespace) -> int:
    from mpc.plots import plot_run_dir

    for path in plot_run_dir(args.run_dir):
        print(f"wrote {path}")
    return EXIT_OK


def _cmd_list(args: argparse.Namespace) -> int:
    for name in list_scenarios():
        try:
            desc = load_scenario(name).description
        except MpcError as err:
            desc = f"(invalid: {err})"
        print(f"{name:16s} {desc}")
    return EXIT_OK


COMMANDS = {
    "run": _cmd_run,
    "sweep": _cmd_sweep,
    "show": _cmd_show,
    "plot": _cmd_plot,
    "list": _cmd_list,
    "view": _cmd_view,
}


def main(argv: list[str] | None = None) -> int:
    args = _parser().parse_args(argv)
    try:
        return COMMANDS[args.command](args)
    except MpcError as err:
        print(f"mpc: error: {err}", file=sys.stderr)
        return EXIT_USAGE


if __name__ == "__main__":
    sys.exit(main())
