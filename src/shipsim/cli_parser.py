"""The ``shipsim`` command's argument parser: every subcommand and its options (``shipsim.cli``
runs them). Building the parser imports nothing heavy (no numpy, numba, xarray): the modules
below are pure Python."""

from __future__ import annotations

import argparse
from pathlib import Path

from shipsim.booklet.cli import add_booklet_command
from shipsim.console.cli import add_console_command
from shipsim.control.berthing_cli import add_berth_command
from shipsim.identify.cli import add_identify_command
from shipsim.manoeuvres.cli import add_harbour_commands
from shipsim.study.cli import add_study_command

#: Default rudder angles [deg] of the turning circle and the zig-zag (IMO MSC.137(76)); on a
#: vessel whose rudder stops short of them the default is its maximum angle, and the output
#: says so.
TURNING_RUDDER_DEG = 35.0
ZIGZAG_RUDDER_DEG = 10.0


def add_common_options(p: argparse.ArgumentParser) -> None:
    """The options every manoeuvre command shares: vessel, approach, environment, step,
    outputs."""
    p.add_argument("--vessel", default="kvlcc2",
                   help="built-in vessel name or path to a .toml vessel file (default kvlcc2)")
    add_formulation_option(p)
    p.add_argument("--speed", type=float, default=None,
                   help="approach speed [kn] (default: the vessel's design approach speed)")
    p.add_argument("--rpm", type=float, default=None,
                   help="propeller rate [rpm] held from the approach (default: the "
                        "self-propulsion rate at the approach speed)")
    p.add_argument("--fuel", type=float, default=None,
                   help="fuel flow [lb/h] held from the approach, for vessels with a "
                        "propulsion plant (default: the flow that holds the approach speed)")
    p.add_argument("--current", default=None, metavar="KN:DEG",
                   help="uniform current: speed [kn] and the direction it flows towards [deg]")
    p.add_argument("--wind", default=None, metavar="KN:DEG",
                   help="steady wind: speed [kn] and the direction it comes from [deg] "
                        "(vessels with a [windage] section)")
    p.add_argument("--gusts", default=None, metavar="SPECTRUM:SEED",
                   help="gusty wind about --wind: davenport, harris or api, and a seed (int)")
    p.add_argument("--depth", type=float, default=None, metavar="METRES",
                   help="water depth [m] (default: deep water); applies the shallow-water "
                        "corrections (shipsim.components.depth); below the draught plus the "
                        "squat is an error")
    add_squat_method_option(p)
    p.add_argument("--dt", type=float, default=None,
                   help="RK4 step [s] (default: the vessel's own, from its time scales at the "
                        "approach speed; reported)")
    p.add_argument("--control-period", type=float, default=None, metavar="SECONDS",
                   help="how often the manoeuvre's feedback laws (autopilot, yaw-rate law, "
                        "thruster yaw keeping, speed control) read the state [s] (default: "
                        "the vessel's default step, also under a smaller --dt)")
    p.add_argument("--plot", type=Path, default=None, help="write the figure (PNG or PDF)")
    p.add_argument("--save", type=Path, default=None, help="write the time series (NetCDF)")
    p.add_argument("--overwrite", action="store_true",
                   help="let --save and --plot replace existing files (default: refused)")
    p.add_argument("--json", action="store_true", help="print the metrics as one JSON object")


def add_squat_method_option(p: argparse.ArgumentParser, *, scenario: bool = False) -> None:
    """``--squat-method``: the squat method along a run in shallow water."""
    from shipsim.squat import DEFAULT_METHOD, METHODS

    default = "the file's [environment].squat_method, else " if scenario else ""
    p.add_argument("--squat-method", choices=tuple(METHODS),
                   default=None,  # None: the default below (checked: only with a depth)
                   help="with --depth: the squat method of the squat, trim and under-keel "
                        f"clearance along the run (default {default}{DEFAULT_METHOD}; "
                        "shipsim.squat)")


def add_formulation_option(p: argparse.ArgumentParser) -> None:
    """``--formulation``: the vessel's hull/rudder formulation."""
    p.add_argument("--formulation", default=None,
                   help="hull/rudder formulation of the vessel (default: the vessel's own "
                        "default; `shipsim vessels` lists them)")


def build_parser() -> argparse.ArgumentParser:
    """The parser of every ``shipsim`` command (subcommands listed in this order by --help)."""
    ap = argparse.ArgumentParser(prog="shipsim", description="Ship manoeuvring simulation "
                                 "(MMG 3-DOF, IMO standard manoeuvres).")
    sub = ap.add_subparsers(dest="command", required=True)
    _add_vessel_commands(sub)
    _add_standard_manoeuvres(sub)
    _add_harbour_manoeuvres(sub)
    _add_run_and_report_commands(sub)
    add_console_command(sub)
    add_booklet_command(sub)
    add_study_command(sub)
    add_berth_command(sub)
    add_identify_command(sub)
    add_harbour_commands(sub, add_common_options)
    return ap


def _add_vessel_commands(sub: argparse._SubParsersAction) -> None:
    """``vessels``, ``vessel show|check|estimate`` and ``squat``."""
    sub.add_parser("vessels", help="list the built-in vessels with their formulations, "
                   "data variants and capabilities").add_argument(
        "--json", action="store_true", help="print a JSON list of objects")
    vp = sub.add_parser("vessel", help="show or check a vessel")
    vsub = vp.add_subparsers(dest="vessel_command", required=True)
    vshow = vsub.add_parser("show", help="print a vessel's data")
    vshow.add_argument("name")
    add_formulation_option(vshow)
    vsub.add_parser("check", help="validate a vessel file").add_argument("file")
    from shipsim.estimate.cli import add_estimate_command

    add_estimate_command(vsub)

    sq = sub.add_parser("squat", help="squat and under-keel clearance over speed by every "
                        "method of shipsim.squat")
    sq.add_argument("--vessel", default="kvlcc2",
                    help="built-in vessel name or path to a .toml vessel file (default kvlcc2)")
    sq.add_argument("--depth", type=float, required=True, metavar="METRES",
                    help="water depth [m]")
    sq.add_argument("--width", type=float, default=None, metavar="METRES",
                    help="width of a rectangular channel [m] (default: open water)")
    sq.add_argument("--max-speed", type=float, default=None, metavar="KN",
                    help="highest speed [kn] (default: the vessel's U_0 rounded up)")
    sq.add_argument("--step", type=float, default=1.0, metavar="KN",
                    help="speed step [kn] (default 1)")
    sq.add_argument("--json", action="store_true", help="print a JSON list of rows")


def _add_standard_manoeuvres(sub: argparse._SubParsersAction) -> None:
    """The IMO standard manoeuvres: turning circle, zig-zag, spiral, acceleration,
    stopping."""
    tc = sub.add_parser("turning-circle", help="turning circle")
    add_common_options(tc)
    tc.add_argument("--rudder", type=float, default=None,
                    help=f"rudder angle [deg], magnitude (default {TURNING_RUDDER_DEG:g}, or the "
                         "vessel's maximum angle if smaller)")
    tc.add_argument("--side", choices=("starboard", "port"), default="starboard")
    zz = sub.add_parser("zigzag", help="zig-zag test")
    add_common_options(zz)
    zz.add_argument("--rudder", type=float, default=None,
                    help=f"rudder angle [deg] (default {ZIGZAG_RUDDER_DEG:g}, or the vessel's "
                         "maximum angle if smaller)")
    zz.add_argument("--heading", type=float, default=None,
                    help="check heading [deg] (default: equal to --rudder)")
    zz.add_argument("--side", choices=("starboard", "port"), default="starboard",
                    help="direction of the first execute")
    sp = sub.add_parser("spiral", help="direct (Dieudonne) or reverse (Bech) spiral")
    add_common_options(sp)
    sp.add_argument("--reverse", action="store_true", help="reverse (Bech) spiral")
    ac = sub.add_parser("acceleration", help="acceleration or deceleration run")
    add_common_options(ac)
    ac.add_argument("--to-rpm", type=float, default=None, help="final propeller rate [rpm]")
    ac.add_argument("--to-fraction", type=float, default=None,
                    help="final propeller rate as a fraction of the approach rate")
    ac.add_argument("--fuel-ramp", default=None, metavar="START:END:SECONDS",
                    help="plant vessels: fuel flow ramped from START to END lb/h in SECONDS; "
                         "the run starts from the steady state at START (rest for 0) unless "
                         "--speed is given")
    ac.add_argument("--duration", type=float, default=None,
                    help="length of the run [s] (default 60 ship lengths at the approach "
                         "speed; 600 s with --fuel-ramp)")
    cs = sub.add_parser("crash-stop", help="stopping manoeuvre: crash stop (full astern), "
                        "astern at a given rate, or engine stopped; IMO track-reach verdict")
    add_common_options(cs)
    cs.add_argument("--astern-rpm", type=float, default=None,
                    help="astern rate [rpm, magnitude] (default: the vessel's full astern)")
    cs.add_argument("--kind", choices=("crash-stop", "astern", "stop-engine"),
                    default="crash-stop")
    cs.add_argument("--astern-fraction", type=float, default=None,
                    help="--kind astern: astern rate as a fraction of the approach rate")
    cs.add_argument("--stop-speed", type=float, default=None,
                    help="--kind stop-engine: the run ends at this speed [kn] (default 1 kn)")


def _add_harbour_manoeuvres(sub: argparse._SubParsersAction) -> None:
    """Backing, lateral shift and short turn (seed 001 harbour manoeuvres)."""
    bk = sub.add_parser("backing", help="backing from rest: full astern, heading deviation "
                        "after 1, 2, 3 ship lengths")
    add_common_options(bk)
    bk.add_argument("--astern-rpm", type=float, default=None,
                    help="astern rate [rpm, magnitude] (default: full astern)")
    bk.add_argument("--duration", type=float, default=None,
                    help="run length [s] (default: the factory's, 1200 s)")
    ls = sub.add_parser("lateral-shift", help="lateral shift by the side thrusters with yaw "
                        "keeping, from rest")
    add_common_options(ls)
    ls.add_argument("--side", choices=("starboard", "port"), default="starboard")
    ls.add_argument("--fraction", type=float, default=None,
                    help="common thruster order, fraction of T_max (default 0.8)")
    ls.add_argument("--duration", type=float, default=None,
                    help="run length [s] (default 600 s)")
    sh = sub.add_parser("short-turn", help="short turning (180 deg) with the bow thruster, "
                        "or with twin screws one ahead and one astern")
    add_common_options(sh)
    sh.add_argument("--mode", choices=("bow-thruster", "twin"), default="bow-thruster")
    sh.add_argument("--side", choices=("starboard", "port"), default="starboard")
    sh.add_argument("--shaft-rpm", type=float, default=None,
                    help="twin: rate of each shaft [rpm] (outer ahead, inner astern)")
    sh.add_argument("--rudder", type=float, default=None, metavar="DEG",
                    help="rudder angle towards --side [deg] (default: 35 with the bow "
                         "thruster; twin: 0, zero helm as seed 001 Fig. 10)")


def _add_run_and_report_commands(sub: argparse._SubParsersAction) -> None:
    """``run`` (scenario files), ``steady``, ``demo`` and ``validate``."""
    rn = sub.add_parser("run", help="run a scenario file (vessel, environment, steps with "
                        "control laws; docs/scenarios.md)")
    rn.add_argument("scenario", type=Path)
    rn.add_argument("--depth", type=float, default=None, metavar="METRES",
                    help="water depth [m], replacing the file's [environment].depth_m")
    add_squat_method_option(rn, scenario=True)
    rn.add_argument("--plot", type=Path, default=None, help="write the figure (PNG or PDF)")
    rn.add_argument("--save", type=Path, default=None, help="write the time series (NetCDF)")
    rn.add_argument("--overwrite", action="store_true",
                    help="let --save and --plot replace existing files (default: refused)")
    rn.add_argument("--json", action="store_true", help="print the metrics as JSON")
    st = sub.add_parser("steady", help="steady straight run: the fuel flow (or propeller "
                        "rate) that holds a speed, and the plant variables")
    st.add_argument("--vessel", default="kvlcc2")
    add_formulation_option(st)
    st.add_argument("--speed", type=float, default=None, help="speed [kn] (default U_0)")
    st.add_argument("--fuel", type=float, default=None,
                    help="instead of --speed: the fuel flow [lb/h] (plant vessels)")
    st.add_argument("--json", action="store_true")
    dm = sub.add_parser("demo", help="run the standard manoeuvres and write a report folder")
    dm.add_argument("--vessel", default="kvlcc2")
    dm.add_argument("--out", type=Path, default=Path("shipsim-demo"), help="report folder")
    dm.add_argument("--depth", type=float, default=None, metavar="METRES",
                    help="water depth [m] of every run (default: deep water)")
    va = sub.add_parser("validate", help="validation against model tests")
    va.add_argument("case", choices=("kcs-turning", "destroyer"))
    va.add_argument("--out", type=Path, default=None,
                    help="destroyer: folder for the figures (Figures 4-8 equivalents)")
    va.add_argument("--propeller", choices=("self-propulsion", "experiment"),
                    default="self-propulsion")
    va.add_argument("--json", action="store_true")
    add_formulation_option(va)
