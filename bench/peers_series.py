#!/usr/bin/python3
"""tetfront beside TetGen, Netgen and Gmsh on the same fixed surfaces (issue 4).

For each input surface it runs tetfront with its defaults (`--report` JSON),
then each peer, every mesher keeping the surface fixed:
  tetgen          `tetgen -pYq1.414a<V>`, V the regular tet's volume at size s;
  netgen          bench/peers/netgen_fixed_surface.py, GenerateVolumeMesh(maxh=s);
  gmsh-delaunay, gmsh-frontal, gmsh-hxt
                  bench/peers/gmsh_fixed_surface.py, Algorithm3D 1, 4, 10, size s.
Each peer's s starts at tetfront's h_E and is scaled by (tetfront's mean edge
/ the peer's mean edge) until the two are within 5%. Every mesh is measured
by `tetfront quality --json` and certified by `tetfront check --surface`.
Prints a markdown table (date, machine) and the ratios of issue 4;
--out-md and --out-csv write them. Plain Python 3 standard library.
Exits 1 only when tetfront itself fails on an input; a peer's failure is a
row of the table with its reason.
"""
import argparse
import csv
import datetime
import json
import math
import os
import resource
import shutil
import statistics
import subprocess
import sys
import tempfile
import time
from pathlib import Path

REPO = Path(__file__).resolve().parent.parent
PEERS = REPO / "bench" / "peers"
sys.path.insert(0, str(PEERS))
import tetgen_fixed_surface as tetgen  # noqa: E402  (bench/peers, no package)

TIME = "/usr/bin/time"  # Debian package time: peak RSS of the meshing process
PYTHON = "/usr/bin/python3"  # Debian's: it sees python3-netgen and python3-gmsh
MAKE_SURFACES = REPO / "data" / "make_surfaces.py"
DEFAULT_SHARED = REPO.parent / "shared" / "data" / "surfaces"
DEFAULT_H_LIST = "10,20,30,40"
DEFAULT_INPUTS = "cubes,sphere,torus,kitten,fandisk,joint,bunny"
ALL_PEERS = ("tetgen", "netgen", "gmsh-delaunay", "gmsh-frontal", "gmsh-hxt")
GMSH_ALGORITHMS = {"gmsh-delaunay": 1, "gmsh-frontal": 4, "gmsh-hxt": 10}
APT_PACKAGES = {"tetgen": "tetgen", "netgen": "python3-netgen", "gmsh": "python3-gmsh"}
REPEAT_BELOW_SECONDS = 10.0
EDGE_TOLERANCE = 0.05
BOUNDARY_KEYS = ("surface_vertices_missing", "surface_triangles_lost",
                 "boundary_faces_extra", "boundary_steiner_vertices")

COLUMNS = [  # (row key, markdown header)
    ("input", "input"), ("mesher", "mesher"), ("size", "size s"),
    ("edge_ratio", "mean edge / tetfront's"), ("tets", "tets"), ("vertices", "vertices"),
    ("seconds", "seconds"), ("tets_per_s", "tets/s"), ("peak_rss_mb", "peak RSS MB"),
    ("sigma_min", "σ_min mean / min"), ("rho", "ρ mean / min"), ("eta", "η mean / min"),
    ("eta_half_pct", "% η>0.5"), ("dihedral_min", "min dihedral °"),
    ("dihedrals_below_10", "dihedrals <10°"), ("boundary_kept", "boundary kept"),
    ("certified", "check --surface"), ("note", "note"),
]
CSV_FIELDS = ["input", "mesher", "size", "edge_ratio", "calibration_runs", "tets", "vertices",
              "seconds", "seconds_min", "seconds_max", "tets_per_s", "peak_rss_mb", "runs",
              "mean_edge",
              "sigma_min_mean", "sigma_min_min", "rho_mean", "rho_min", "eta_mean", "eta_min",
              "eta_half_pct", "dihedral_min", "dihedrals_below_10", "boundary_kept",
              "certified", "note"]


def parse_args(argv):
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("--tetfront", type=Path, default=REPO / "build" / "tetfront")
    parser.add_argument("--h-list", default=DEFAULT_H_LIST,
                        help="cube sizes k, meaning h = 1/k (default: %(default)s)")
    parser.add_argument("--inputs", default=DEFAULT_INPUTS,
                        help="comma-separated: 'cubes' (the --h-list), 'sphere', 'torus' "
                        "(data/), a name of --shared-dir without .off, or an .off path "
                        "(default: %(default)s)")
    parser.add_argument("--shared-dir", type=Path, default=DEFAULT_SHARED,
                        help="where the named surfaces are (default: %(default)s)")
    parser.add_argument("--peers", default=",".join(ALL_PEERS),
                        help="comma-separated subset of: %(default)s")
    parser.add_argument("--repeat", type=int, default=3,
                        help="runs per mesher and input (median) when a run takes under "
                        "%g s, and always on the cubes (default: %%(default)s)"
                        % REPEAT_BELOW_SECONDS)
    parser.add_argument("--calibration-runs", type=int, default=5,
                        help="at most this many sizes tried per peer and input (default: "
                        "%(default)s)")
    parser.add_argument("--timeout", type=float, default=1800, help="seconds per run")
    parser.add_argument("--install", action="store_true",
                        help="apt-get install the missing peers (as root)")
    parser.add_argument("--out-md", type=Path)
    parser.add_argument("--out-csv", type=Path)
    args = parser.parse_args(argv)
    try:
        args.ks = [int(k) for k in args.h_list.split(",") if k]
    except ValueError:
        parser.error("--h-list must be comma-separated integers k (h = 1/k)")
    args.peer_list = [p for p in args.peers.split(",") if p]
    unknown = [p for p in args.peer_list if p not in ALL_PEERS]
    if unknown or args.repeat < 1 or args.calibration_runs < 1:
        parser.error("unknown peer %s, or --repeat / --calibration-runs < 1" % unknown)
    return args


# --------------------------------------------------------------- the peers

def peer_package(peer):
    return APT_PACKAGES[peer.split("-")[0]]


def peer_installed(peer):
    if peer == "tetgen":
        return shutil.which("tetgen") is not None
    module = "netgen.meshing" if peer == "netgen" else "gmsh"
    return subprocess.run([PYTHON, "-c", "import " + module], capture_output=True).returncode == 0


def missing_peers(args):
    """Installs the missing peers' packages when asked to (as root); returns
    {peer: reason} for those still missing."""
    missing = [p for p in args.peer_list if not peer_installed(p)]
    packages = sorted({peer_package(p) for p in missing})
    if packages and args.install and os.geteuid() == 0:
        subprocess.run(["apt-get", "install", "-y"] + packages, check=False)
        missing = [p for p in missing if not peer_installed(p)]
        packages = sorted({peer_package(p) for p in missing})
    if packages:
        print("peers_series: missing %s; install with: apt-get install -y %s (or run as root "
              "with --install)" % (", ".join(missing), " ".join(packages)), file=sys.stderr)
    return {p: "not installed: apt-get install -y " + peer_package(p) for p in missing}


# ------------------------------------------------------------------ inputs

def make_cube(k, directory):
    path = directory / ("cube_h%d.off" % k)
    subprocess.run([PYTHON, str(MAKE_SURFACES), "cube", "--h", "1/%d" % k, "-o", str(path)],
                   check=True, stdout=subprocess.DEVNULL)
    return path


def resolve_inputs(args, directory):
    """[(name, path, k or None)]; named surfaces that are absent are skipped,
    saying so, and listed in the second value."""
    inputs, skipped = [], []
    for name in (n for n in args.inputs.split(",") if n):
        if name == "cubes":
            inputs += [("cube 1/%d" % k, make_cube(k, directory), k) for k in args.ks]
        elif name in ("sphere", "torus"):
            inputs.append((name, REPO / "data" / (name + ".off"), None))
        else:
            path = Path(name) if name.endswith(".off") else args.shared_dir / (name + ".off")
            if path.exists():
                inputs.append((path.stem, path, None))
            else:
                print("peers_series: skipping %s: no %s" % (name, path), file=sys.stderr)
                skipped.append("%s (no %s)" % (name, path))
    return inputs, skipped


# -------------------------------------------------------------------- runs

def run_process(argv, directory, timeout):
    """Runs argv in `directory` with stdout/stderr to files. Returns dict(
    exit_code (None on timeout), stdout, stderr, peak_rss_mb). The RSS comes
    from /usr/bin/time (a small C parent): wait4's ru_maxrss of a child of
    this script would count this Python process's RSS at fork time."""
    rss_file = directory / "rss.txt"
    timed = [TIME, "-f", "%M", "-o", str(rss_file)] + argv if os.access(TIME, os.X_OK) else argv
    with open(directory / "stdout.txt", "wb") as out, open(directory / "stderr.txt", "wb") as err:
        process = subprocess.Popen(timed, cwd=directory, stdout=out, stderr=err,
                                   start_new_session=True)
        try:
            exit_code = process.wait(timeout=timeout)
        except subprocess.TimeoutExpired:
            os.killpg(process.pid, 9)  # its own session: only its processes
            process.wait()
            exit_code = None
    if rss_file.exists() and rss_file.read_text().split():
        peak_rss_kib = float(rss_file.read_text().split()[-1])
    else:
        peak_rss_kib = resource.getrusage(resource.RUSAGE_CHILDREN).ru_maxrss  # upper bound
    return dict(exit_code=exit_code, peak_rss_mb=peak_rss_kib / 1024.0,
                stdout=(directory / "stdout.txt").read_text(errors="replace"),
                stderr=(directory / "stderr.txt").read_text(errors="replace"))


def last_line(text):
    lines = [line for line in text.strip().splitlines() if line.strip()]
    return lines[-1][:160] if lines else "no message"


def process_failure(run, timeout):
    if run["exit_code"] is None:
        return "timeout after %g s" % timeout
    if run["exit_code"] != 0:
        return "exit %d: %s" % (run["exit_code"], last_line(run["stderr"] or run["stdout"]))
    return None


def printed_seconds(stdout):
    """The runners' "seconds S" line (Netgen prints its log on stdout too)."""
    values = [line.split()[1] for line in stdout.splitlines()
              if line.startswith("seconds ") and len(line.split()) == 2]
    return float(values[-1]) if values else None


def tetfront_command(args, surface, directory):
    return [str(args.tetfront), "mesh", str(surface), "-o", str(directory / "out.mesh"),
            "--report", str(directory / "report.json"), "--quiet"]


def mesh_once(args, mesher, surface, size, directory):
    """One meshing run. Returns dict(seconds, peak_rss_mb, mesh, check_mesh,
    report) or dict(error=reason[, unavailable=True])."""
    if directory.exists():
        shutil.rmtree(directory)
    directory.mkdir(parents=True)
    out = directory / "out.mesh"
    if mesher == "tetfront":
        argv = tetfront_command(args, surface, directory)
    elif mesher == "tetgen":
        local = directory / "input.off"  # TetGen writes its files beside its input
        shutil.copyfile(surface, local)
        argv = tetgen.command(local, size)
    elif mesher == "netgen":
        argv = [PYTHON, str(PEERS / "netgen_fixed_surface.py"), str(surface), repr(size), str(out)]
    else:
        argv = [PYTHON, str(PEERS / "gmsh_fixed_surface.py"), str(surface), repr(size),
                str(GMSH_ALGORITHMS[mesher]), str(out)]
    run = run_process(argv, directory, args.timeout)
    if run["exit_code"] == 3 and mesher.startswith("gmsh") and "unavailable" in run["stderr"]:
        return dict(error=last_line(run["stderr"]), unavailable=True)
    failure = process_failure(run, args.timeout)
    if failure:
        return dict(error=failure)
    return finish_run(mesher, run, directory, out)


def finish_run(mesher, run, directory, out):
    """The seconds and the files of a run that exited 0."""
    result = dict(peak_rss_mb=run["peak_rss_mb"], mesh=out, check_mesh=out, report=None)
    if mesher == "tetfront":
        report_path = directory / "report.json"
        if not report_path.exists():
            return dict(error="tetfront wrote no report")
        result["report"] = json.loads(report_path.read_text())
        result["seconds"] = result["report"]["seconds"]["total"]
    elif mesher == "tetgen":
        node, ele = tetgen.output_files(directory / "input.off")
        if not ele.exists():
            return dict(error="tetgen wrote no .ele: " + last_line(run["stdout"]))
        tetgen.to_medit(node, ele, out)
        result.update(seconds=tetgen.meshing_seconds(run["stdout"]), check_mesh=ele)
    else:
        result["seconds"] = printed_seconds(run["stdout"])
    if result["seconds"] is None:
        return dict(error="no meshing seconds in its output")
    if not out.exists():
        return dict(error="no mesh written")
    return result


def tetfront_json(args, argv, timeout):
    """Runs a `tetfront quality|check ... --json`; returns (exit code, JSON)."""
    process = subprocess.run([str(args.tetfront)] + argv + ["--json"], capture_output=True,
                             text=True, timeout=timeout)
    try:
        return process.returncode, json.loads(process.stdout)
    except json.JSONDecodeError:
        raise RuntimeError("tetfront %s: exit %d: %s" % (argv[0], process.returncode,
                                                        last_line(process.stderr)))


# ------------------------------------------------------------ measurements

def measure(args, run, surface):
    """Quality by tetfront's own code and the exact check against the
    surface, as row fields."""
    _, q = tetfront_json(args, ["quality", str(run["mesh"])], args.timeout)
    exit_code, check = tetfront_json(args, ["check", str(run["check_mesh"]), "--surface",
                                            str(surface)], args.timeout)
    kept = all(check.get(key, {}).get("count", 0) == 0 for key in BOUNDARY_KEYS)
    defects = ["%s %d" % (key, value["count"]) for key, value in check.items()
               if isinstance(value, dict) and value.get("count")]
    fields = dict(tets=q["tets"], vertices=q["vertices"], mean_edge=q["edge_length"]["mean"],
                  eta_half_pct=100.0 * q["eta"]["frac_above_half"],
                  dihedral_min=q["dihedral"]["min"],
                  dihedrals_below_10=q["dihedrals_below_10_deg"],
                  boundary_kept="yes" if kept else "NO",
                  certified="valid" if exit_code == 0 and check.get("valid") else
                  "INVALID: " + ", ".join(defects[:3]))
    for key in ("sigma_min", "rho", "eta"):
        fields[key + "_mean"], fields[key + "_min"] = q[key]["mean"], q[key]["min"]
    return fields


def repeated(args, mesher, surface, size, directory, first=None, always=False):
    """Up to --repeat runs (the first may be given) while a run is under
    REPEAT_BELOW_SECONDS, or --repeat runs when `always` (the cubes: p is
    fitted to their times, and with one run per large cube it moved by 0.18
    from one benchmark run to the next on a busy machine). Returns (runs,
    error or None)."""
    runs = [first] if first else []
    while len(runs) < args.repeat and (always or not runs
                                       or runs[-1]["seconds"] < REPEAT_BELOW_SECONDS):
        run = mesh_once(args, mesher, surface, size, directory)
        if "error" in run:
            return runs, run
        runs.append(run)
    return runs, None


def summary_row(args, name, mesher, surface, size, runs):
    """The row of the runs: median seconds, max peak RSS, and the measures of
    the last run's mesh (the one on disk)."""
    times = [r["seconds"] for r in runs]
    seconds = statistics.median_low(times)
    row = dict(input=name, mesher=mesher, size=size, seconds=seconds, runs=len(runs),
               seconds_min=min(times), seconds_max=max(times),
               peak_rss_mb=max(r["peak_rss_mb"] for r in runs))
    row.update(measure(args, runs[-1], surface))
    row["tets_per_s"] = row["tets"] / seconds if seconds > 0 else float("nan")
    return row


def tetfront_row(args, name, surface, directory, always):
    """tetfront's row, or (None, reason) when it fails."""
    runs, error = repeated(args, "tetfront", surface, None, directory, always=always)
    if error:
        return None, error["error"]
    report = runs[-1]["report"]
    if not report.get("converged") or not report.get("certified"):
        return None, "not converged or not certified (status %s)" % report.get("status")
    row = summary_row(args, name, "tetfront", surface, report["size"], runs)
    row.update(edge_ratio=1.0, calibration_runs=0)
    return row, None


def calibrate(args, mesher, surface, reference, directory):
    """Scales the peer's size until its mean edge is within EDGE_TOLERANCE of
    tetfront's. Returns (last run, size, ratio, runs made) or (error, ...)."""
    size, ratio = reference["size"], None
    for attempt in range(1, args.calibration_runs + 1):
        run = mesh_once(args, mesher, surface, size, directory)
        if "error" in run:
            return run, size, ratio, attempt
        _, q = tetfront_json(args, ["quality", str(run["mesh"])], args.timeout)
        ratio = q["edge_length"]["mean"] / reference["mean_edge"]
        if abs(ratio - 1.0) <= EDGE_TOLERANCE or attempt == args.calibration_runs:
            return run, size, ratio, attempt
        size /= ratio
    raise AssertionError("unreachable")


def peer_row(args, name, mesher, surface, reference, directory, always):
    run, size, ratio, attempts = calibrate(args, mesher, surface, reference, directory)
    row = dict(input=name, mesher=mesher, size=size, edge_ratio=ratio, calibration_runs=attempts)
    if "error" in run:
        row["note"] = run["error"] if run.get("unavailable") else "FAILED: " + run["error"]
        if run.get("unavailable"):
            row["size"] = None
        return row
    runs, error = repeated(args, mesher, surface, size, directory, first=run, always=always)
    row.update(summary_row(args, name, mesher, surface, size, runs))
    row.update(edge_ratio=ratio, calibration_runs=attempts)
    notes = []
    if abs(ratio - 1.0) > EDGE_TOLERANCE:
        notes.append("mean edge not within 5%% after %d sizes" % attempts)
    if error:
        notes.append("a repeat failed: " + error["error"])
    row["note"] = "; ".join(notes)
    return row


# ------------------------------------------------------------------ output

def cell(row, key):
    if key in ("sigma_min", "rho", "eta"):
        if key + "_mean" not in row:
            return "—"
        return "%.3f / %.3f" % (row[key + "_mean"], row[key + "_min"])
    value = row.get(key)
    if value is None or value == "":
        return "—"
    formats = dict(size="%.4g", edge_ratio="%.3f", seconds="%.3f", tets_per_s="%.0f",
                   peak_rss_mb="%.1f", eta_half_pct="%.1f", dihedral_min="%.2f")
    if key == "eta_half_pct" and value < 100.0:
        value = min(value, 99.9)  # one tet at or below 0.5 must not print as 100.0
    return formats[key] % value if key in formats else str(value).replace("|", "/")


def markdown_table(rows):
    lines = ["| " + " | ".join(header for _, header in COLUMNS) + " |",
             "|" + "|".join("---" for _ in COLUMNS) + "|"]
    return lines + ["| " + " | ".join(cell(r, key) for key, _ in COLUMNS) + " |" for r in rows]


def fit_exponent(rows, key="seconds"):
    """Least squares of log t = log c + p log N, t the rows' `key`; (p, c, n)
    or None."""
    used = [r for r in rows if r.get(key, 0) > 0 and r.get("tets", 0) > 1]
    if len({r["tets"] for r in used}) < 2:
        return None
    p, log_c = statistics.linear_regression([math.log(r["tets"]) for r in used],
                                            [math.log(r[key]) for r in used])
    return p, math.exp(log_c), len(used)


def find(rows, name, mesher):
    return next((r for r in rows if r["input"] == name and r["mesher"] == mesher
                 and "tets_per_s" in r), None)


def ratio_lines(rows, cubes):
    """Per cube: tetfront/TetGen and tetfront/Netgen tets/s, η and RSS."""
    lines = ["| cube | tets/s tetfront / TetGen | tets/s tetfront / Netgen | mean η tetfront"
             " / TetGen | peak RSS tetfront / TetGen |", "|---|---|---|---|---|"]
    for name, _ in cubes:
        tf, tg, ng = (find(rows, name, m) for m in ("tetfront", "tetgen", "netgen"))
        quotient = (lambda a, b, key, fmt: fmt % (a[key] / b[key]) if a and b and b[key]
                    else "—")
        lines.append("| %s | %s | %s | %s | %s |" % (
            name, quotient(tf, tg, "tets_per_s", "%.3g"), quotient(tf, ng, "tets_per_s", "%.3g"),
            "%.3f / %.3f" % (tf["eta_mean"], tg["eta_mean"]) if tf and tg else "—",
            quotient(tf, tg, "peak_rss_mb", "%.2f")))
    return lines


def fit_lines(rows, cubes):
    lines = []
    for mesher in ["tetfront"] + list(ALL_PEERS):
        used = [r for r in (find(rows, n, mesher) for n, _ in cubes) if r]
        fit = fit_exponent(used)
        if not fit:
            continue
        # The spread: p of each cube's fastest and of its slowest run.
        spread = [fit_exponent(used, key) for key in ("seconds_min", "seconds_max")]
        lines.append("- %s: p = %.3f, c = %.3g s (%d cubes, medians)" % ((mesher,) + fit) +
                     ("; fastest runs %.3f, slowest %.3f" % (spread[0][0], spread[1][0])
                      if all(spread) else ""))
    return ["fit of t ≈ c·N^p over the cubes (t = meshing seconds, N = tets):"] + (
        lines or ["- not enough cubes (need 2 with distinct N)"])


def verdict(ok):
    return "PASS" if ok else "FAIL"


def acceptance_lines(rows, cubes):
    """Issue 4's acceptance items 2-4, from this run's figures."""
    lines = ["issue 4 acceptance, measured in this run:"]
    item2 = [(n, k) for n, k in cubes if 20 <= k <= 40]
    for name, _ in item2:
        tf, tg, ng = (find(rows, name, m) for m in ("tetfront", "tetgen", "netgen"))
        if not (tf and tg and ng):
            lines.append("- 2. %s: not measured (a run is missing)" % name)
            continue
        vs_ng, vs_tg = tf["tets_per_s"] / ng["tets_per_s"], tf["tets_per_s"] / tg["tets_per_s"]
        ok = vs_ng >= 8 and vs_tg >= 0.3 and tf["eta_mean"] >= tg["eta_mean"]
        lines.append("- 2. %s: tets/s %.2f× Netgen's (≥ 8), %.3f× TetGen's (≥ 0.3), mean η "
                     "%.3f vs TetGen %.3f (≥): %s" % (name, vs_ng, vs_tg, tf["eta_mean"],
                                                     tg["eta_mean"], verdict(ok)))
    if not item2:
        lines.append("- 2. not measured (no cube with h between 1/20 and 1/40)")
    fit = fit_exponent([r for r in (find(rows, n, "tetfront") for n, _ in cubes) if r])
    lines.append("- 3. p = %.3f over %d cubes (≤ 1.1): %s" % (fit[0], fit[2], verdict(fit[0] <= 1.1))
                 if fit else "- 3. not measured (fewer than 2 cubes)")
    tf, tg = find(rows, "cube 1/40", "tetfront"), find(rows, "cube 1/40", "tetgen")
    lines.append("- 4. cube 1/40: peak RSS %.1f MB vs TetGen %.1f MB, %.2f× (≤ 2): %s"
                 % (tf["peak_rss_mb"], tg["peak_rss_mb"], tf["peak_rss_mb"] / tg["peak_rss_mb"],
                    verdict(tf["peak_rss_mb"] <= 2 * tg["peak_rss_mb"]))
                 if tf and tg else "- 4. not measured (no cube 1/40 run of both)")
    return lines


def cpu_model():
    for line in Path("/proc/cpuinfo").read_text().splitlines():
        if line.startswith("model name"):
            return line.split(":", 1)[1].strip()
    return "unknown"


def header_lines(args, argv, skipped):
    return ["# tetfront beside TetGen, Netgen and Gmsh (issue 4)", "",
            "- date: " + datetime.datetime.now().astimezone().isoformat(timespec="seconds"),
            "- machine: nproc %d, CPU %s, load average %.2f at the start"
            % (len(os.sched_getaffinity(0)), cpu_model(), os.getloadavg()[0]),
            "- command: /usr/bin/python3 bench/peers_series.py " + " ".join(argv),
            "- tetfront: " + str(args.tetfront),
            "- skipped inputs: " + (", ".join(skipped) or "none"), "",
            "seconds: meshing only, median of up to %d runs when a run is under %g s, "
            "of %d runs on every cube "
            "(tetfront: report seconds.total; TetGen: its Total less Output seconds, CPU "
            "clock; Netgen, Gmsh: wall time around the meshing call, one thread). Peak RSS "
            "is the meshing process's (for Netgen and Gmsh it includes the Python "
            "interpreter and the module). Quality and validity by tetfront quality and "
            "tetfront check --surface on every mesh."
            % (args.repeat, REPEAT_BELOW_SECONDS, args.repeat), ""]


def write_csv(path, rows):
    with path.open("w", newline="") as f:
        writer = csv.DictWriter(f, fieldnames=CSV_FIELDS, restval="", extrasaction="ignore")
        writer.writeheader()
        writer.writerows(rows)


# -------------------------------------------------------------------- main

def bench_input(args, name, surface, is_cube, unavailable, directory):
    """The rows of one input: tetfront's, then each peer's. Returns (rows,
    tetfront's failure or None)."""
    print("%s: tetfront ..." % name, file=sys.stderr, flush=True)
    reference, failure = tetfront_row(args, name, surface, directory / "tetfront", is_cube)
    if failure:
        return [dict(input=name, mesher="tetfront", note="FAILED: " + failure)], failure
    rows = [reference]
    for mesher in args.peer_list:
        print("%s: %s ..." % (name, mesher), file=sys.stderr, flush=True)
        if mesher in unavailable:
            rows.append(dict(input=name, mesher=mesher, note=unavailable[mesher]))
            continue
        row = peer_row(args, name, mesher, surface, reference, directory / mesher, is_cube)
        rows.append(row)
        if row["note"].startswith("unavailable"):
            unavailable[mesher] = row["note"]  # the same for every input: try it once
    return rows, None


def main(argv):
    args = parse_args(argv)
    if not os.access(args.tetfront, os.X_OK):
        print("peers_series: no executable tetfront at %s (build it, or --tetfront)"
              % args.tetfront, file=sys.stderr)
        return 2
    unavailable = missing_peers(args)
    rows, failures = [], []
    with tempfile.TemporaryDirectory(prefix="tetfront_peers_") as tmp:
        inputs, skipped = resolve_inputs(args, Path(tmp))
        lines = header_lines(args, argv, skipped)
        for name, surface, k in inputs:
            input_rows, failure = bench_input(args, name, surface, bool(k), unavailable,
                                              Path(tmp) / "run")
            rows += input_rows
            if failure:
                failures.append("%s: %s" % (name, failure))
            print("\n".join(markdown_table(input_rows)[2:]), file=sys.stderr, flush=True)
    cubes = [(name, k) for name, _, k in inputs if k]
    lines += markdown_table(rows) + [""] + ratio_lines(rows, cubes) + [""]
    lines += fit_lines(rows, cubes) + [""] + acceptance_lines(rows, cubes)
    if failures:
        lines += ["", "tetfront FAILED on %d input(s):" % len(failures)] + failures
    text = "\n".join(lines) + "\n"
    print(text, end="")
    if args.out_md:
        args.out_md.write_text(text)
    if args.out_csv:
        write_csv(args.out_csv, rows)
    return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
