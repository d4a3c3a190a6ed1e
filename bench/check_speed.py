#!/usr/bin/python3
"""Speed of `tetfront check` on a TetGen mesh of >= 1M tets.

  bench/check_speed.py [--build build] [--work /tmp/tetfront_check_bench]

Makes a 40 x 40 cube surface (data/make_surfaces.py), meshes it with
`tetgen -pYq1.4a0.0000015` (about 1.18M tets), then runs
`tetfront check MESH --surface SURFACE --timing` without and with the
overlap tests and prints a table of tets, read seconds, check seconds and
tets per second of the check (reading excluded), with the targets.
"""
import argparse
import re
import subprocess
import sys
from pathlib import Path

ROOT = Path(__file__).resolve().parent.parent
TARGETS = {"connectivity + orientation (--no-overlap)": 1_000_000, "full check with overlap": 200_000}


def run_check(cli, mesh, surface, extra):
    done = subprocess.run([str(cli), "check", str(mesh), "--surface", str(surface), "--timing", *extra],
                          capture_output=True, text=True)
    timing = re.search(r"timing: tets (\d+) read_seconds ([\d.]+) check_seconds ([\d.]+)", done.stderr)
    if not timing:
        sys.exit("no timing line: " + done.stderr)
    verdict = "valid" if done.returncode == 0 else "exit %d" % done.returncode
    return int(timing[1]), float(timing[2]), float(timing[3]), verdict


def main():
    parser = argparse.ArgumentParser()
    parser.add_argument("--build", default=str(ROOT / "build"))
    parser.add_argument("--work", default="/tmp/tetfront_check_bench")
    args = parser.parse_args()
    work = Path(args.work)
    work.mkdir(parents=True, exist_ok=True)
    surface = work / "cube40.off"
    mesh = work / "cube40.1.ele"
    if not mesh.exists():
        subprocess.run(["/usr/bin/python3", str(ROOT / "data/make_surfaces.py"), "cube", "--n", "40",
                        "-o", str(surface)], check=True, stdout=subprocess.DEVNULL)
        subprocess.run(["tetgen", "-pYq1.4a0.0000015", str(surface)], check=True, cwd=work,
                       stdout=subprocess.DEVNULL)
    cli = Path(args.build) / "tetfront"
    print("| run | tets | read s | check s | tets/s | target tets/s | verdict |")
    print("|---|---|---|---|---|---|---|")
    for (name, target), extra in zip(TARGETS.items(), (["--no-overlap"], [])):
        tets, read, check, verdict = run_check(cli, mesh, surface, extra)
        print("| %s | %d | %.2f | %.2f | %.0f | %d | %s |" % (name, tets, read, check, tets / check, target, verdict))


if __name__ == "__main__":
    main()
