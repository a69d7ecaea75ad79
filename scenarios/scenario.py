"""The Scenario dataclass: which SUMO files, which ego route, how much traffic, how long."""

from __future__ import annotations

import tomllib
from collections.abc import Mapping
from dataclasses import dataclass, field, replace
from pathlib import Path
from typing import Any

from hierarchy.validation import is_finite_number, reject_unknown_keys, require_finite
from scenarios.errors import ScenarioError
from scenarios.road import parse_xml

SCENARIO_DIR = Path(__file__).resolve().parent


def check_density(density: object, where: str = "") -> None:
    """Reject a traffic density that is not a finite number >= 0 veh/h/lane, naming it."""
    if not is_finite_number(density, 0.0, strict=False):
        prefix = f"{where}: " if where else ""
        raise ScenarioError(f"{prefix}density must be a finite number >= 0 veh/h/lane, got {density!r}")


@dataclass(frozen=True)
class VehicleType:
    """A SUMO vehicle type of the background traffic and its share of the demand."""

    id: str
    share: float
    vclass: str = "passenger"
    length_m: float = 4.5
    width_m: float = 1.8
    max_speed_mps: float = 36.0
    accel_mps2: float = 2.6
    decel_mps2: float = 4.5
    sigma: float = 0.5
    speed_factor_dev: float = 0.1
    car_follow_model: str = "Krauss"
    min_gap_m: float = 2.5
    tau_s: float = 1.0


DEFAULT_TRAFFIC_MIX = (
    VehicleType("car_krauss", share=0.5),
    VehicleType("car_idm", share=0.3, car_follow_model="IDM", accel_mps2=2.0, decel_mps2=3.0,
                sigma=0.2, speed_factor_dev=0.15, tau_s=1.2),
    VehicleType("truck", share=0.2, vclass="truck", length_m=12.0, width_m=2.5, max_speed_mps=25.0,
                accel_mps2=1.0, decel_mps2=4.0, sigma=0.3, speed_factor_dev=0.05, min_gap_m=3.0),
)


@dataclass(frozen=True)
class Flow:
    """Traffic entering at ``origin`` and leaving at ``destination``; ``share`` of the origin's demand."""

    origin: str
    destination: str
    share: float = 1.0


@dataclass(frozen=True)
class Scenario:
    """A SUMO scenario and the ego's part in it.

    Traffic comes either from ``route_files`` (the user's own) or is generated per
    episode from the run seed and ``density_veh_h_lane`` (per lane entering the net): from
    ``flows``, or with ``random_trips`` from SUMO's randomTrips between the net's edges at its
    fringe. The ego's route is ``ego_route`` or, when that is empty, planned from
    ``ego_origin`` to ``ego_destination``.
    """

    name: str
    net_file: Path
    flows: tuple[Flow, ...] = ()
    route_files: tuple[Path, ...] = ()
    additional_files: tuple[Path, ...] = ()
    ego_route: tuple[str, ...] = ()
    ego_origin: str = ""
    ego_destination: str = ""
    ego_depart_lane: int = 1
    ego_depart_pos_m: float = 100.0
    ego_depart_speed_mps: float = 20.0
    warmup_s: float = 60.0
    duration_s: float = 120.0
    density_veh_h_lane: float = 600.0
    vehicle_types: tuple[VehicleType, ...] = field(default=DEFAULT_TRAFFIC_MIX)
    random_trips: bool = False

    def __post_init__(self) -> None:
        check_density(self.density_veh_h_lane, where=f"scenario '{self.name}'")
        require_finite(self, ("warmup_s", "duration_s", "ego_depart_pos_m", "ego_depart_speed_mps"), strict=False,
                       error=ScenarioError, where=f"scenario '{self.name}'")
        if self.duration_s <= 0:
            raise ScenarioError(f"scenario '{self.name}': duration_s must be > 0, got {self.duration_s!r}")
        if self.ego_depart_lane < 0:
            raise ScenarioError(f"scenario '{self.name}': ego_depart_lane must be >= 0, got {self.ego_depart_lane}")
        for flow in self.flows:
            if not flow.share > 0:
                raise ScenarioError(f"scenario '{self.name}': flow {flow.origin}->{flow.destination} "
                                    f"has share {flow.share}, must be > 0")
        if self.vehicle_types and not all(v.share > 0 for v in self.vehicle_types):
            raise ScenarioError(f"scenario '{self.name}': every vehicle type share must be > 0")

    def with_options(self, **changes: Any) -> Scenario:
        """A copy with some fields changed (validated again)."""
        reject_unknown_keys(changes, Scenario, noun="field", where=f"scenario '{self.name}'", error=ScenarioError)
        return replace(self, **changes)

    def validate_files(self) -> None:
        """Check every file exists and is XML of the right kind, before SUMO is started."""
        parse_xml(self.net_file, "net")
        for path in self.route_files:
            root = parse_xml(path, "route")
            if root.tag != "routes":
                raise ScenarioError(f"route file {path} has root <{root.tag}>, expected <routes>")
        for path in self.additional_files:
            parse_xml(path, "additional")
        if not self.route_files and not self.flows and not self.random_trips:
            raise ScenarioError(f"scenario '{self.name}' has neither route_files, flows nor random_trips: no traffic")
        if self.flows and self.random_trips:
            raise ScenarioError(f"scenario '{self.name}' has both flows and random_trips: choose one")


def _builtin(name: str) -> Scenario:
    net = SCENARIO_DIR / name.split("-")[0] / f"{name.split('-')[0]}.net.xml"
    highway_flows = (
        Flow("main_in", "main_out", 0.85),
        Flow("main_in", "offramp", 0.15),
        Flow("onramp", "main_out", 1.0),
    )
    approaches = ("north", "east", "south", "west")
    turns = tuple(Flow(f"{a}_in", f"{b}_out") for a in approaches for b in approaches if a != b)
    table = {
        "highway": Scenario("highway", net, highway_flows, ego_origin="main_in", ego_destination="main_out"),
        "highway-exit": Scenario("highway-exit", net, highway_flows, ego_origin="main_in", ego_destination="offramp"),
        "intersection": Scenario("intersection", net, turns, ego_origin="west_in", ego_destination="north_out",
                                 ego_depart_lane=1, ego_depart_pos_m=20.0, ego_depart_speed_mps=10.0,
                                 warmup_s=90.0, duration_s=150.0, density_veh_h_lane=300.0),
        "town": Scenario("town", net, ego_origin="w1_j10", ego_destination="random", random_trips=True,
                         ego_depart_lane=0, ego_depart_pos_m=20.0, ego_depart_speed_mps=8.0,
                         warmup_s=120.0, duration_s=180.0, density_veh_h_lane=100.0),
    }
    return table[name]


BUILTIN_SCENARIOS = ("highway", "highway-exit", "intersection", "town")


def load_scenario(name_or_path: str | Path, **overrides: Any) -> Scenario:
    """A built-in scenario by name, or a user's scenario from a ``.toml`` or ``.sumocfg`` file."""
    text = str(name_or_path)
    if text in BUILTIN_SCENARIOS:
        scenario = _builtin(text)
    else:
        path = Path(text)
        if path.suffix == ".toml":
            scenario = _from_toml(path)
        elif path.suffix == ".sumocfg":
            scenario = _from_sumocfg(path)
        else:
            raise ScenarioError(
                f"unknown scenario '{text}': use one of {', '.join(BUILTIN_SCENARIOS)}, "
                "or a path to a .toml or .sumocfg file")
    return scenario.with_options(**overrides) if overrides else scenario


def _from_sumocfg(path: Path) -> Scenario:
    root = parse_xml(path, "sumocfg")
    if root.tag != "configuration":
        raise ScenarioError(f"sumocfg file {path} has root <{root.tag}>, expected <configuration>")

    def values(option: str) -> tuple[Path, ...]:
        node = root.find(f".//{option}")
        if node is None or not node.get("value"):
            return ()
        return tuple((path.parent / v.strip()).resolve() for v in node.get("value").split(",") if v.strip())

    nets = values("net-file")
    if not nets:
        raise ScenarioError(f"sumocfg file {path} names no <net-file>")
    return Scenario(path.stem, nets[0], route_files=values("route-files"), additional_files=values("additional-files"))


_TOML_PATH_FIELDS = {"net_file", "route_files", "additional_files"}


def _from_toml(path: Path) -> Scenario:
    if not path.is_file():
        raise ScenarioError(f"scenario file not found: {path}")
    try:
        data: dict[str, Any] = tomllib.loads(path.read_text())
    except tomllib.TOMLDecodeError as err:
        raise ScenarioError(f"scenario file {path} is not valid TOML: {err}") from err
    reject_unknown_keys(data, Scenario, where=f"scenario file {path}", error=ScenarioError)
    if "net_file" not in data:
        raise ScenarioError(f"scenario file {path}: missing key 'net_file'")
    kwargs: dict[str, Any] = {"name": data.pop("name", path.stem)}
    for key, value in data.items():
        if key in _TOML_PATH_FIELDS:
            items = [value] if key == "net_file" else value
            resolved = tuple((path.parent / v).resolve() for v in items)
            kwargs[key] = resolved[0] if key == "net_file" else resolved
        elif key == "flows":
            kwargs[key] = tuple(_record(Flow, f, path, "flows") for f in value)
        elif key == "vehicle_types":
            kwargs[key] = tuple(_record(VehicleType, v, path, "vehicle_types") for v in value)
        elif key == "ego_route":
            kwargs[key] = tuple(value)
        else:
            kwargs[key] = value
    return Scenario(**kwargs)


def _record(cls: type, value: Mapping[str, Any], path: Path, where: str) -> Any:
    reject_unknown_keys(value, cls, where=f"scenario file {path}: {where} entry", error=ScenarioError)
    try:
        return cls(**value)
    except TypeError as err:
        raise ScenarioError(f"scenario file {path}: bad {where} entry {dict(value)}: {err}") from err
