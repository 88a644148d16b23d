"""The ``mpc`` command line: run, show, plot and list scenarios.

Invalid input (a bad scenario file, field or flag) prints one message naming the file,
the field and what is allowed, and exits with status 2, leaving no run directory.
"""

from __future__ import annotations

import argparse
import sys
from pathlib import Path

from mpc.config.loader import DEFAULT_SCENARIO, list_scenarios, load_scenario, scenario_to_yaml
from mpc.config.schema import SIM_BACKENDS, TIMING_MODES, Scenario
from mpc.errors import MpcError

EXIT_OK = 0
EXIT_USAGE = 2
DEFAULT_RUNS_DIR = Path("runs")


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
    _add_scenario_args(run)

    show = sub.add_parser("show", help="print a scenario with every default filled in")
    show.add_argument("scenario", nargs="?", default=DEFAULT_SCENARIO)
    _add_scenario_args(show)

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
    result = run_scenario(scenario, progress=bar.update)
    bar.close()
    write_run(result, out, plots=not args.no_plots)
    verdict = f"FELL ({result.fall_reason})" if result.fell else "no fall"
    adjusted = sum(td.adjusted for td in result.touchdowns)
    print(
        f"{scenario.name}: {scenario.controller.timing} timing on {scenario.simulator.backend}: "
        f"{verdict}; {len(result.touchdowns)} steps ({adjusted} adjusted), "
        f"{result.sim_time_s:.2f} s simulated in {result.wall_time_s:.2f} s "
        f"({result.realtime_factor:.0f}x real time)"
    )
    files = "summary.json, timeseries.csv, scenario.yaml" + ("" if args.no_plots else ", plots")
    print(f"wrote {out}/ ({files})")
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
    for name in list_scenarios():
        try:
            desc = load_scenario(name).description
        except MpcError as err:
            desc = f"(invalid: {err})"
        print(f"{name:16s} {desc}")
    return EXIT_OK


COMMANDS = {"run": _cmd_run, "show": _cmd_show, "plot": _cmd_plot, "list": _cmd_list}


def main(argv: list[str] | None = None) -> int:
    args = _parser().parse_args(argv)
    try:
        return COMMANDS[args.command](args)
    except MpcError as err:
        print(f"mpc: error: {err}", file=sys.stderr)
        return EXIT_USAGE


if __name__ == "__main__":
    sys.exit(main())
