"""The command line: parses arguments, converts units (through shipsim.units), calls the public
API, prints. Knots, degrees and rpm live here and in reports only.

This module holds :func:`main`, the dispatch and the manoeuvre commands (their options
checked, the simulation built and run); the parser is :mod:`shipsim.cli_parser`, the commands
that run no manoeuvre of their own and the shared output checks :mod:`shipsim.cli_commands`."""

from __future__ import annotations

import argparse
import json
import math
import sys
import warnings
from collections.abc import Callable, Sequence
from typing import TYPE_CHECKING, Any

# Parsing the arguments imports nothing heavy (no numpy, numba, xarray): the modules below are
# pure Python; the engine, the vessels and the results are imported where a command needs them.
from shipsim import units
from shipsim.cli_commands import (
    check_fuel,
    check_outputs,
    demo_command,
    report_grounding,
    run_scenario_command,
    squat_command,
    steady_command,
    validate_command,
    vessel_command,
    vessels_command,
    write_outputs,
)
from shipsim.cli_commands import vessel_of as _vessel
from shipsim.cli_parser import TURNING_RUDDER_DEG, ZIGZAG_RUDDER_DEG
from shipsim.cli_parser import build_parser as _parser
from shipsim.engine import layout as Lo
from shipsim.errors import (
    CapabilityError,
    InputError,
    ShipsimError,
    StepWarning,
    one_line,
)
from shipsim.manoeuvres.cli import HARBOUR_COMMANDS, harbour_manoeuvre
from shipsim.study.cli import study_command

if TYPE_CHECKING:
    from shipsim.manoeuvres.standard import Manoeuvre
    from shipsim.simulation import Simulation

__all__ = ["MIN_RATE_RPM", "PLOT_SUFFIXES", "TURNING_RUDDER_DEG", "ZIGZAG_RUDDER_DEG", "main"]


def _rudder(args: argparse.Namespace, default_deg: float) -> float:
    """``--rudder`` [deg] checked against the vessel's maximum angle: beyond it an error; the
    default, where it exceeds the maximum, becomes the maximum (noted on stderr)."""
    v = _vessel(args)
    max_deg = units.rad_to_deg(float(v.rudder["max_angle"]))
    if args.rudder is None:
        if default_deg > max_deg * (1.0 + 1e-5):
            print(f"note: the default rudder {default_deg:g} deg is beyond {v.name}'s maximum "
                  f"rudder angle; using that maximum, {max_deg:.4g} deg", file=sys.stderr)
            return max_deg
        return default_deg
    if not (math.isfinite(args.rudder) and args.rudder > 0.0):
        raise InputError(f"--rudder {args.rudder:g}: expected a positive angle [deg], at most "
                         f"{v.name}'s maximum rudder angle {max_deg:.4g} deg")
    if args.rudder > max_deg * (1.0 + 1e-5):
        raise InputError(f"--rudder {args.rudder:g}: beyond {v.name}'s maximum rudder angle "
                         f"{max_deg:.4g} deg ([rudder].max_angle); give at most {max_deg:.4g}")
    return float(args.rudder)


def _check_engine_options(args: argparse.Namespace, sim: Simulation) -> None:
    """``--rpm`` and ``--fuel`` against the vessel: a propeller to order, n_max, fuel_max
    (errors naming the option, before anything runs)."""
    v = sim.model.vessel
    if args.rpm is not None and v.propeller.model == "none":
        raise CapabilityError(f"--rpm {args.rpm:g}: {v.name} has no propeller (a perturbation "
                              "model: its hull expansion holds the surge force); drop --rpm")
    if args.rpm is not None:
        n_max = units.rps_to_rpm(float(sim.model.P[Lo.P_NMAX]))
        if not (math.isfinite(args.rpm) and args.rpm >= 0.0):
            raise InputError(f"--rpm {args.rpm:g}: expected a rate >= 0 rpm, at most "
                             f"{v.name}'s n_max {n_max:.6g} rpm")
        if args.rpm > n_max * (1.0 + 1e-9):
            raise InputError(f"--rpm {args.rpm:g}: beyond {v.name}'s propeller limit n_max = "
                             f"{n_max:.6g} rpm ([propeller].n_max)")
    if args.fuel is not None and v.machinery is not None:
        check_fuel(args.fuel, v.name, float(sim.model.P[Lo.P_WFMAX]))


def _simulation(args: argparse.Namespace, man: Manoeuvre) -> Simulation:
    from shipsim.environment import Environment
    from shipsim.simulation import Simulation, SolverOptions
    from shipsim.squat import DEFAULT_METHOD

    if args.speed is not None and not (math.isfinite(args.speed) and args.speed >= 0.0):
        raise InputError(f"--speed {args.speed:g}: expected an approach speed >= 0 kn")
    speed = None if args.speed is None else units.knots_to_ms(args.speed)
    rate = None if args.rpm is None else units.rpm_to_rps(args.rpm)
    fuel = None if args.fuel is None else units.lbh_to_kgs(args.fuel)
    for option, value in (("--dt", args.dt), ("--control-period", args.control_period)):
        if value is not None and not (math.isfinite(value) and value > 0.0):
            raise InputError(f"{option} {value:g}: expected a positive time in seconds")
    cur = _pair("--current", args.current)
    wind = _pair("--wind", args.wind)
    spectrum, seed = _gusts(args.gusts)
    env = Environment(current_speed=cur[0], current_direction=cur[1], wind_speed=wind[0],
                      wind_direction=wind[1], gust_spectrum=spectrum, gust_seed=seed,
                      depth=args.depth)
    sim = Simulation(args.vessel, man, speed=speed, rate=rate, fuel=fuel, environment=env,
                     options=SolverOptions(dt=args.dt, control_period=args.control_period),
                     formulation=args.formulation,
                     squat_method=args.squat_method or DEFAULT_METHOD)
    _check_engine_options(args, sim)
    return sim


def _given(**options: float | None) -> dict[str, float]:
    """The options the user gave (the factories keep their own documented defaults)."""
    return {k: v for k, v in options.items() if v is not None}


def _gusts(text: str | None) -> tuple[str | None, int]:
    """'davenport:7' -> ('davenport', 7); absent -> (None, 0)."""
    if text is None:
        return None, 0
    name, _, seed = text.partition(":")
    if name not in ("davenport", "harris", "api") or not seed.lstrip("-").isdigit():
        raise ValueError(f"--gusts {text!r}: expected SPECTRUM:SEED with SPECTRUM davenport, "
                         "harris or api and an integer seed, e.g. davenport:7")
    return name, int(seed)


def _pair(flag: str, text: str | None) -> tuple[float, float]:
    """'KN:DEG' -> (m/s, rad); absent -> (0, 0)."""
    if text is None:
        return 0.0, 0.0
    parts = text.split(":")
    try:
        kn, deg = (float(p) for p in parts)
    except ValueError:
        raise ValueError(f"{flag} {text!r}: expected SPEED_KN:DIRECTION_DEG, e.g. 2:90") from None
    if not (math.isfinite(kn) and kn >= 0.0 and math.isfinite(deg)):
        raise ValueError(f"{flag} {text!r}: speed must be >= 0 kn and the direction finite")
    return units.knots_to_ms(kn), units.deg_to_rad(deg)


#: Figure formats ``--plot`` writes (matplotlib back ends used by shipsim.plotting.figures).
PLOT_SUFFIXES = (".png", ".pdf", ".svg")


def _run(args: argparse.Namespace, man: Manoeuvre) -> int:
    if args.plot is not None and args.plot.suffix.lower() not in PLOT_SUFFIXES:
        raise ValueError(f"--plot {args.plot}: expected a file ending in "
                         f"{', '.join(PLOT_SUFFIXES)}")
    if args.save is not None and args.save.suffix.lower() != ".nc":
        raise ValueError(f"--save {args.save}: expected a NetCDF file ending in .nc")
    check_outputs(args)
    sim = _simulation(args, man)
    res = sim.run()
    metrics = res.metrics()
    write_outputs(args, res)
    report_grounding(res)
    if args.json:
        print(json.dumps(metrics))
        return 0
    print(f"{sim.model.vessel.name}: {man.name}")
    print(f"  approach speed {units.ms_to_knots(sim.approach_speed):.3f} kn "
          f"({_speed_source(args)}), propeller "
          f"{units.rps_to_rpm(sim.approach_rate):.2f} rpm "
          f"({'self-propulsion point' if args.rpm is None else 'given'}), "
          + (f"fuel {units.kgs_to_lbh(sim.approach_fuel):.1f} lb/h, "
             if sim.approach_fuel is not None else "")
          + f"RK4 step {sim.dt:.4g} s")
    _print_metrics(metrics)
    return 0


def _speed_source(args: argparse.Namespace) -> str:
    if args.speed is not None:
        return "given"
    if args.depth is not None and args.rpm is None and args.fuel is None:
        return "held in this depth by the deep-water rate at the design speed"
    return "vessel design speed"


def _print_metrics(metrics: dict[str, Any]) -> None:
    for key, value in metrics.items():
        if key == "imo":
            continue
        if isinstance(value, dict):
            print(f"  {key}:")
            for k, v in value.items():
                print(f"    {k:<26} {v:.4g}" if isinstance(v, float) else f"    {k:<26} {v}")
            continue
        print(f"  {key:<28} {value:.4g}" if isinstance(value, float) else f"  {key:<28} {value}")
    imo = metrics.get("imo") or {}
    if imo:
        print("  IMO MSC.137(76):")
        for name, e in imo.items():
            if name == "conditions":
                continue
            verdict = "n/a" if e["pass"] is None else ("pass" if e["pass"] else "FAIL")
            val = "-" if e["value"] is None else f"{e['value']:.3f}"
            print(f"    {name:<30} {val:>8} {e['unit']:<3} limit {e['limit']:.3f}  {verdict}")


def _acceleration(args: argparse.Namespace) -> Manoeuvre:
    from shipsim.manoeuvres.standard import FuelOrder, acceleration

    given = [x is not None for x in (args.to_rpm, args.to_fraction, args.fuel_ramp)]
    if sum(given) != 1:
        raise ValueError("shipsim acceleration: give exactly one of --to-rpm, --to-fraction "
                         "or --fuel-ramp")
    if args.fuel_ramp is not None:
        start, end, seconds = _fuel_ramp(args.fuel_ramp)
        if args.fuel is not None:
            raise ValueError("shipsim acceleration: --fuel-ramp gives the start flow; drop --fuel")
        args.fuel = start
        if args.speed is None:
            args.speed = units.ms_to_knots(_steady_speed_for_fuel(args.vessel, start))
        return acceleration(engine=FuelOrder(flow=units.lbh_to_kgs(end), ramp_time=seconds),
                            duration=600.0 if args.duration is None else args.duration)
    dur = {"duration": args.duration} if args.duration is not None else {}
    if args.to_fraction is not None:
        return acceleration(to_fraction=args.to_fraction, **dur)
    sim = _simulation(args, acceleration(to_fraction=1.0))
    return acceleration(to_fraction=units.rpm_to_rps(args.to_rpm) / sim.approach_rate, **dur)


def _fuel_ramp(text: str) -> tuple[float, float, float]:
    """'0:10000:10' -> (start lb/h, end lb/h, seconds), all >= 0."""
    parts = text.split(":")
    try:
        values = tuple(float(p) for p in parts)
    except ValueError:
        values = ()
    if len(values) != 3 or not all(math.isfinite(x) and x >= 0.0 for x in values):
        raise ValueError(f"--fuel-ramp {text!r}: expected START:END:SECONDS, three numbers "
                         ">= 0 (lb/h, lb/h, s), e.g. 0:10000:10")
    return values[0], values[1], values[2]


def _steady_speed_for_fuel(vessel: str, fuel_lb_h: float) -> float:
    """Speed [m/s] the plant holds with this fuel flow (0 for no fuel)."""
    from shipsim.simulation import operating_point

    if fuel_lb_h == 0.0:
        return 0.0
    return operating_point(vessel, fuel=units.lbh_to_kgs(fuel_lb_h)).speed_mps


def _standard_manoeuvre(args: argparse.Namespace) -> Manoeuvre | None:
    """The manoeuvre of an IMO standard command (turning circle, zig-zag, spiral,
    acceleration, stopping), or None for any other command."""
    from shipsim.manoeuvres.harbour import stopping
    from shipsim.manoeuvres.standard import direct_spiral, reverse_spiral, turning_circle
    from shipsim.manoeuvres.standard import zigzag as zigzag_manoeuvre

    if args.command == "turning-circle":
        rudder = _rudder(args, TURNING_RUDDER_DEG)
        return turning_circle(rudder=units.deg_to_rad(rudder), side=args.side)
    if args.command == "zigzag":
        rudder = _rudder(args, ZIGZAG_RUDDER_DEG)
        heading = rudder if args.heading is None else args.heading
        return zigzag_manoeuvre(rudder=units.deg_to_rad(rudder),
                                heading=units.deg_to_rad(heading), side=args.side)
    if args.command == "spiral":
        return reverse_spiral() if args.reverse else direct_spiral()
    if args.command == "acceleration":
        return _acceleration(args)
    if args.command == "crash-stop":
        return stopping(
            kind=args.kind, astern_fraction=args.astern_fraction,
            astern_rate=None if args.astern_rpm is None else units.rpm_to_rps(args.astern_rpm),
            stop_speed=None if args.stop_speed is None else units.knots_to_ms(args.stop_speed))
    return None


def _harbour_manoeuvre(args: argparse.Namespace) -> Manoeuvre | None:
    """The manoeuvre of a harbour command (backing, lateral shift, short turn and the
    commands of shipsim.manoeuvres.cli), or None for any other command. Backing and the
    lateral shift start from rest unless --speed is given."""
    from shipsim.manoeuvres.harbour import backing, lateral_shift, short_turn

    if args.command == "backing":
        if args.speed is None:
            args.speed = 0.0
        return backing(astern_rate=None if args.astern_rpm is None
                       else units.rpm_to_rps(args.astern_rpm),
                       **_given(duration=args.duration))
    if args.command == "lateral-shift":
        if args.speed is None:
            args.speed = 0.0
        return lateral_shift(side=args.side, **_given(fraction=args.fraction,
                                                      duration=args.duration))
    if args.command == "short-turn":
        return short_turn(mode=args.mode, side=args.side, rate=None
                          if args.shaft_rpm is None else units.rpm_to_rps(args.shaft_rpm),
                          rudder=None if args.rudder is None
                          else units.deg_to_rad(args.rudder))
    if args.command in HARBOUR_COMMANDS:
        v = _vessel(args)
        return harbour_manoeuvre(args, v.name, v.telegraph)
    return None


#: The commands that run no manoeuvre of this module's own, by name.
_COMMANDS: dict[str, Callable[[argparse.Namespace], int]] = {
    "vessels": vessels_command, "vessel": vessel_command, "squat": squat_command,
    "steady": steady_command, "run": run_scenario_command, "demo": demo_command,
    "validate": validate_command, "study": lambda args: int(study_command(args)),
}


def _dispatch(args: argparse.Namespace) -> int:
    """Run the parsed command: a manoeuvre through :func:`_run`, or the command's handler."""
    command = _COMMANDS.get(args.command)
    if command is not None:
        return command(args)
    if args.command in ("console", "berth", "identify", "booklet"):
        return int(args.handler(args))
    man = _standard_manoeuvre(args) or _harbour_manoeuvre(args)
    if man is None:
        raise AssertionError(args.command)
    return _run(args, man)


#: Smallest non-zero propeller rate an option takes [rpm] (one turn in about two years): the
#: engine divides by rates far below it (1e-300 rpm: the compiled code's IEEE division,
#: error_model='numpy', gives inf/nan and the run ends as diverged, not as a clear input error).
MIN_RATE_RPM: float = 1e-6


def _check_depth(args: argparse.Namespace) -> None:
    """A --depth outside Environment's (0, 10000] m is one line naming the option (each
    command's own check against the draught follows; commands with a check of their own
    keep it)."""
    depth = getattr(args, "depth", None)
    method = getattr(args, "squat_method", None)
    if method is not None and depth is None and args.command != "run":  # a file may set it
        raise InputError(f"--squat-method {method}: applies only with --depth METRES (the "
                         "squat along a run in shallow water)")
    if args.command in ("squat", "console", "booklet") or not isinstance(depth, float):
        return
    if not (math.isfinite(depth) and 0.0 < depth <= 1.0e4):
        raise InputError(f"--depth {depth:g}: expected a water depth in (0, 10000] m")


def _check_tiny_rates(args: argparse.Namespace) -> None:
    for name in ("rpm", "to_rpm", "astern_rpm", "shaft_rpm"):
        value = getattr(args, name, None)
        if isinstance(value, float) and 0.0 < abs(value) < MIN_RATE_RPM:
            flag = "--" + name.replace("_", "-")
            raise InputError(f"{flag} {value:g}: a propeller rate is 0 or at least "
                             f"{MIN_RATE_RPM:g} rpm")


def _one_line_warning(message: Warning | str, category: type[Warning], filename: str,
                      lineno: int, line: str | None = None) -> str:
    """A warning as the CLI prints it: one line, no source location."""
    return f"shipsim: warning: {message}\n"


def _show_step_warning(message: Warning | str, category: type[Warning], filename: str,
                       lineno: int, file: Any = None, line: str | None = None) -> None:
    """Print a warning during a command as one line on stderr (also under a test runner,
    which records warnings instead of printing them)."""
    print(_one_line_warning(message, category, filename, lineno), end="", file=sys.stderr)


def main(argv: Sequence[str] | None = None) -> int:
    """Entry point of the ``shipsim`` command."""
    warnings.formatwarning = _one_line_warning
    argv = sys.argv[1:] if argv is None else list(argv)
    for arg in argv:
        # argparse (3.11) takes '--opt=--' as an empty list, skipping the option's type
        if arg.startswith("--") and arg.endswith("=--"):
            print(f"shipsim: error: {arg}: '--' is not a value of {arg[:-3]}", file=sys.stderr)
            return 2
    args = _parser().parse_args(argv)
    try:
        _check_tiny_rates(args)
        _check_depth(args)
        with warnings.catch_warnings():
            warnings.simplefilter("always", StepWarning)
            warnings.showwarning = _show_step_warning
            return _dispatch(args)
    except (ShipsimError, KeyError, ValueError, OSError, MemoryError) as exc:
        # expected failures: one line, exit 2 (OSError: a file system limit met after the
        # checks; MemoryError: the machine's memory below the stated cap)
        print(f"shipsim: error: {one_line(exc)}", file=sys.stderr)
        return 2


if __name__ == "__main__":
    sys.exit(main())
