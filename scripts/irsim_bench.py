#!/usr/bin/env python3
"""IR-SIM 2.12 stepping bugsim's default scene: the peer of `bugsim bench`.

Run from anywhere: `python3 scripts/irsim_bench.py`; `cargo xtask
bench-peers` runs it beside bugsim and prints the ratios. It

1. makes a venv under target/peers/irsim and installs ir-sim 2.12.0 into it
   (once; later runs reuse it), then runs itself inside it (`--install-only`
   stops there, so a caller can tell a failed install from a failed timing);
2. builds the patent's default scene for IR-SIM twice, from maps/default.png
   (640 x 400, one unit a pixel, y up): once with the map's black pixels as
   polygon obstacles (the PNG split into axis-aligned rectangles, read from
   the picture, not copied from xtask/src/maps.rs), once as IR-SIM's own grid
   map (the world's `obstacle_map` key); in both a diff-drive robot with
   bugsim's 30 x 24 body carries a 180-beam 180 deg lidar of range 150;
3. times `env.step` headless (no figure, no window: `headless=True`): the
   robot drives a circle of radius 40 round (120, 240) next to the block
   in front of the default start, one unit a step, so it moves, collides
   with nothing and its lidar, cast every step, sees obstacles; each scene
   is reset and stepped `--steps` times per repetition, and the figure is the
   median steps/s of `--runs` repetitions;
4. checks that the robot did not collide and that both scenes' last scans
   agree, so the two timings are of the same, sensible scene.

`--json` prints one JSON object (what the xtask reads) instead of lines.
"""

from __future__ import annotations

import argparse
import contextlib
import io
import json
import os
import statistics
import subprocess
import sys
import time
import venv
from pathlib import Path

PACKAGE = "ir-sim"
VERSION = "2.12.0"
ROOT = Path(__file__).resolve().parent.parent
VENV = ROOT / "target" / "peers" / "irsim"
MAP = ROOT / "maps" / "default.png"
# bugsim's defaults (crates/bug-core/src/params/table.rs): body, sensor.
CAR_LENGTH, CAR_WIDTH = 30.0, 24.0
RANGE, BEAMS = 150.0, 180
START = (120.0, 200.0, 0.0)  # the default scenario's start, heading 0
# One unit a step at step_time 0.1: 10 units/s; 0.25 rad/s is a circle of
# radius 40, whose body stays 11 units clear of the block at x = 190.
ACTION = [10.0, 0.25]
STEP_TIME = 0.1


def venv_python() -> Path:
    return VENV / "bin" / "python"


def inside_venv() -> bool:
    return Path(sys.prefix).resolve() == VENV.resolve()


def ensure_venv() -> None:
    """Creates the venv and installs IR-SIM unless it is there already."""
    if not venv_python().exists():
        print(f"creating {VENV.relative_to(ROOT)}", file=sys.stderr, flush=True)
        venv.EnvBuilder(with_pip=True).create(VENV)
    probe = subprocess.run(
        [str(venv_python()), "-c", f"import importlib.metadata as m; print(m.version('{PACKAGE}'))"],
        capture_output=True,
        text=True,
    )
    if probe.returncode != 0 or probe.stdout.strip() != VERSION:
        print(f"installing {PACKAGE}=={VERSION} into {VENV.relative_to(ROOT)}", file=sys.stderr, flush=True)
        done = subprocess.run([str(venv_python()), "-m", "pip", "install", "--quiet", f"{PACKAGE}=={VERSION}"])
        if done.returncode != 0:
            sys.exit(f"pip install {PACKAGE}=={VERSION} into {VENV.relative_to(ROOT)} failed")


def rectangles(occupied):
    """Splits an occupancy array (row y, column x, y up) into disjoint
    axis-aligned rectangles (x0, x1, y0, y1), half-open: greedy, each grown
    right along its first row, then up while whole rows stay occupied."""
    import numpy as np

    height, width = occupied.shape
    taken = np.zeros_like(occupied)
    found = []
    for y in range(height):
        for x in range(width):
            if not occupied[y, x] or taken[y, x]:
                continue
            x1 = x
            while x1 < width and occupied[y, x1] and not taken[y, x1]:
                x1 += 1
            y1 = y + 1
            while y1 < height and occupied[y1, x:x1].all() and not taken[y1, x:x1].any():
                y1 += 1
            taken[y:y1, x:x1] = True
            found.append((x, x1, y, y1))
    return found


def scenes() -> dict[str, dict]:
    """The two IR-SIM worlds of the default scene, as parsed YAML."""
    import numpy as np
    from PIL import Image

    image = np.asarray(Image.open(MAP).convert("L"))
    height, width = image.shape
    # Image row 0 is the top; world y = 0 is the bottom.
    occupied = np.flipud(image < 128)
    robot = {
        "kinematics": {"name": "diff"},
        "shape": {"name": "rectangle", "length": CAR_LENGTH, "width": CAR_WIDTH},
        "state": list(START),
        # Limits wide enough that ACTION is applied as given.
        "vel_max": [20.0, 2.0],
        "vel_min": [-20.0, -2.0],
        "acce": [1000.0, 1000.0],
        "sensors": [
            {"name": "lidar2d", "range_min": 0.0, "range_max": RANGE, "angle_range": 3.141592653589793, "number": BEAMS}
        ],
    }
    world = {"width": width, "height": height, "step_time": STEP_TIME, "collision_mode": "stop"}
    polygons = [
        {"shape": {"name": "polygon", "vertices": [[x0, y0], [x1, y0], [x1, y1], [x0, y1]]}, "state": [0, 0, 0]}
        for x0, x1, y0, y1 in rectangles(occupied)
    ]
    return {
        "polygons": {"world": world, "robot": [robot], "obstacle": polygons},
        "grid": {"world": {**world, "obstacle_map": str(MAP)}, "robot": [robot]},
    }


def make_env(name: str, scene: dict):
    """An IR-SIM environment of `scene`, headless, from a YAML file under the venv."""
    import yaml

    with contextlib.redirect_stdout(io.StringIO()):
        # IR-SIM picks a matplotlib backend at import and prints each one it
        # cannot load; headless runs need none of them.
        import irsim

    path = VENV / f"scene_{name}.yaml"
    path.write_text(yaml.safe_dump(scene), encoding="utf-8")
    return irsim.make(str(path), headless=True, log_level="WARNING")


def time_scene(env, steps: int, runs: int) -> tuple[float, list[float]]:
    """Median steps/s of `runs` repetitions of `steps` steps from the reset scene."""
    rates = []
    for _ in range(runs):
        env.reset()
        t0 = time.perf_counter()
        for _ in range(steps):
            env.step(ACTION)
        rates.append(steps / (time.perf_counter() - t0))
    return statistics.median(rates), rates


def bench(args: argparse.Namespace) -> None:
    import numpy as np

    with contextlib.redirect_stdout(io.StringIO()):
        import irsim
    report = {"package": PACKAGE, "version": irsim.__version__, "steps": args.steps, "runs": args.runs, "scenes": {}}
    last_scans = {}
    for name, scene in scenes().items():
        env = make_env(name, scene)
        median, rates = time_scene(env, args.steps, args.runs)
        robot = env.robot
        if robot.collision:
            sys.exit(f"IR-SIM scene '{name}': the robot collided; the timed scene is not the intended one")
        scan = np.asarray(robot.lidar.range_data, dtype=float)
        hits = int(np.sum(scan < RANGE))
        if hits == 0:
            sys.exit(f"IR-SIM scene '{name}': the lidar saw no obstacle; the timed scene is not the intended one")
        last_scans[name] = scan
        report["scenes"][name] = {
            "steps_per_s": median,
            "rates": rates,
            "obstacles": len(scene.get("obstacle") or []),
            "beams_hitting": hits,
        }
    # The grid is the polygons rasterised at one unit a cell, so the scans
    # differ by at most a cell's diagonal where both hit.
    gap = float(np.max(np.abs(last_scans["polygons"] - last_scans["grid"])))
    if gap > 1.5:
        sys.exit(f"IR-SIM's polygon and grid scenes scan differently (largest gap {gap:.2f}): check the map")
    report["scan_gap"] = gap
    if args.json:
        print(json.dumps(report))
        return
    print(f"IR-SIM {report['version']}, {args.steps} steps a repetition, median of {args.runs}")
    for name, s in report["scenes"].items():
        print(f"  {name:<9} {s['steps_per_s']:10.1f} steps/s  ({s['beams_hitting']} of {BEAMS} beams hit at the end)")
    print(f"  largest difference between the two scenes' last scans: {gap:.3f}")


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--runs", type=int, default=7, help="timed repetitions per scene (median; at least 5)")
    parser.add_argument("--steps", type=int, default=400, help="steps per repetition (at least 300)")
    parser.add_argument("--json", action="store_true", help="print one JSON object")
    parser.add_argument("--install-only", action="store_true", help="make the venv and install IR-SIM, then stop")
    args = parser.parse_args()
    if args.runs < 5:
        parser.error("--runs must be at least 5")
    if args.steps < 300:
        parser.error("--steps must be at least 300")
    if not inside_venv():
        ensure_venv()
        if args.install_only:
            return
        os.execv(str(venv_python()), [str(venv_python()), str(Path(__file__).resolve()), *sys.argv[1:]])
    if args.install_only:
        return
    bench(args)


if __name__ == "__main__":
    main()
