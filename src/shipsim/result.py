"""Results: immutable, labelled (xarray), with provenance, metrics, plots and NetCDF.

A :class:`Result` wraps one :class:`xarray.Dataset` whose variables follow the glossary
(``docs/glossary.md``): the states u, v, r, x, y, psi, delta, n; the orders delta_order,
n_order; the derived U, beta, r_prime; the component forces X_H, Y_H, N_H, X_P, X_R, Y_R, N_R
and the propeller/rudder quantities of :data:`shipsim.engine.state.AUX_FIELDS`. Every variable has
``units`` and ``long_name`` attributes; the dataset's attributes record provenance (shipsim
version, vessel name, file and SHA-256, models, integrator and step, manoeuvre, approach
condition). The arrays are read-only; the dataset handed out is a copy.
"""

from __future__ import annotations

import json
import math
from collections.abc import Callable, Mapping
from pathlib import Path
from typing import Any

import numpy as np
import xarray as xr

from shipsim._io import atomic_path
from shipsim.engine.state import AUX_FIELDS, STATE_FIELDS, STATE_INDEX
from shipsim.grounding import Grounding
from shipsim.metrics import standard as mt
from shipsim.result_metrics import (
    ACCELERATION_FRACTION,
    BACKING_MARKS_L,
    IMO_STOPPING_L,
    IMO_STOPPING_MAX_L,
    METRICS_BY_KIND,
    PULL_OUT_STABLE_FRACTION,
    SHEER_NONE_RAD,
    TIME_TO_KN_STEP,
)
from shipsim.units import rps_to_rpm

# the metrics' constants stay importable from here (they live in shipsim.result_metrics)
__all__ = ["ACCELERATION_FRACTION", "BACKING_MARKS_L", "IMO_STOPPING_L", "IMO_STOPPING_MAX_L",
           "PULL_OUT_STABLE_FRACTION", "SHEER_NONE_RAD", "TIME_TO_KN_STEP", "Result"]

#: Prefix of NetCDF attributes that hold JSON (NetCDF has no bool, dict or list attributes).
_JSON = "json:"

_Var = tuple[str, np.ndarray, dict[str, str]]


def _readonly(a: np.ndarray) -> np.ndarray:
    """A read-only view (the engine's own array stays writable: compiled code given a
    read-only array would compile another specialisation)."""
    a = np.asarray(a).view()
    a.setflags(write=False)
    return a


class Result:
    """The outcome of one simulation. Build with :meth:`from_raw` or :meth:`from_netcdf`.

    A result from the engine keeps the compiled arrays (read-only) and builds its xarray
    Dataset, and the component forces along the run, only when first asked for; metrics of
    turning circles and zig-zags come from the compiled reducer on those arrays."""

    __slots__ = ("_vars", "_time", "_attrs", "_states", "_t_engine", "_forces", "_aux_names",
                 "_aux", "_tail", "_built")

    _vars: dict[str, _Var]
    _time: np.ndarray | None
    _attrs: dict[str, Any]
    _states: np.ndarray | None  # the engine's own (writable) arrays, for compiled reducers
    _t_engine: np.ndarray | None
    _forces: Callable[[], np.ndarray] | None
    _aux_names: tuple[str, ...]
    _aux: dict[str, _Var] | None
    _tail: dict[str, _Var]
    _built: xr.Dataset | None

    def __init__(self, ds: xr.Dataset | None = None) -> None:
        self._set(_vars={}, _time=None, _attrs={}, _states=None, _t_engine=None,
                  _forces=None, _aux_names=(),
                  _aux=None, _tail={}, _built=None)
        if ds is not None:
            for var in ds.variables.values():
                var.values.setflags(write=False)
            self._set(_built=ds, _attrs=dict(ds.attrs))

    def _set(self, **fields: Any) -> None:
        """Internal writes (construction and the lazy caches); a Result is read-only."""
        for name, value in fields.items():
            object.__setattr__(self, name, value)

    def __setattr__(self, name: str, value: Any) -> None:
        raise AttributeError(f"Result is read-only (cannot set {name!r})")

    # ---- construction ------------------------------------------------------------------
    @classmethod
    def from_raw(cls, raw: Any, forces: np.ndarray | Callable[[], np.ndarray], *,
                 provenance: dict[str, Any],
                 info: dict[str, Any], aux_names: tuple[str, ...] | None = None,
                 engine_state: str = "n", gear_ratio: float | None = None,
                 shafts: int = 1, thrusters: tuple[str, ...] = (), roll: bool = False,
                 azimuths: Mapping[str, float] | None = None,
                 extra: dict[str, tuple[np.ndarray, str, str]] | None = None) -> Result:
        """Label the engine's arrays (``raw``: engine.RawRun; ``forces``: (k, N_AUX), or a
        function returning them, called when a force is first asked for).

        ``aux_names``: the auxiliary fields the vessel defines (default all);
        ``engine_state``: 'n' or 'W_f', the state the engine order drives (names the order);
        ``gear_ratio``: k_g of a propulsion plant (adds the engine speed n_E = k_g n);
        ``shafts``: 2 keeps the second shaft's n_2; ``thrusters``: the vessel's thruster
        names, whose thrust states T_S1, T_S2 are named T_S_<name>; ``roll``: a 4-DOF
        vessel (keeps the heel phi and roll rate p); ``azimuths``: the steerable azimuth
        thrusters' mounted angles [rad] by name: their steering states az_S1, az_S2 are
        recorded as the thrust direction ``azimuth_<name>`` = mounted angle + steering;
        ``extra``: more variables along the
        run, name -> (values, units, long_name) (squat_m, trim_m, ukc_m in shallow water).
        """
        res = cls()
        states = _readonly(raw.states)
        data = _state_vars(states, engine_state=engine_state, shafts=shafts,
                           thrusters=thrusters, roll=roll, azimuths=azimuths)
        tail = {**_derived_vars(states, L=float(provenance["L_pp"]), gear_ratio=gear_ratio),
                **_order_vars(_readonly(raw.orders), engine_state=engine_state, shafts=shafts,
                              thrusters=thrusters),
                **_step_vars(raw, extra)}
        attrs = dict(provenance)
        for key, value in info.items():
            attrs[f"manoeuvre_{key}"] = value
        keep = set(aux_names) if aux_names is not None else None
        res._set(_vars=data, _tail=tail, _time=_readonly(raw.t), _attrs=attrs,
                 _states=np.ascontiguousarray(raw.states), _t_engine=np.ascontiguousarray(raw.t),
                 _forces=forces if callable(forces) else (lambda: forces),
                 _aux_names=tuple(name for name, _, _ in AUX_FIELDS
                                  if keep is None or name in keep))
        return res

    def _aux_vars(self) -> dict[str, _Var]:
        """The component forces along the run (computed on first use)."""
        if self._aux is None:
            out: dict[str, _Var] = {}
            if self._forces is not None:
                forces = _readonly(np.asarray(self._forces()))
                keep = set(self._aux_names)
                for i, (name, unit, doc) in enumerate(AUX_FIELDS):
                    if name in keep:
                        out[name] = ("time", forces[:, i], {"units": unit, "long_name": doc})
            self._set(_aux=out)
            return out
        return self._aux

    @property
    def _ds(self) -> xr.Dataset:
        """The labelled dataset (built on first use)."""
        if self._built is None:
            assert self._time is not None
            data = {**self._vars, **self._aux_vars(), **self._tail}
            ds = xr.Dataset(data, coords={"time": ("time", self._time,
                                                   {"units": "s",
                                                    "long_name": "simulation time"})},
                            attrs=dict(self._attrs))
            for var in ds.variables.values():
                var.values.setflags(write=False)
            self._set(_built=ds)
            return ds
        return self._built

    def _dataset_built(self) -> bool:
        """Whether the xarray Dataset has been built (for tests of the lazy path)."""
        return self._built is not None

    def _has(self, name: str) -> bool:
        if self._built is not None:
            return name in self._built
        return name in self._vars or name in self._tail or name in self._aux_names

    @classmethod
    def _frozen(cls, ds: xr.Dataset) -> Result:
        return cls(ds)

    @classmethod
    def from_netcdf(cls, path: str | Path) -> Result:
        """Load a result saved by :meth:`to_netcdf`."""
        with xr.open_dataset(path, engine="h5netcdf") as ds:
            ds = ds.load()
        ds.attrs = {k: (json.loads(v[len(_JSON):]) if isinstance(v, str) and v.startswith(_JSON)
                        else v) for k, v in ds.attrs.items()}
        return cls._frozen(ds)

    # ---- access ------------------------------------------------------------------------
    @property
    def dataset(self) -> xr.Dataset:
        """A (shallow) copy of the labelled dataset; its arrays are read-only."""
        return self._ds.copy()

    @property
    def attrs(self) -> dict[str, Any]:
        """Provenance and manoeuvre attributes."""
        return dict(self._attrs)

    def __getitem__(self, name: str) -> np.ndarray:
        """The values of one variable (read-only numpy array)."""
        if self._built is None:
            if name == "time" and self._time is not None:
                return self._time
            for table in (self._vars, self._tail):
                if name in table:
                    return table[name][1]
            if name in self._aux_names:
                return self._aux_vars()[name][1]
        return np.asarray(self._ds[name].values)

    def to_dataframe(self) -> Any:
        """The time series as a pandas DataFrame indexed by time [s]."""
        return self._ds.drop_vars(["step_end", "step_flag"]).to_dataframe()

    def to_netcdf(self, path: str | Path) -> Path:
        """Write NetCDF-4 (h5netcdf) atomically: a temporary file beside ``path``, then
        renamed, so an interrupted write never leaves a truncated file."""
        path = Path(path)
        ds = self._ds.copy()
        ds.attrs = {k: (_JSON + json.dumps(v) if isinstance(v, dict | list | tuple | bool)
                        else v) for k, v in ds.attrs.items()}
        with atomic_path(path) as tmp:
            ds.to_netcdf(tmp, engine="h5netcdf")
        return path

    # ---- metrics -----------------------------------------------------------------------
    def metrics(self) -> dict[str, Any]:
        """The standard metrics of this manoeuvre as the CLI's JSON dict (lengths over L_pp,
        angles in degrees, magnitudes, ``side``); an ``imo`` entry where a criterion applies."""
        kind = self._attrs.get("manoeuvre_kind", "custom")
        fn = METRICS_BY_KIND.get(kind)
        out = {} if fn is None else fn(self)
        if self._has("phi") and kind in ("turning_circle", "zigzag") and out:
            out.update(self.heel_metrics())
        if self._has("W_f"):
            out["plant"] = self.plant_summary()
        if self._has("ukc_m"):
            self._depth_metrics(out)
        return out

    @property
    def grounding(self) -> Grounding | None:
        """The run's :class:`~shipsim.grounding.Grounding` event (None: it did not ground)."""
        return Grounding.from_attrs(self._attrs)

    def _depth_metrics(self, out: dict[str, Any]) -> None:
        """Shallow water: ``min_ukc_m`` (the least under-keel clearance along the run [m]);
        a grounded run its ``grounded`` event and no verdict (nor reach)."""
        ukc = self["ukc_m"]
        out["min_ukc_m"] = float(np.nanmin(ukc)) if np.any(np.isfinite(ukc)) else None
        event = self.grounding
        if event is None:
            return
        out["grounded"] = event.as_json()
        for key in ("imo_stopping_pass", "imo_stopping_pass_20L"):
            out.pop(key, None)
        if "stopped" in out:
            out["reason"] = event.one_line()
        out["imo"] = {}
        out["imo_withheld"] = event.one_line()

    def heel_metrics(self) -> dict[str, float | None]:
        """Heel of a 4-DOF turning circle or zig-zag [deg]. Turning: ``steady_heel_deg``, the
        time mean over the last 360 deg of heading change (None if the run turned less than
        540 deg), and ``max_heel_deg``, the heel of largest magnitude; both signed positive
        outward of the turn, negative inward. Zig-zag: ``max_heel_deg``, the largest |phi|."""
        t, psi, phi = self._series("time", "psi", "phi")
        if self._attrs.get("manoeuvre_kind") != "turning_circle":
            return {"max_heel_deg": math.degrees(float(np.max(np.abs(phi))))}
        dpsi = psi - psi[0]
        sign = 1.0 if dpsi[int(np.argmax(np.abs(dpsi)))] > 0.0 else -1.0
        heel = -sign * phi  # a starboard turn heels outward to port (phi < 0)
        out: dict[str, float | None] = {
            "max_heel_deg": math.degrees(float(heel[int(np.argmax(np.abs(phi)))]))}
        f = sign * dpsi
        steady = None
        if f[-1] >= 3.0 * math.pi:
            w = f >= f[-1] - 2.0 * math.pi
            tw, hw = t[w], heel[w]
            steady = math.degrees(float(np.trapezoid(hw, tw) / (tw[-1] - tw[0])))
        out["steady_heel_deg"] = steady
        return out

    def plant_summary(self) -> dict[str, dict[str, float]]:
        """For a vessel with a propulsion plant: ``initial, min, max, final`` of the speed,
        shaft rate, engine speed [rpm], engine torque, thrust, propeller torque and fuel flow
        (keys as the CLI's ``plant`` object; SI except engine_rpm)."""
        series: dict[str, np.ndarray] = {
            "speed_mps": self["U"], "shaft_rps": self["n"], "engine_rpm": self["n_E"],
            "engine_torque_Nm": self["Q_E"], "thrust_N": self["T"],
            "propeller_torque_Nm": self["Q"], "fuel_flow_kg_s": self["W_f"]}
        out = {key: {"initial": float(x[0]), "min": float(np.min(x)), "max": float(np.max(x)),
                     "final": float(x[-1])} for key, x in series.items()}
        out["engine_rpm"] = {k: rps_to_rpm(x) for k, x in out["engine_rpm"].items()}  # 1/s -> rpm
        return out

    def plot(self, *, save: str | Path | None = None) -> Any:
        """Default figure for the manoeuvre (trajectory with hull outlines, time series or the
        zig-zag chart); returns the matplotlib Figure; ``save`` writes it atomically."""
        from shipsim.plotting import figures as plot

        kind = self._attrs.get("manoeuvre_kind")
        metrics = self.metrics() if kind == "turning_circle" else None
        return plot.plot_result(self._ds, metrics=metrics, save=save)

    def standard_metrics(self, *, over_ground: bool = False
                         ) -> mt.TurningMetrics | mt.ZigzagMetrics:
        """The SI metrics dataclass of a turning-circle or zig-zag result (what
        :meth:`metrics` and the IMO table are computed from), on the track through the water
        (the midship track less the drift of the uniform current since the start, which is
        the calm-water track), or with ``over_ground`` on the recorded track over ground."""
        a = self._attrs
        L, U0 = float(a["L_pp"]), float(a["U_0"])
        t, x, y, psi, u, v, r, delta = self._series("time", "x", "y", "psi", "u", "v", "r",
                                                     "delta")
        if not over_ground:
            x, y = self.water_track()
        kind = a.get("manoeuvre_kind")
        if kind == "turning_circle":
            fast = self._compiled_turning(L, U0, x, y)
            if fast is not None:
                return fast
            return mt.turning_metrics(t, x, y, psi, u, v, r, L=L, U0=U0, t0=float(t[0]))
        if kind == "zigzag":
            fast_zz = self._compiled_zigzag(x, y, delta)
            if fast_zz is not None:
                return fast_zz
            return mt.zigzag_metrics(t, psi, delta, t0=float(t[0]),
                                     rudder=float(a["manoeuvre_rudder"]),
                                     heading=float(a["manoeuvre_heading"]), x=x, y=y, L=L, r=r)
        raise ValueError(f"standard_metrics: not a turning circle or zig-zag ({kind!r})")

    def water_track(self) -> tuple[np.ndarray, np.ndarray]:
        """The midship track through the water [m]: x, y less the uniform current's drift
        V_c (t - t_0) along its direction (equal to x, y in calm water)."""
        a = self._attrs
        t, x, y = self._series("time", "x", "y")
        Vc = float(a.get("current_speed", 0.0))
        if Vc == 0.0:
            return x, y
        chi = float(a.get("current_direction", 0.0))
        dt = t - t[0]
        return x - Vc * math.cos(chi) * dt, y - Vc * math.sin(chi) * dt

    def _reducer_arrays(self, x: np.ndarray, y: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        """(t, states) for the compiled reducer: the engine's arrays (or a loaded result's,
        so a NetCDF round trip gives the same numbers), with the track ``x``, ``y`` [m]
        given (through the water or over ground)."""
        t, states = self._t_engine, self._states
        if t is None or states is None:  # a result read from NetCDF: its arrays, same path
            t = np.ascontiguousarray(self["time"], dtype=np.float64)
            states = np.zeros((t.size, len(STATE_FIELDS)))
            for name in ("u", "v", "r", "psi"):
                states[:, STATE_INDEX[name]] = self[name]
        else:
            states = np.array(states, dtype=np.float64)  # a copy: the track is replaced
        states[:, STATE_INDEX["x"]] = x
        states[:, STATE_INDEX["y"]] = y
        return t, states

    def _compiled_zigzag(self, x: np.ndarray, y: np.ndarray,
                         delta: np.ndarray) -> mt.ZigzagMetrics | None:
        """The zig-zag metrics from the compiled reducer (shipsim.metrics._reduce, the same
        interpolants and arc length as shipsim.metrics.standard, equal to rounding:
        tests/test_result.py) with the track ``x``, ``y`` [m] given; None where the Python
        path would refuse the run (it then says why: no second execute, a heading jump, a
        first leg against the rudder, fewer than 5 samples)."""
        from shipsim.metrics import _reduce as red

        a = self._attrs
        rudder, heading = float(a["manoeuvre_rudder"]), float(a["manoeuvre_heading"])
        t, states = self._reducer_arrays(x, y)
        if t.size < 5:
            return None
        out = np.empty(len(red.ZIGZAG))
        ex = np.empty(5)
        sign = red.zigzag_one(t, states, t.size, heading, out, ex)
        if sign == 0.0 or not math.isfinite(ex[1]):
            return None
        try:
            mt.check_zigzag_run(t, states[:, STATE_INDEX["psi"]], delta, float(ex[1]), sign,
                                rudder)
        except ValueError:
            return None
        vals = dict(zip((name for name, _, _ in red.ZIGZAG), out.tolist(), strict=True))
        return mt.ZigzagMetrics(side="starboard" if sign > 0.0 else "port", rudder=rudder,
                                heading=heading,
                                execute_times=tuple(e for e in ex.tolist() if math.isfinite(e)),
                                **vals)

    def _compiled_turning(self, L: float, U0: float, x: np.ndarray,
                          y: np.ndarray) -> mt.TurningMetrics | None:
        """The turning metrics from the compiled reducer (shipsim.metrics._reduce, the same
        interpolants as shipsim.metrics.standard, equal to rounding: tests/test_result.py) on
        the engine's arrays (or a loaded result's), with the track ``x``, ``y`` [m] given
        (through the water or over ground); None where a value is missing (the Python path
        then says which)."""
        from shipsim.metrics import _reduce as red

        t, states = self._reducer_arrays(x, y)
        out = np.empty(len(red.METRICS_BY_KIND[red.KIND_TURNING]))
        red.reduce_one(red.KIND_TURNING, t, states, L, U0, math.nan, out)
        vals = dict(zip((name for name, _, _ in red.TURNING), out[red.N_GENERIC:].tolist(),
                        strict=True))
        if not all(math.isfinite(x) for x in vals.values()):
            return None
        dpsi = states[:, STATE_INDEX["psi"]] - states[0, STATE_INDEX["psi"]]
        side: mt.Side = "starboard" if dpsi[int(np.argmax(np.abs(dpsi)))] > 0 else "port"
        return mt.TurningMetrics(side=side, **vals)

    def _series(self, *names: str) -> list[np.ndarray]:
        return [self[n] for n in names]


def _state_vars(states: np.ndarray, *, engine_state: str, shafts: int,
                thrusters: tuple[str, ...], roll: bool,
                azimuths: Mapping[str, float] | None) -> dict[str, _Var]:
    """The integrated states a run keeps (see :meth:`Result.from_raw`): W_f only for a
    plant, n_2 only for twin shafts, the thrusters' T_S<i> as T_S_<name>, the steerable
    azimuths' steering az_S<i> as the thrust direction ``azimuth_<name>``, phi and p only for
    a 4-DOF vessel."""
    data: dict[str, _Var] = {}
    thr = {f"T_S{i + 1}": f"T_S_{name}" for i, name in enumerate(thrusters)}
    steer = {f"az_S{i + 1}": name for i, name in enumerate(thrusters)
             if azimuths and name in azimuths}
    for i, (name, unit, doc) in enumerate(STATE_FIELDS):
        if ((name == "W_f" and engine_state != "W_f") or (name == "n_2" and shafts < 2)
                or (name.startswith("T_S") and name not in thr)
                or (name.startswith("az_S") and name not in steer)
                or (name in ("phi", "p") and not roll)):
            continue
        if name in steer and azimuths:
            data[f"azimuth_{steer[name]}"] = (
                "time", _readonly(azimuths[steer[name]] + states[:, i]),
                {"units": "rad", "long_name": f"thrust direction of the {steer[name]} "
                 "thruster from the bow, positive to starboard"})
            continue
        data[thr.get(name, name)] = ("time", states[:, i], {"units": unit, "long_name": doc})
    return data


def _derived_vars(states: np.ndarray, *, L: float,
                  gear_ratio: float | None) -> dict[str, _Var]:
    """Variables derived from the states: the engine speed n_E = k_g n of a plant, the speed
    U, the drift angle beta and the non-dimensional yaw rate r' = r L / U (0 at rest)."""
    tail: dict[str, _Var] = {}
    if gear_ratio is not None:
        tail["n_E"] = ("time", _readonly(gear_ratio * states[:, STATE_INDEX["n"]]),
                       {"units": "1/s", "long_name": "engine speed k_g n"})
    u, v, r = states[:, 0], states[:, 1], states[:, 2]
    U = np.hypot(u, v)
    with np.errstate(invalid="ignore", divide="ignore"):
        rp = np.where(U > 0, r * L / np.where(U > 0, U, 1.0), 0.0)
    tail["U"] = ("time", _readonly(U), {"units": "m/s",
                                        "long_name": "speed through the water"})
    tail["beta"] = ("time", _readonly(np.arctan2(-v, u)),
                    {"units": "rad", "long_name": "drift angle atan2(-v, u)"})
    tail["r_prime"] = ("time", _readonly(rp), {"units": "1", "long_name": "r L_pp / U"})
    return tail


def _order_vars(orders: np.ndarray, *, engine_state: str, shafts: int,
                thrusters: tuple[str, ...]) -> dict[str, _Var]:
    """The orders along the run: rudder, engine (fuel flow or propeller rate, by
    ``engine_state``), the second shaft's rate and each thruster's thrust."""
    tail: dict[str, _Var] = {}
    tail["delta_order"] = ("time", orders[:, 0], {"units": "rad",
                                                  "long_name": "rudder order"})
    if engine_state == "W_f":
        tail["W_f_order"] = ("time", orders[:, 1], {"units": "kg/s",
                                                    "long_name": "fuel-flow order"})
    else:
        tail["n_order"] = ("time", orders[:, 1], {"units": "1/s",
                                                  "long_name": "propeller-rate order"})
    if shafts >= 2:
        tail["n_2_order"] = ("time", orders[:, 2], {"units": "1/s", "long_name":
                                                    "second shaft's rate order"})
    for i, name in enumerate(thrusters):
        tail[f"T_S_{name}_order"] = ("time", orders[:, 3 + i],
                                     {"units": "N", "long_name": f"{name} thrust order"})
    return tail


def _step_vars(raw: Any, extra: dict[str, tuple[np.ndarray, str, str]] | None
               ) -> dict[str, _Var]:
    """The protocol step of each sample, each step's end time and flag, and the ``extra``
    variables (name -> (values, units, long_name))."""
    tail: dict[str, _Var] = {}
    tail["step"] = ("time", _readonly(raw.step), {"units": "1",
                                                  "long_name": "index of the protocol step"})
    tail["step_end"] = ("step_index", _readonly(raw.step_end),
                        {"units": "s", "long_name": "time the step ended"})
    tail["step_flag"] = ("step_index", _readonly(raw.step_flag),
                         {"units": "1", "long_name": "1 stop condition met, 2 time limit, "
                          "0 not reached"})
    for name, (values, unit, doc) in (extra or {}).items():
        tail[name] = ("time", _readonly(values), {"units": unit, "long_name": doc})
    return tail
