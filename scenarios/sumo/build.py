"""Rebuild the SUMO scenarios of drive_irl from scratch with SUMO's own tools (netgenerate, netconvert,
randomTrips, duarouter). The outputs are checked in; run this only to change them:

    .venv/bin/python scenarios/sumo/build.py

Scenarios (each a folder with ``<name>.net.xml``, ``<name>.rou.xml``, ``<name>.sumocfg``, ``vtypes.add.xml``):

- ``motorway``: a three-lane motorway (120 km/h, 3.4 km) with a single-lane on-ramp that joins through a 250 m
  acceleration lane; 15 minutes of demand, about 2400 veh/h on the main line and 400 veh/h on the ramp.
  Cartesian coordinates (no projection).
- ``town``: a 5 x 5 grid of 100 m blocks with traffic lights at every inner junction, two lanes per direction
  at 50 km/h, 100 m access roads at the fringe; 10 minutes of random trips (randomTrips + duarouter, seed 42).
  Georeferenced (UTM zone 32N), so traces can be given in lon/lat.
- ``tiny_motorway`` / ``tiny_town``: the same networks (tiny_town: a 3 x 3 grid) with 60-90 s of demand, for tests.
- ``motorway_dense`` (transfer to new traffic, issue 7): the ``motorway`` network at 1.6x its demand (3840 veh/h
  on the main line, 640 veh/h on the ramp).
- ``motorway2`` (transfer to another network): a straight two-lane motorway (120 km/h, 2.5 km), 2400 veh/h.

Build only some of them with ``--only NAME[,NAME]`` (the others are left as they are).

Driver styles are SUMO vTypes in ``vtypes.add.xml`` (the same three in every scenario), in the spirit of the
highway-env experts: ``speedy`` (fast, short headway, eager to overtake), ``cautious`` (slow, long headway, gentle
accelerations, IDM) and ``keep-right`` (average speed, strong keep-right urge).
"""

from __future__ import annotations

import os
import random
import subprocess
import sys
import tempfile
import xml.etree.ElementTree as ET
from pathlib import Path

import sumo

HERE = Path(__file__).resolve().parent
SUMO_HOME = Path(sumo.SUMO_HOME)
BIN = SUMO_HOME / "bin"
ENV = dict(os.environ, SUMO_HOME=str(SUMO_HOME), PROJ_LIB=str(SUMO_HOME / "data" / "proj"))

VTYPES = """<?xml version="1.0" encoding="UTF-8"?>
<!-- drive_irl driver styles (see scenarios/sumo/build.py). -->
<additional xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/additional_file.xsd">
    <vType id="speedy" vClass="passenger" color="1,0,0" carFollowModel="Krauss" speedFactor="1.25" speedDev="0.05"
           tau="0.6" minGap="1.5" accel="3.5" decel="5.5" sigma="0.2"
           lcSpeedGain="3.0" lcKeepRight="0.2" lcAssertive="2.0" lcCooperative="0.3"/>
    <vType id="cautious" vClass="passenger" color="0,0,1" carFollowModel="IDM" speedFactor="0.85" speedDev="0.05"
           tau="2.2" minGap="4.0" accel="1.4" decel="3.0" sigma="0.3"
           lcSpeedGain="0.3" lcKeepRight="1.0" lcAssertive="0.7" lcCooperative="1.0"/>
    <vType id="keep-right" vClass="passenger" color="0,1,0" carFollowModel="Krauss" speedFactor="1.0" speedDev="0.05"
           tau="1.2" minGap="2.5" accel="2.6" decel="4.5" sigma="0.5"
           lcSpeedGain="0.1" lcKeepRight="30.0" lcAssertive="1.0" lcCooperative="1.0"/>
</additional>
"""
STYLES = ("speedy", "cautious", "keep-right")


def run(cmd: list[str]) -> None:
    print("+", " ".join(str(c) for c in cmd), flush=True)
    subprocess.run([str(c) for c in cmd], check=True, env=ENV)


def sumocfg(path: Path, net: str, routes: str, end: int, *, step: float = 1.0) -> None:
    path.write_text(f"""<?xml version="1.0" encoding="UTF-8"?>
<configuration xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/sumoConfiguration.xsd">
    <input>
        <net-file value="{net}"/>
        <route-files value="{routes}"/>
        <additional-files value="vtypes.add.xml"/>
    </input>
    <time>
        <begin value="0"/>
        <end value="{end}"/>
        <step-length value="{step}"/>
    </time>
    <processing>
        <collision.action value="warn"/>
        <collision.check-junctions value="true"/>
        <time-to-teleport value="120"/>
    </processing>
    <random_number>
        <seed value="42"/>
    </random_number>
    <report>
        <no-step-log value="true"/>
        <no-warnings value="true"/>
        <duration-log.disable value="true"/>
    </report>
</configuration>
""")


# ------------------------------------------------------------------------------------------------ motorway


def build_motorway(out: Path) -> None:
    out.mkdir(parents=True, exist_ok=True)
    (out / "vtypes.add.xml").write_text(VTYPES)
    with tempfile.TemporaryDirectory() as tmp:
        tmp = Path(tmp)
        (tmp / "m.nod.xml").write_text("""<nodes>
    <node id="west" x="0" y="0" type="priority"/>
    <node id="ramp_start" x="700" y="-150" type="priority"/>
    <node id="merge_start" x="1200" y="0" type="priority"/>
    <node id="merge_end" x="1450" y="0" type="zipper"/>
    <node id="east" x="3400" y="0" type="priority"/>
</nodes>
""")
        (tmp / "m.edg.xml").write_text("""<edges>
    <edge id="main_in" from="west" to="merge_start" numLanes="3" speed="33.33" priority="3" type="highway.motorway"/>
    <edge id="ramp" from="ramp_start" to="merge_start" numLanes="1" speed="22.22" priority="1" type="highway.motorway_link"/>
    <edge id="merge" from="merge_start" to="merge_end" numLanes="4" speed="33.33" priority="3" type="highway.motorway"/>
    <edge id="main_out" from="merge_end" to="east" numLanes="3" speed="33.33" priority="3" type="highway.motorway"/>
</edges>
""")
        (tmp / "m.con.xml").write_text("""<connections>
    <connection from="main_in" to="merge" fromLane="0" toLane="1"/>
    <connection from="main_in" to="merge" fromLane="1" toLane="2"/>
    <connection from="main_in" to="merge" fromLane="2" toLane="3"/>
    <connection from="ramp" to="merge" fromLane="0" toLane="0"/>
    <connection from="merge" to="main_out" fromLane="0" toLane="0"/>
    <connection from="merge" to="main_out" fromLane="1" toLane="0"/>
    <connection from="merge" to="main_out" fromLane="2" toLane="1"/>
    <connection from="merge" to="main_out" fromLane="3" toLane="2"/>
</connections>
""")
        run([BIN / "netconvert", "-n", tmp / "m.nod.xml", "-e", tmp / "m.edg.xml", "-x", tmp / "m.con.xml",
             "--no-turnarounds", "--output.original-names", "false", "-o", out / "motorway.net.xml"])

    def routes(path: Path, end: int, main_vph: float, ramp_vph: float) -> None:
        share = {"speedy": 0.34, "cautious": 0.33, "keep-right": 0.33}
        lines = ['<?xml version="1.0" encoding="UTF-8"?>', "<routes>",
                 '    <route id="through" edges="main_in merge main_out"/>',
                 '    <route id="onramp" edges="ramp merge main_out"/>']
        for style in STYLES:
            lines.append(f'    <flow id="{style}.main" type="{style}" route="through" begin="0" end="{end}" '
                         f'vehsPerHour="{main_vph * share[style]:.0f}" departLane="random" departSpeed="desired"/>')
            lines.append(f'    <flow id="{style}.ramp" type="{style}" route="onramp" begin="0" end="{end}" '
                         f'vehsPerHour="{ramp_vph * share[style]:.0f}" departLane="0" departSpeed="desired"/>')
        lines.append("</routes>")
        path.write_text("\n".join(lines) + "\n")

    routes(out / "motorway.rou.xml", 900, 2400, 400)
    sumocfg(out / "motorway.sumocfg", "motorway.net.xml", "motorway.rou.xml", 1100)


def motorway_routes(path: Path, end: int, main_vph: float, ramp_vph: float) -> None:
    """Flows of the three styles on the motorway network (the same shares as ``motorway``)."""
    share = {"speedy": 0.34, "cautious": 0.33, "keep-right": 0.33}
    lines = ['<?xml version="1.0" encoding="UTF-8"?>', "<routes>",
             '    <route id="through" edges="main_in merge main_out"/>',
             '    <route id="onramp" edges="ramp merge main_out"/>']
    for style in STYLES:
        lines.append(f'    <flow id="{style}.main" type="{style}" route="through" begin="0" end="{end}" '
                     f'vehsPerHour="{main_vph * share[style]:.0f}" departLane="random" departSpeed="desired"/>')
        lines.append(f'    <flow id="{style}.ramp" type="{style}" route="onramp" begin="0" end="{end}" '
                     f'vehsPerHour="{ramp_vph * share[style]:.0f}" departLane="0" departSpeed="desired"/>')
    lines.append("</routes>")
    path.write_text("\n".join(lines) + "\n")


def build_motorway_dense(src: Path, out: Path, factor: float = 1.6) -> None:
    """The motorway network at ``factor`` times its demand (new traffic for the transfer evaluation)."""
    out.mkdir(parents=True, exist_ok=True)
    (out / "vtypes.add.xml").write_text(VTYPES)
    (out / "motorway_dense.net.xml").write_bytes((src / "motorway.net.xml").read_bytes())
    motorway_routes(out / "motorway_dense.rou.xml", 900, 2400 * factor, 400 * factor)
    sumocfg(out / "motorway_dense.sumocfg", "motorway_dense.net.xml", "motorway_dense.rou.xml", 1100)


def build_motorway2(out: Path, vph: float = 2400) -> None:
    """A straight two-lane motorway, 2.5 km at 120 km/h (another network for the transfer evaluation)."""
    out.mkdir(parents=True, exist_ok=True)
    (out / "vtypes.add.xml").write_text(VTYPES)
    with tempfile.TemporaryDirectory() as tmp:
        tmp = Path(tmp)
        (tmp / "m.nod.xml").write_text("""<nodes>
    <node id="west" x="0" y="0" type="priority"/>
    <node id="east" x="2500" y="0" type="priority"/>
</nodes>
""")
        (tmp / "m.edg.xml").write_text("""<edges>
    <edge id="main" from="west" to="east" numLanes="2" speed="33.33" priority="3" type="highway.motorway"/>
</edges>
""")
        run([BIN / "netconvert", "-n", tmp / "m.nod.xml", "-e", tmp / "m.edg.xml", "--no-turnarounds",
             "--output.original-names", "false", "-o", out / "motorway2.net.xml"])
    share = {"speedy": 0.34, "cautious": 0.33, "keep-right": 0.33}
    lines = ['<?xml version="1.0" encoding="UTF-8"?>', "<routes>", '    <route id="through" edges="main"/>']
    for style in STYLES:
        lines.append(f'    <flow id="{style}.main" type="{style}" route="through" begin="0" end="900" '
                     f'vehsPerHour="{vph * share[style]:.0f}" departLane="random" departSpeed="desired"/>')
    lines.append("</routes>")
    (out / "motorway2.rou.xml").write_text("\n".join(lines) + "\n")
    sumocfg(out / "motorway2.sumocfg", "motorway2.net.xml", "motorway2.rou.xml", 1100)


def build_tiny_motorway(src: Path, out: Path) -> None:
    out.mkdir(parents=True, exist_ok=True)
    (out / "vtypes.add.xml").write_text(VTYPES)
    (out / "tiny_motorway.net.xml").write_bytes((src / "motorway.net.xml").read_bytes())
    lines = ['<?xml version="1.0" encoding="UTF-8"?>', "<routes>",
             '    <route id="through" edges="main_in merge main_out"/>',
             '    <route id="onramp" edges="ramp merge main_out"/>']
    for style in STYLES:
        lines.append(f'    <flow id="{style}.main" type="{style}" route="through" begin="0" end="40" number="6" '
                     f'departLane="random" departSpeed="desired"/>')
        lines.append(f'    <flow id="{style}.ramp" type="{style}" route="onramp" begin="0" end="40" number="1" '
                     f'departLane="0" departSpeed="desired"/>')
    lines.append("</routes>")
    (out / "tiny_motorway.rou.xml").write_text("\n".join(lines) + "\n")
    sumocfg(out / "tiny_motorway.sumocfg", "tiny_motorway.net.xml", "tiny_motorway.rou.xml", 150)


# ------------------------------------------------------------------------------------------------ town


def geo_grid(out_net: Path, n: int, length: float, lanes: int) -> None:
    """A georeferenced grid: netgenerate in x/y, then netconvert from plain XML whose nodes were moved to lon/lat."""
    import pyproj

    utm = pyproj.Transformer.from_crs("EPSG:32632", "EPSG:4326", always_xy=True)
    x0, y0 = 690000.0, 5335000.0  # somewhere in UTM zone 32N (southern Germany)
    with tempfile.TemporaryDirectory() as tmp:
        tmp = Path(tmp)
        run([BIN / "netgenerate", "--grid", "--grid.number", n, "--grid.length", length,
             "--grid.attach-length", length, "-L", lanes, "-S", 13.89, "-j", "traffic_light",
             "--tls.default-type", "static", "--no-turnarounds.tls", "-o", tmp / "g.net.xml"])
        run([BIN / "netconvert", "-s", tmp / "g.net.xml", "--plain-output-prefix", tmp / "g"])
        nodes = ET.parse(tmp / "g.nod.xml")
        for node in nodes.getroot().iter("node"):
            lon, lat = utm.transform(x0 + float(node.get("x")), y0 + float(node.get("y")))
            node.set("x", f"{lon:.8f}")
            node.set("y", f"{lat:.8f}")
        loc = nodes.getroot().find("location")
        if loc is not None:
            nodes.getroot().remove(loc)
        nodes.write(tmp / "geo.nod.xml")
        edges = ET.parse(tmp / "g.edg.xml")
        for e in edges.getroot().iter("edge"):
            e.attrib.pop("shape", None)  # straight edges: the shapes follow the moved nodes
        loc = edges.getroot().find("location")
        if loc is not None:
            edges.getroot().remove(loc)
        edges.write(tmp / "geo.edg.xml")
        args = [BIN / "netconvert", "-n", tmp / "geo.nod.xml", "-e", tmp / "geo.edg.xml",
                "-x", tmp / "g.con.xml", "--proj.utm", "--no-turnarounds.tls", "-o", out_net]
        if (tmp / "g.tll.xml").exists():
            args[7:7] = ["-i", tmp / "g.tll.xml"]
        run(args)


def town_demand(net: Path, out_rou: Path, end: int, period: float, seed: int) -> None:
    with tempfile.TemporaryDirectory() as tmp:
        tmp = Path(tmp)
        run([sys.executable, SUMO_HOME / "tools" / "randomTrips.py", "-n", net, "-b", 0, "-e", end, "-p", period,
             "--seed", seed, "--fringe-factor", 10, "--min-distance", 250, "--validate", "-o", tmp / "trips.xml"])
        trips = ET.parse(tmp / "trips.xml")
        rng = random.Random(seed)
        for trip in trips.getroot().iter("trip"):
            trip.set("type", rng.choice(STYLES))
            trip.set("departLane", "best")
            trip.set("departSpeed", "max")
        trips.write(tmp / "typed.xml")
        (tmp / "vtypes.add.xml").write_text(VTYPES)
        run([BIN / "duarouter", "-n", net, "-r", tmp / "typed.xml", "--additional-files", tmp / "vtypes.add.xml",
             "--seed", seed, "--no-step-log", "--write-trips.geo", "false", "--vtype-output", os.devnull,
             "-o", tmp / "routes.xml"])
        root = ET.parse(tmp / "routes.xml").getroot()
        for vt in list(root.iter("vType")):  # the types live in vtypes.add.xml
            root.remove(vt)
        ET.ElementTree(root).write(out_rou, encoding="UTF-8", xml_declaration=True)


def build_town(out: Path, name: str, n: int, end: int, period: float) -> None:
    out.mkdir(parents=True, exist_ok=True)
    (out / "vtypes.add.xml").write_text(VTYPES)
    geo_grid(out / f"{name}.net.xml", n, 100.0, 2)
    town_demand(out / f"{name}.net.xml", out / f"{name}.rou.xml", end, period, 42)
    sumocfg(out / f"{name}.sumocfg", f"{name}.net.xml", f"{name}.rou.xml", end + 400)


BUILDERS = {
    "motorway": lambda: build_motorway(HERE / "motorway"),
    "tiny_motorway": lambda: build_tiny_motorway(HERE / "motorway", HERE / "tiny_motorway"),
    "town": lambda: build_town(HERE / "town", "town", 5, 600, 2.0),
    "tiny_town": lambda: build_town(HERE / "tiny_town", "tiny_town", 3, 60, 4.0),
    "motorway_dense": lambda: build_motorway_dense(HERE / "motorway", HERE / "motorway_dense"),
    "motorway2": lambda: build_motorway2(HERE / "motorway2"),
}


if __name__ == "__main__":
    import argparse

    ap = argparse.ArgumentParser(description="rebuild drive_irl's SUMO scenarios")
    ap.add_argument("--only", default=None, help=f"comma-separated subset of {list(BUILDERS)}")
    names = [n for n in (ap.parse_args().only or ",".join(BUILDERS)).split(",") if n]
    bad = [n for n in names if n not in BUILDERS]
    if bad:
        sys.exit(f"build.py: unknown scenario(s) {bad}; known: {list(BUILDERS)}")
    for n in names:
        BUILDERS[n]()
