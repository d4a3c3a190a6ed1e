#!/usr/bin/python3
"""Speed of `tetfront check` on a TetGen mesh of >= 1M tets.

  bench/check_speed.py [--build build] [--work /tmp/tetfront_check_bench]

Makes a 40 x 40 cube surface (data/make_surfaces.py), meshes it with
`tetgen -pYq1.4a0.0000015` (about 1.18M tets), then runs
`tetfront check MESH --surface SURFACE --timing` without and with the
overlap tests and prints a table of tets, read seconds, check seconds and
tets per second of the check (reading excluded), with the targets, then the
seconds of each check phase (`timing phases:` on stderr). Each check runs
--repeat times (default 3) and the run of median check seconds is shown, as
the project's other benchmarks do; every run's seconds are listed too.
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
    phases = re.search(r"timing phases:(.*)", done.stderr)
    if not phases:
        sys.exit("no timing phases line: " + done.stderr)
    # Names may be two words ("edge nodes"); each is followed by its seconds.
    phase_seconds = {name: float(seconds)
                     for name, seconds in re.findall(r"([a-z][a-z ]*?) ([0-9][0-9.e+-]*)", phases[1])}
    verdict = "valid" if done.returncode == 0 else "exit %d" % done.returncode
    return int(timing[1]), float(timing[2]), float(timing[3]), verdict, phase_seconds


def main():
    parser = argparse.ArgumentParser()
    parser.add_argument("--build", default=str(ROOT / "build"))
    parser.add_argument("--work", default="/tmp/tetfront_check_bench")
    parser.add_argument("--repeat", type=int, default=3, help="runs per check; the median is shown")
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
    print("| run | tets | read s | check s (median) | tets/s | target tets/s | met | verdict | check s of each run |")
    print("|---|---|---|---|---|---|---|---|---|")
    phases = {}
    for (name, target), extra in zip(TARGETS.items(), (["--no-overlap"], [])):
        runs = sorted((run_check(cli, mesh, surface, extra) for _ in range(max(1, args.repeat))),
                      key=lambda r: r[2])
        tets, read, check, verdict, phases[name] = runs[(len(runs) - 1) // 2]
        if any(r[3] != verdict for r in runs):
            verdict += " (verdicts differ between runs)"
        held = "yes" if tets / check >= target else "NO"
        each = ", ".join("%.2f" % r[2] for r in runs)
        print("| %s | %d | %.2f | %.2f | %.0f | %d | %s | %s | %s |" % (name, tets, read, check, tets / check,
                                                                       target, held, verdict, each))
    names = list(dict.fromkeys(p for run in phases.values() for p in run))
    print()
    print("| run | " + " | ".join(p + " s" for p in names) + " |")
    print("|---|" + "---|" * len(names))
    for name, run in phases.items():
        print("| %s | " % name + " | ".join("%.3f" % run[p] if p in run else "-" for p in names) + " |")


if __name__ == "__main__":
    main()
