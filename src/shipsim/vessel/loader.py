"""Vessels: frozen dataclasses, and TOML files <-> Vessel with full validation.

A vessel file is data (see :mod:`shipsim.vessel.schema` and ``docs/vessel-format.md``). Loading
checks
everything at once and raises one :class:`VesselFileError` that lists every problem with the
file, the field, the value and the allowed range; unknown keys are reported with the nearest
valid name. Plausibility cross-checks (displacement against L_pp B d C_b, rudder area against
L_pp d, U_0 against the Froude number, n_max against the propeller tip speed) are warnings
(:class:`VesselWarning`) naming the implausible value, not errors.

Sign conventions: shipsim's is MMG's (:mod:`shipsim.engine.state`). Sources with other conventions
(beta-form MMG derivatives, Taylor expansions with pure derivatives or a positive rudder to
port, a separate surge divisor) are converted once, on loading, by
:mod:`shipsim.vessel.conventions`.

A file may hold ``[variants.NAME]`` tables of field overrides (same section layout); load one
with ``load_vessel("destroyer:as_intended")`` or ``load_vessel(path, variant="as_intended")``.
"""

from __future__ import annotations

import difflib
import functools
import hashlib
import tomllib
import warnings
from collections.abc import Mapping
from dataclasses import dataclass, field, replace
from importlib import resources
from pathlib import Path
from types import MappingProxyType
from typing import Any

from shipsim.errors import ShipsimError
from shipsim.vessel import conventions as conv
from shipsim.vessel import rules, schema
from shipsim.vessel import sections as sections_
from shipsim.vessel.sections import check_value as _check_value
from shipsim.vessel.sections import component_fields

__all__ = [
    "Component",
    "Vessel",
    "VesselFileError",
    "VesselWarning",
    "builtin_vessels",
    "load_vessel",
]


class VesselWarning(UserWarning):
    """A vessel file passed validation but a plausibility cross-check failed."""


class VesselFileError(ShipsimError, ValueError):
    """A vessel file is invalid. ``problems`` lists every problem found, one line each."""

    def __init__(self, path: str, problems: list[str]) -> None:
        self.path = path
        self.problems = tuple(problems)
        lines = "\n".join(f"  - {p}" for p in problems)
        super().__init__(f"{path}: {len(problems)} problem(s) in vessel file:\n{lines}")

    def one_line(self) -> str:
        """``path: problem; problem; ...`` (the CLI's one line; ``str()`` keeps one line per
        problem)."""
        n = len(self.problems)
        return (f"{self.path}: {n} problem{'s' if n != 1 else ''} in vessel file: "
                + "; ".join(" ".join(p.split()) for p in self.problems))


@dataclass(frozen=True)
class Component:
    """One force component: the model it uses and its parameters (SI, validated)."""

    model: str
    params: Mapping[str, float | str]

    def __getitem__(self, key: str) -> float:
        value = self.params[key]
        if not isinstance(value, float):
            raise TypeError(f"parameter {key!r} is not numeric")
        return value

    def get(self, key: str, default: float | None = None) -> float | None:
        value = self.params.get(key, default)
        return value if isinstance(value, float) or value is None else default

    def table(self, key: str) -> tuple[float, ...]:
        """A list-valued parameter (table column, series coefficients) as a tuple."""
        value = self.params[key]
        if not isinstance(value, tuple):
            raise TypeError(f"parameter {key!r} is not a list")
        return value

    def terms(self) -> Mapping[str, float]:
        """The term coefficients of a Taylor hull (term form, shipsim's convention)."""
        value = self.params["terms"]
        if not isinstance(value, Mapping):
            raise TypeError("this component has no term table")
        return value


@dataclass(frozen=True)
class Vessel:
    """A validated vessel: particulars, mass properties and its force components.

    All values SI. Build one with :func:`load_vessel`; do not construct by hand unless you
    validate the values yourself.
    """

    name: str
    title: str
    sources: str
    self_propelled: bool
    particulars: Mapping[str, float]
    mass: Mapping[str, float]
    hull: Component
    propeller: Component
    rudder: Component
    operating: Mapping[str, float]
    path: str
    sha256: str
    notes: str = ""
    warnings: tuple[str, ...] = field(default=())
    machinery: Component | None = None
    windage: Component | None = None
    roll: Component | None = None
    thrusters: tuple[tuple[str, Mapping[str, Any]], ...] = field(default=())
    variant: str = ""
    variants: tuple[str, ...] = field(default=())
    formulation: str = "standard"
    formulations: tuple[str, ...] = field(default=("standard",))
    default_formulation: str = "standard"
    telegraph: Mapping[str, float] = field(default_factory=lambda: MappingProxyType({}))
    source: str = field(default="", repr=False, compare=False)

    @functools.cached_property
    def capabilities(self) -> tuple[str, ...]:
        """What the vessel can do (components.registry.CAPABILITIES), from its variants;
        computed once per vessel (every field it reads is immutable), as a run asks for it
        several times."""
        from shipsim.components.binding import capabilities

        return capabilities(self)

    @functools.cached_property
    def references(self) -> tuple[str, ...]:
        """Keys (docs/references.md) of the works its models come from (computed once)."""
        from shipsim.components.binding import references

        return references(self)

    @property
    def models(self) -> dict[str, str]:
        """Component family -> the variant this vessel uses."""
        from shipsim.components.binding import models

        return models(self)

    def with_formulation(self, formulation: str | None) -> Vessel:
        """The same ship (file, variant) in another formulation (None: this one)."""
        if formulation is None or formulation == self.formulation:
            return self
        if not self.source:
            raise VesselFileError(self.path, [f"formulation {formulation!r}: this vessel was "
                                              "not loaded from a file"])
        return parse_vessel(self.source, path=self.path, variant=self.variant or None,
                            formulation=formulation)

    def telegraph_order(self, setting: str) -> float:
        """The signed engine order [1/s or kg/s] of a telegraph setting (astern negative)."""
        if setting not in self.telegraph:
            raise VesselFileError(self.path, [
                f"telegraph setting {setting!r}: not given for {self.name}; given: "
                f"{', '.join(self.telegraph) or 'none'}"])
        return self.telegraph[setting]

    @property
    def has_plant(self) -> bool:
        """True if a propulsion plant drives the shaft (fuel flow is the engine order)."""
        return self.machinery is not None

    @property
    def L_pp(self) -> float:
        """Length between perpendiculars [m]."""
        return self.particulars["L_pp"]

    @property
    def U_0(self) -> float:
        """Design approach speed [m/s]."""
        return self.operating["U_0"]

    def with_changes(self, section: str, **values: float) -> Vessel:
        """A copy with some numeric parameters of ``section`` ('hull', 'propeller', 'rudder',
        'particulars', 'mass', 'operating') replaced, range-checked against the schema; the
        copy's name gains ' (modified)' and its sha256 records the changes. For a Taylor hull,
        ``terms={"N_ur": -0.0024}`` replaces or adds term coefficients (term form, shipsim's
        sign convention: no source conversion is applied)."""
        comp_sections = {"hull": self.hull, "propeller": self.propeller, "rudder": self.rudder}
        if section in comp_sections:
            comp = comp_sections[section]
            base: dict[str, Any] = dict(comp.params)
            spec: Any = component_fields(section, {"model": comp.model, **base}, []) or ()
        elif section in ("particulars", "mass", "operating"):
            spec = schema.FIXED_SECTIONS[section]
            base = dict(getattr(self, section))
        else:
            raise ValueError(f"section {section!r}: expected one of hull, propeller, rudder, "
                             "particulars, mass, operating")
        fields = {f.name: f for f in spec}
        problems: list[str] = []
        for key, value in values.items():
            if key not in fields:
                near = difflib.get_close_matches(key, list(fields), n=1)
                problems.append(f"[{section}].{key}: unknown key"
                                + (f"; did you mean {near[0]!r}?" if near else ""))
                continue
            checked = _check_value(f"[{section}].{key}", fields[key], value, problems)
            if checked is not None and key == "terms":  # merged; shipsim's convention
                base[key] = MappingProxyType({**base.get(key, {}), **checked})
            elif checked is not None:
                base[key] = checked
        joined: dict[str, dict[str, Any]] = {
            "propeller": dict(self.propeller.params), "particulars": dict(self.particulars),
            "mass": dict(self.mass)}
        if section in joined:
            joined[section] = base
        if not problems:
            rules.check_conditional(joined, problems)
        if problems:
            raise VesselFileError(self.path, problems)
        tag = hashlib.sha256(repr(sorted(values.items())).encode()).hexdigest()[:16]
        new: dict[str, Any] = {"name": f"{self.name} (modified)",
                               "sha256": f"{self.sha256}+{section}:{tag}"}
        if section in comp_sections:
            new[section] = Component(model=comp_sections[section].model,
                                     params=MappingProxyType(base))
        else:
            new[section] = MappingProxyType(base)
        return replace(self, **new)

    def summary(self) -> dict[str, Any]:
        """A plain dict of every section, for printing and provenance (JSON-serialisable)."""
        return _plain({
            "name": self.name, "title": self.title, "sources": self.sources,
            "self_propelled": self.self_propelled, "file": self.path, "sha256": self.sha256,
            "particulars": dict(self.particulars), "mass": dict(self.mass),
            "hull": {"model": self.hull.model, **self.hull.params},
            "propeller": {"model": self.propeller.model, **self.propeller.params},
            "rudder": {"model": self.rudder.model, **self.rudder.params},
            "operating": dict(self.operating),
            **({"machinery": {"model": self.machinery.model, **self.machinery.params}}
               if self.machinery is not None else {}),
            **({"windage": {"model": self.windage.model, **self.windage.params}}
               if self.windage is not None else {}),
            **({"roll": {"model": self.roll.model, **self.roll.params}}
               if self.roll is not None else {}),
            **({"thrusters": {name: dict(t) for name, t in self.thrusters}}
               if self.thrusters else {}),
            "variant": self.variant, "variants": list(self.variants),
            "formulation": self.formulation, "formulations": list(self.formulations),
            "default_formulation": self.default_formulation,
            "telegraph": dict(self.telegraph), "capabilities": list(self.capabilities),
            "references": list(self.references),
        })


def _plain(obj: Any) -> Any:
    """Mappings to dicts and tuples to lists, recursively (JSON-friendly)."""
    if isinstance(obj, Mapping):
        return {str(k): _plain(v) for k, v in obj.items()}
    if isinstance(obj, tuple | list):
        return [_plain(v) for v in obj]
    return obj


_BUILTIN_PACKAGE = "shipsim.vessel.data"


def builtin_vessels() -> dict[str, str]:
    """Names of the built-in vessels -> their one-line titles."""
    out: dict[str, str] = {}
    for entry in sorted(resources.files(_BUILTIN_PACKAGE).iterdir(), key=lambda p: p.name):
        if entry.name.endswith(".toml"):
            data = tomllib.loads(entry.read_text(encoding="utf-8"))
            out[entry.name[:-5]] = str(data.get("vessel", {}).get("title", ""))
    return out


def builtin_names() -> tuple[str, ...]:
    """Names of the built-in vessels (without reading the files)."""
    return tuple(sorted(e.name[:-5] for e in resources.files(_BUILTIN_PACKAGE).iterdir()
                        if e.name.endswith(".toml")))


def load_vessel(name_or_path: str | Path, *, variant: str | None = None,
                formulation: str | None = None) -> Vessel:
    """Load a built-in vessel by name (``"kvlcc2"``) or a vessel file by path, and validate it.

    ``variant`` (or a ``name:variant`` suffix) applies the file's ``[variants.NAME]`` data
    overrides; ``formulation`` picks one of its formulations (default: the file's
    ``default_formulation``). Raises :class:`VesselFileError` listing every problem; emits
    :class:`VesselWarning` for failed plausibility checks. Unknown names list the built-in
    vessels. Parsed files are memoised by content (a Vessel is immutable).
    """
    key = str(name_or_path)
    if variant is None and ":" in key and not Path(key).exists():
        key, variant = key.rsplit(":", 1)
    text, label = _read_source(key)
    return parse_vessel(text, path=label, variant=variant, formulation=formulation)


def _read_source(name_or_path: str | Path) -> tuple[str, str]:
    p = Path(name_or_path)
    if p.suffix == ".toml" or p.exists():
        if not p.is_file():
            raise FileNotFoundError(f"{p}: vessel file not found")
        return p.read_text(encoding="utf-8"), str(p)
    return _read_builtin(str(name_or_path))


@functools.lru_cache(maxsize=32)
def _read_builtin(key: str) -> tuple[str, str]:
    """A built-in vessel file's text by name, read once per process (the package data does
    not change under a running interpreter)."""
    res = resources.files(_BUILTIN_PACKAGE).joinpath(f"{key}.toml")
    if "/" in key or not res.is_file():
        names = builtin_names()
        near = difflib.get_close_matches(key, list(names), n=1)
        hint = f" (did you mean {near[0]!r}?)" if near else ""
        raise KeyError(f"no built-in vessel {key!r}{hint}; built-in vessels: {', '.join(names)}; "
                       "or give the path of a .toml vessel file")
    return res.read_text(encoding="utf-8"), f"<builtin>/{key}.toml"


def parse_vessel(text: str, *, path: str, variant: str | None = None,
                 formulation: str | None = None) -> Vessel:
    """Parse and validate vessel-file text; ``path`` names it in messages; ``variant``
    selects one of its ``[variants.NAME]`` data overrides, ``formulation`` one of its
    formulations."""
    v = _parse_cached(text, path, variant, formulation)
    for msg in v.warnings:
        warnings.warn(f"{path}: {msg}", VesselWarning, stacklevel=3)
    return v


@functools.lru_cache(maxsize=64)
def _parse_cached(text: str, path: str, variant: str | None, formulation: str | None) -> Vessel:
    try:
        data = tomllib.loads(text)
    except tomllib.TOMLDecodeError as exc:
        raise VesselFileError(path, [f"not valid TOML: {exc}"]) from None
    problems: list[str] = []
    variants = _table_of_tables(data.pop(schema.VARIANTS_KEY, {}), schema.VARIANTS_KEY, problems)
    forms = _table_of_tables(data.pop(schema.FORMULATIONS_KEY, {}), schema.FORMULATIONS_KEY,
                             problems)
    vraw = data.get("vessel")
    vsec: dict[str, Any] = vraw if isinstance(vraw, dict) else {}
    base_form = str(vsec.get("formulation", "standard"))
    default_form = str(vsec.get("default_formulation", base_form))
    names = (base_form, *forms)
    if default_form not in names:
        problems.append(f"[vessel].default_formulation = {default_form!r}: not a formulation "
                        f"of this file; defined: {', '.join(names)}")
        default_form = base_form
    chosen = default_form if formulation is None else formulation
    if chosen not in names:
        near = difflib.get_close_matches(chosen, list(names), n=1)
        hint = f" (did you mean {near[0]!r}?)" if near else ""
        problems.append(f"formulation {chosen!r}: not defined for this vessel{hint}; "
                        f"defined: {', '.join(names)}")
    elif chosen != base_form:
        data = _apply_formulation(data, forms[chosen], chosen, problems)
    if variant is not None:
        data = _apply_variant(data, variants, variant, problems)
    sections = _check_sections(data, problems)
    rules.check_conditional(sections, problems)
    _note_beta_form(data.get("hull"), problems)
    if problems:
        raise VesselFileError(path, problems)
    _convert_conventions(sections)
    cross = rules.cross_checks(sections)
    v = sections["vessel"]
    mach = sections.get("machinery")
    return Vessel(
        name=v["name"] + (f":{variant}" if variant else ""), title=v["title"],
        sources=v["sources"], notes=v.get("notes", ""),
        self_propelled=v["self_propelled"],
        particulars=MappingProxyType(sections["particulars"]),
        mass=MappingProxyType(sections["mass"]),
        hull=_component(sections["hull"]), propeller=_component(sections["propeller"]),
        rudder=_component(sections["rudder"]),
        operating=MappingProxyType(sections["operating"]),
        path=path, sha256=hashlib.sha256(text.encode("utf-8")).hexdigest()
        + (f"+variant:{variant}" if variant else "")
        + (f"+formulation:{chosen}" if chosen != default_form else ""),
        warnings=tuple(cross), machinery=_component(mach) if mach is not None else None,
        windage=_component(sections["windage"]) if "windage" in sections else None,
        roll=_component(sections["roll"]) if "roll" in sections else None,
        thrusters=tuple((name, MappingProxyType(t))
                        for name, t in sections.get("thrusters", {}).items()),
        variant=variant or "", variants=tuple(variants),
        formulation=chosen, formulations=names, default_formulation=default_form,
        telegraph=MappingProxyType(_telegraph(sections.get("telegraph", {}))),
        source=text,
    )


def _table_of_tables(raw: Any, key: str, problems: list[str]) -> dict[str, dict[str, Any]]:
    if not isinstance(raw, dict) or not all(isinstance(v, dict) for v in raw.values()):
        problems.append(f"[{key}]: must be a table of named tables ([{key}.NAME])")
        return {}
    return raw


def _telegraph(sec: Mapping[str, float]) -> dict[str, float]:
    """Telegraph settings as signed engine orders (astern negative), in telegraph order."""
    return {k: (-sec[k] if k.endswith("astern") else sec[k])
            for k in schema.TELEGRAPH_ORDER if k in sec}


def _check_sections(data: dict[str, Any], problems: list[str]) -> dict[str, dict[str, Any]]:
    """Every section against its fields (component sections: the selected variants')."""
    valid = [*schema.FIXED_SECTIONS, *schema.COMPONENT_SECTIONS]
    sections_.check_unknown(data, valid, "", problems)
    out: dict[str, dict[str, Any]] = {}
    for sec in valid:
        raw = conv.beta_to_v_form(data.get(sec)) if sec == "hull" else data.get(sec)
        if raw is None and sec in schema.OPTIONAL_SECTIONS:
            continue
        if not isinstance(raw, dict):
            problems.append(f"[{sec}]: section missing" if raw is None
                            else f"[{sec}]: must be a table, got {type(raw).__name__}")
            continue
        if sec == "thrusters":
            out[sec] = _check_thrusters(raw, problems)
            continue
        if sec in schema.FIXED_SECTIONS:
            out[sec] = sections_.check_section(sec, raw, schema.FIXED_SECTIONS[sec], problems)
            continue
        fields = sections_.component_fields(sec, raw, problems)
        if fields is not None:
            out[sec] = sections_.check_section(sec, raw, fields, problems)
            main = schema.section_families(sec)[0]
            out[sec].setdefault("model", raw.get(main.selector))
    return out


def _apply_formulation(data: dict[str, Any], over: dict[str, Any], name: str,
                       problems: list[str]) -> dict[str, Any]:
    """The file's data with formulation ``name``: a section that names its ``model`` is
    replaced whole; otherwise its fields are merged, and a changed sub-model (inflow, lift,
    gear) replaces the fields of the one it changes (they belong to that model only); the
    vessel's notes say which were replaced, so nothing is dropped without a word."""
    out = dict(data)
    replaced: list[str] = []
    for sec, table in over.items():
        if sec == "notes":
            continue
        if sec == "propeller" and isinstance(table, dict) and _propeller_submodels(
                name, table, problems):
            pass
        elif sec not in schema.FORMULATION_SECTIONS or not isinstance(table, dict):
            problems.append(f"[formulations.{name}].{sec}: a formulation gives only "
                            f"{', '.join(schema.FORMULATION_SECTIONS)} tables and a "
                            "[propeller] table of its sub-models (inflow, side_force; the "
                            "propeller, machinery, windage and thrusters are the ship's, "
                            "shared by every formulation)")
            continue
        braw = data.get(sec)
        base: dict[str, Any] = braw if isinstance(braw, dict) else {}
        if "model" in table:
            out[sec] = dict(table)
            continue
        merged = {**base, **table}
        for fam in schema.section_families(sec)[1:]:
            old, new = base.get(fam.selector, fam.default), table.get(fam.selector)
            if new is None or new == old or old not in fam.variants:
                continue
            mine = {f.name for f in fam.variants[str(old)].fields}
            keep = {f.name for v in (fam.variants.get(str(new)),) if v for f in v.fields}
            gone = sorted(k for k in mine - keep - set(table) if k in merged)
            for key in gone:
                merged.pop(key)
            if gone:
                replaced.append(f"[{sec}] {fam.selector} {old!r} -> {new!r} replaces "
                                f"{', '.join(gone)}")
        out[sec] = merged
    notes = over.get("notes")
    text = " ".join(([notes] if isinstance(notes, str) else [])
                    + [f"({r})" for r in replaced])
    if text:
        vs = dict(out.get("vessel", {}))
        vs["notes"] = f"{vs.get('notes', '')} Formulation {name}: {text}".strip()
        out["vessel"] = vs
    return out


def _propeller_submodels(name: str, table: dict[str, Any], problems: list[str]) -> bool:
    """True if a formulation's [propeller] table changes only the propeller's sub-models
    (inflow, zero-drift side force) and their fields: the propeller itself is the ship's.
    Keys outside them are reported here."""
    subs = schema.section_families("propeller")[1:]
    allowed = {f.selector for f in subs} | {fld.name for f in subs
                                            for v in f.variants.values() for fld in v.fields}
    if not any(f.selector in table for f in subs):
        return False
    for key in sorted(set(table) - allowed):
        problems.append(f"[formulations.{name}.propeller].{key}: a formulation changes only "
                        f"the propeller's sub-models ({', '.join(f.selector for f in subs)}) "
                        "and their fields; the propeller itself is the ship's")
    return True


def _apply_variant(data: dict[str, Any], variants: dict[str, Any], name: str,
                   problems: list[str]) -> dict[str, Any]:
    """The file's data with the overrides of [variants.NAME] merged in (tables recursively).
    A data variant changes numbers only: it may not change a model, and a field it sets that
    the selected models do not take is reported like any unknown field."""
    if name not in variants:
        near = difflib.get_close_matches(name, list(variants), n=1)
        hint = f" (did you mean {near[0]!r}?)" if near else ""
        problems.append(f"variant {name!r}: not defined in this file{hint}; defined: "
                        f"{', '.join(variants) or 'none'}")
        return data

    def merge(base: Any, over: Any) -> Any:
        if isinstance(base, dict) and isinstance(over, dict):
            out = dict(base)
            for k, val in over.items():
                out[k] = merge(base.get(k), val)
            return out
        return over

    over = dict(variants[name])
    doc = over.pop("notes", None)
    for sec, table in over.items():
        if not isinstance(table, dict) or sec not in schema.COMPONENT_SECTIONS:
            continue
        for fam in schema.section_families(sec):
            base = data.get(sec, {})
            if fam.selector in table and table[fam.selector] != base.get(
                    fam.selector, fam.default):
                problems.append(f"[variants.{name}.{sec}].{fam.selector}: a data variant "
                                "changes numbers, not models; another model of the same "
                                "ship is a [formulations.NAME] table")
    merged: dict[str, Any] = merge(data, over)
    if isinstance(doc, str):
        merged.setdefault("vessel", {})
        merged["vessel"] = {**merged["vessel"],
                            "notes": f"{merged['vessel'].get('notes', '')} Variant {name}: {doc}"}
    return merged


def _component(sec: dict[str, Any]) -> Component:
    params: dict[str, Any] = {k: (MappingProxyType(v) if isinstance(v, dict) else v)
                              for k, v in sec.items() if k != "model"}
    return Component(model=sec["model"], params=MappingProxyType(params))


def _check_thrusters(raw: dict[str, Any], problems: list[str]) -> dict[str, dict[str, Any]]:
    """[thrusters.NAME] sub-tables, each against its kind's fields, at most MAX_THRUSTERS."""
    out: dict[str, dict[str, Any]] = {}
    if len(raw) > schema.MAX_THRUSTERS:
        problems.append(f"[thrusters]: {len(raw)} thrusters; at most {schema.MAX_THRUSTERS}")
    for name, sub in raw.items():
        if not isinstance(sub, dict):
            problems.append(f"[thrusters].{name}: expected a table [thrusters.{name}]")
            continue
        fields = sections_.component_fields("thrusters", sub, problems)
        if fields is not None:
            out[str(name)] = sections_.check_section(f"thrusters.{name}", sub, fields, problems)
    return out


def _note_beta_form(raw: Any, problems: list[str]) -> None:
    """Say which values were converted when a beta-form hull term is reported."""
    if not isinstance(raw, dict) or raw.get("variables") != "beta":
        return
    for i, p in enumerate(problems):
        for key in conv.ODD_IN_V:
            if p.startswith(f"[hull].{key} ="):
                problems[i] = (f"{p} (value after conversion from beta-form to v'-form; the "
                               f"file has {key} = {raw.get(key)!r})")


def _convert_conventions(sections: dict[str, dict[str, Any]]) -> None:
    hull = sections["hull"]
    if hull.get("model") in ("mmg", "harbour") and hull.get("variables") == "beta":
        hull["variables"] = "v"  # values were flipped by beta_to_v_form before validation
        hull["converted_from"] = "beta"
    if hull.get("model") == "taylor":
        conv.taylor_to_shipsim(hull)
    if hull.get("model") == "harbour" and hull.get("low_speed") == "crossflow-estimate":
        rules.estimate_low_speed(hull, sections["particulars"])


