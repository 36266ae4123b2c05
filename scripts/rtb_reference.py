#!/usr/bin/env python3
"""The Robotics Toolbox's grid Bug2 as the peer of `bugsim grid-bug2`.

Run from anywhere: `python3 scripts/rtb_reference.py`. It

1. makes a venv under target/peers/rtb and installs roboticstoolbox-python
   1.5.0 into it (once; later runs reuse it), then runs itself inside it;
2. loads ../shared/data/rtb/house.png in the toolbox's frame (cell (x, y) is
   image column x, row 396 - y, see shared/data/SOURCES.md section 5) and
   checks it against the toolbox's own floorplan (rtb-data's house.mat);
3. runs the toolbox's Bug2 from br3 (50, 50) to the kitchen (320, 190) and
   writes its path, one cell a row, to tests/data/rtb/house_bug2_br3_kitchen.csv
   (the reference the bug-tests crate compares GridBug2 with, cell by cell);
4. times the toolbox (median of --runs runs of Bug2.run) and `bugsim
   grid-bug2` (median of as many runs inside one process, from its --json
   output) in this same run, and prints both and their ratio.

`--no-csv` leaves the committed CSV alone (timing only); `--install-only`
stops after step 1 (`cargo xtask bench-peers` runs it as its own step, so a
failed install says so); `--bugsim PATH`
times a binary built already instead of `cargo run --release`; `--random N`
also runs both sides on N random pairs of free cells of the house (seeded by
`--seed`) and counts the paths that differ (a trap counts as the same when
both sides report it).
"""

from __future__ import annotations

import argparse
import json
import math
import os
import statistics
import subprocess
import sys
import time
import venv
from pathlib import Path

TOOLBOX = "roboticstoolbox-python"
TOOLBOX_VERSION = "1.5.0"
ROOT = Path(__file__).resolve().parent.parent
VENV = ROOT / "target" / "peers" / "rtb"
MAP = ROOT.parent / "shared" / "data" / "rtb" / "house.png"
CSV = ROOT / "tests" / "data" / "rtb" / "house_bug2_br3_kitchen.csv"
START = (50, 50)  # br3, toolbox cell
GOAL = (320, 190)  # kitchen, toolbox cell


def venv_python() -> Path:
    return VENV / "bin" / "python"


def inside_venv() -> bool:
    return Path(sys.prefix).resolve() == VENV.resolve()


def ensure_venv() -> None:
    """Creates the venv and installs the toolbox unless it is there already."""
    if not venv_python().exists():
        print(f"creating {VENV.relative_to(ROOT)}", flush=True)
        venv.EnvBuilder(with_pip=True).create(VENV)
    probe = subprocess.run(
        [str(venv_python()), "-c", "import importlib.metadata as m; print(m.version('roboticstoolbox-python'))"],
        capture_output=True,
        text=True,
    )
    if probe.returncode != 0 or probe.stdout.strip() != TOOLBOX_VERSION:
        print(f"installing {TOOLBOX}=={TOOLBOX_VERSION} into {VENV.relative_to(ROOT)}", flush=True)
        done = subprocess.run([str(venv_python()), "-m", "pip", "install", "--quiet", f"{TOOLBOX}=={TOOLBOX_VERSION}"])
        if done.returncode != 0:
            sys.exit(f"pip install {TOOLBOX}=={TOOLBOX_VERSION} into {VENV.relative_to(ROOT)} failed")


def load_house():
    """house.png as the toolbox's occupancy array: row y, column x, True = occupied."""
    import numpy as np
    from PIL import Image
    from roboticstoolbox import rtb_load_matfile

    image = np.asarray(Image.open(MAP).convert("L"))
    # Image row 0 is the top; the toolbox's row 0 is y = 0, the bottom.
    grid = np.flipud(image < 128)
    floorplan = rtb_load_matfile("data/house.mat")["floorplan"]
    if grid.shape != floorplan.shape or not np.array_equal(grid, floorplan.astype(bool)):
        sys.exit(f"{MAP} differs from the toolbox's house.mat floorplan")
    return grid


def path_length(cells) -> float:
    return sum(math.dist(a, b) for a, b in zip(cells, cells[1:]))


def run_toolbox(grid, runs: int):
    """The toolbox's path and hit points, and the median wall time of `runs` runs."""
    from roboticstoolbox import Bug2

    bug = Bug2(occgrid=grid)
    times = []
    for _ in range(runs):
        t0 = time.perf_counter()
        path = bug.run(START, GOAL)
        times.append(time.perf_counter() - t0)
    cells = [(int(round(x)), int(round(y))) for x, y in path]
    hits = [(int(round(x)), int(round(y))) for x, y in bug.H]
    return cells, hits, statistics.median(times)


def write_csv(cells, hits, command: str) -> None:
    CSV.parent.mkdir(parents=True, exist_ok=True)
    with CSV.open("w", encoding="utf-8", newline="\n") as f:
        f.write(
            f"# written by scripts/rtb_reference.py: {TOOLBOX} {TOOLBOX_VERSION} Bug2 on "
            f"house.png, br3 {START} to kitchen {GOAL}, toolbox cells; command: {command}\n"
        )
        f.write("# toolbox hit points: " + " ".join(f"{x},{y}" for x, y in hits) + "\n")
        f.write("x,y\n")
        for x, y in cells:
            f.write(f"{x},{y}\n")


def run_bugsim(runs: int, binary: str | None, start=START, goal=GOAL) -> dict | None:
    """`bugsim grid-bug2` on a problem: the given binary, or built in release mode.

    None when bugsim reports the robot trapped (its one-line error, exit 2)."""
    launcher = [binary] if binary else ["cargo", "run", "--release", "--quiet", "-p", "bug-cli", "--"]
    cmd = [
        *launcher, "grid-bug2", "--map", str(MAP),
        "--start", f"{start[0]},{start[1]}", "--goal", f"{goal[0]},{goal[1]}",
        "--frame", "toolbox", "--json", "--repeat", str(runs),
    ]  # fmt: skip
    out = subprocess.run(cmd, cwd=ROOT, capture_output=True, text=True)
    if out.returncode == 2 and "trapped" in out.stderr:
        return None
    if out.returncode != 0:
        sys.exit(f"bugsim failed: {out.stderr.strip()}")
    return json.loads(out.stdout)


def compare_random(grid, count: int, seed: int, binary: str | None) -> int:
    """Both sides on `count` random pairs of free cells; returns how many differ."""
    import random

    from roboticstoolbox import Bug2
    from roboticstoolbox.mobile.PlannerBase import NoPathError

    free = [(x, y) for y in range(grid.shape[0]) for x in range(grid.shape[1]) if not grid[y, x]]
    rng = random.Random(seed)
    differ = trapped = 0
    for _ in range(count):
        start, goal = rng.choice(free), rng.choice(free)
        try:
            theirs = [[int(round(x)), int(round(y))] for x, y in Bug2(occgrid=grid).run(start, goal)]
        except NoPathError:
            theirs = None
        report = run_bugsim(1, binary, start, goal)
        ours = None if report is None else report["cells"]
        trapped += theirs is None
        if ours != theirs:
            differ += 1
            print(f"  differ: {start} -> {goal}")
    print(f"random pairs (seed {seed}): {count - differ} of {count} the same ({trapped} trapped on both)")
    return differ


def peer(args: argparse.Namespace) -> None:
    grid = load_house()
    cells, hits, toolbox_s = run_toolbox(grid, args.runs)
    print(
        f"toolbox {TOOLBOX} {TOOLBOX_VERSION}: {len(cells)} cells, length {path_length(cells):.4f}, "
        f"{len(hits)} hit points {hits}"
    )
    if not args.no_csv:
        write_csv(cells, hits, "python3 scripts/rtb_reference.py")
        print(f"wrote {CSV.relative_to(ROOT)}")
    report = run_bugsim(args.runs, args.bugsim)
    same = [tuple(c) for c in report["cells"]] == cells
    print(
        f"bugsim grid-bug2: {len(report['cells'])} cells, length {report['length']:.4f}, "
        f"{len(report['hit_points'])} hit points; same path as the toolbox: {'yes' if same else 'NO'}"
    )
    bugsim_s = report["wall_time_s"]
    print(f"toolbox Bug2.run   median of {args.runs}: {toolbox_s * 1e3:10.3f} ms")
    print(f"bugsim grid-bug2   median of {args.runs}: {bugsim_s * 1e3:10.3f} ms")
    print(f"ratio toolbox / bugsim: {toolbox_s / bugsim_s:.0f}x")
    differ = compare_random(grid, args.random, args.seed, args.bugsim) if args.random else 0
    if not same or differ:
        sys.exit(1)


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--runs", type=int, default=7, help="timed runs of each side (median; at least 5)")
    parser.add_argument("--bugsim", help="a built bugsim binary to time (default: cargo run --release)")
    parser.add_argument("--random", type=int, default=0, help="also compare this many random pairs of free cells")
    parser.add_argument("--seed", type=int, default=1, help="seed of the random pairs")
    parser.add_argument("--no-csv", action="store_true", help="do not rewrite the reference CSV")
    parser.add_argument("--install-only", action="store_true", help="make the venv and install the toolbox, then stop")
    args = parser.parse_args()
    if args.runs < 5:
        parser.error("--runs must be at least 5")
    if not inside_venv():
        ensure_venv()
        if args.install_only:
            return
        os.execv(str(venv_python()), [str(venv_python()), str(Path(__file__).resolve()), *sys.argv[1:]])
    if args.install_only:
        return
    peer(args)


if __name__ == "__main__":
    main()
