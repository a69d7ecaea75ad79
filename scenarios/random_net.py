"""A random town to test a policy on a net it never saw: netgenerate's random network, random-trip traffic, a ``.toml``.

``generate_random_net("out/", RandomNetConfig(seed=3))`` writes ``out/<name>.net.xml`` and
``out/<name>.toml`` (``scenarios.net_scenario``). The net's junctions are of one kind or, with
``junctions="mixed"``, signals where the roads meeting are busiest (netgenerate's TLS guess) and
priority junctions elsewhere; the same seed gives the same net. Nothing is left in ``out`` when
an error stops the build.
"""

from __future__ import annotations

import subprocess
import tempfile
from dataclasses import dataclass
from pathlib import Path

from scenarios.binaries import sumo_binary
from scenarios.errors import ScenarioError
from scenarios.net_scenario import install, scenario_toml

JUNCTION_KINDS = ("mixed", "priority", "right_before_left", "traffic_light", "allway_stop")


@dataclass(frozen=True)
class RandomNetConfig:
    """What netgenerate draws: the net's size, its roads and its junctions."""

    seed: int = 0
    iterations: int = 40  # netgenerate's growth steps: about one junction or dead end each
    min_edge_m: float = 80.0
    max_edge_m: float = 200.0
    min_angle_deg: float = 60.0  # between roads meeting at a junction (netgenerate's default, 45, makes 135-degree turns)
    junction_radius_m: float = 6.0  # of the turns' inner kerb (netconvert's default, 4, kinks the sharp ones)
    max_lanes: int = 2  # each road has 1 to max_lanes lanes
    speed_mps: float = 13.89
    junctions: str = "mixed"
    signal_threshold_mps: float = 75.0  # "mixed": a signal where the entering lanes' speed limits add up to this

    def __post_init__(self) -> None:
        if self.junctions not in JUNCTION_KINDS:
            raise ScenarioError(f"RandomNetConfig.junctions: unknown kind '{self.junctions}': use "
                                f"{', '.join(JUNCTION_KINDS)}")
        if self.iterations < 2 or self.max_lanes < 1:
            raise ScenarioError(f"RandomNetConfig: need iterations >= 2 and max_lanes >= 1, got {self.iterations} "
                                f"and {self.max_lanes}")
        if not 0.0 < self.min_edge_m <= self.max_edge_m or not self.speed_mps > 0.0:
            raise ScenarioError(f"RandomNetConfig: need 0 < min_edge_m <= max_edge_m and speed_mps > 0, got "
                                f"{self.min_edge_m}, {self.max_edge_m}, {self.speed_mps}")

    def netgenerate_options(self) -> list[str]:
        options = ["--rand", "--seed", str(self.seed), "--rand.iterations", str(self.iterations),
                   "--rand.min-distance", str(self.min_edge_m), "--rand.max-distance", str(self.max_edge_m),
                   "--rand.min-angle", str(self.min_angle_deg), "--default.junctions.radius", str(self.junction_radius_m),
                   "--default.lanenumber", str(self.max_lanes), "--random-lanenumber", "--random-priority",
                   "--default.speed", str(self.speed_mps), "--no-turnarounds", "true", "--junctions.join", "true",
                   "--no-warnings", "true"]
        if self.junctions == "mixed":
            return options + ["--tls.guess", "--tls.guess.threshold", str(self.signal_threshold_mps)]
        return options + ["--default-junction-type", self.junctions]


def generate_random_net(out_dir: Path | str, config: RandomNetConfig = RandomNetConfig(), name: str | None = None,
                        density_veh_h_lane: float = 100.0, duration_s: float = 300.0) -> Path:
    """Build a random net and its scenario into ``out_dir``; returns the ``.toml`` (see the module docstring)."""
    out_dir = Path(out_dir)
    name = name or f"random-{config.junctions}-{config.seed}"
    with tempfile.TemporaryDirectory(prefix="drivestack-net-") as tmp:
        net_file = Path(tmp) / f"{name}.net.xml"
        done = subprocess.run([str(sumo_binary("netgenerate")), *config.netgenerate_options(),
                               "--output-file", str(net_file)], capture_output=True, text=True)
        if done.returncode != 0 or not net_file.is_file():
            raise ScenarioError(f"netgenerate could not build a random net ({config}):\n"
                                f"{(done.stderr or done.stdout).strip()}")
        toml = scenario_toml(net_file, name, density_veh_h_lane, duration_s,
                             f"drivestack generate-net from {config}")
        return install(net_file, toml, out_dir, name)
