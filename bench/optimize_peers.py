#!/usr/bin/python3
"""`tetfront optimize` on other meshers' meshes of the same surfaces.

For each input surface, TetGen (-pYq1.414a<V>), Gmsh Delaunay and HXT, and
Netgen (bench/peers/*) mesh it with the surface fixed at size h = tetfront's
h_E (the mean boundary edge length, from a `tetfront mesh` run whose own mesh
is the last row); then `tetfront optimize PEER.mesh -o OUT.mesh --report
R.json` optimises each one, keeping its boundary. The report's "before" and
"after" are the peer's mesh and the optimised one; `tetfront check OUT.mesh
--surface IN` must say valid (the surface kept, bit-exact). Prints a markdown
table and optionally a CSV. Python 3 standard library; the peers from Debian
(tetgen, python3-gmsh, python3-netgen); a missing peer is left out, said so.

Default inputs: data/cube_h12.off, data/sphere.off, data/torus.off; --surfaces
DIR adds every .off in DIR.

usage: /usr/bin/python3 bench/optimize_peers.py --tetfront build/tetfront [--csv F]
Exits 1 if an optimisation fails, is not certified or loses the surface.
"""
import argparse
import csv
import importlib.util
import json
import shutil
import subprocess
import sys
import tempfile
from pathlib import Path

REPO = Path(__file__).resolve().parent.parent
PEERS = REPO / "bench" / "peers"
PYTHON = "/usr/bin/python3"  # Debian's, which sees python3-gmsh and python3-netgen
sys.path.insert(0, str(PEERS))
import tetgen_fixed_surface  # noqa: E402  (helpers only, no import of TetGen)

COLUMNS = [
    ("input", "input"), ("mesher", "mesher"), ("tets", "tets before → after"),
    ("eta", "mean η before → after"), ("eta_half", "η>0.5 % before → after"),
    ("dihedral_min", "min dihedral ° before → after"),
    ("below10", "tets with a dihedral <10° before → after"), ("opt_s", "optimize s"),
    ("kept", "surface kept, certified"),
]


def run(cmd, timeout, cwd=None):
    return subprocess.run([str(c) for c in cmd], capture_output=True, text=True,
                          timeout=timeout, cwd=cwd)


def available_peers():
    peers, missing = [], []
    if shutil.which("tetgen"):
        peers.append("tetgen")
    else:
        missing.append("tetgen (apt-get install tetgen)")
    if importlib.util.find_spec("gmsh"):
        peers += ["gmsh-delaunay", "gmsh-hxt"]
    else:
        missing.append("gmsh (apt-get install python3-gmsh)")
    if importlib.util.find_spec("netgen"):
        peers.append("netgen")
    else:
        missing.append("netgen (apt-get install python3-netgen)")
    return peers, missing


def peer_mesh(peer, surface, size, tmp, timeout):
    """The peer's mesh of `surface` as Medit .mesh, or None with the reason."""
    out = tmp / f"{peer}.mesh"
    if peer == "tetgen":
        local = tmp / "tetgen_in.off"
        local.write_text("".join(l for l in surface.read_text().splitlines(True)
                                 if not l.startswith("#")))  # TetGen's reader stops at '#'
        p = run(tetgen_fixed_surface.command(local, size) + ["-Q"], timeout, cwd=tmp)
        if p.returncode != 0:
            return None, f"tetgen exit {p.returncode}"
        tetgen_fixed_surface.to_medit(*tetgen_fixed_surface.output_files(local), out)
        return out, ""
    if peer.startswith("gmsh"):
        algorithm = {"gmsh-delaunay": 1, "gmsh-hxt": 10}[peer]
        p = run([PYTHON, PEERS / "gmsh_fixed_surface.py", surface, size, algorithm, out], timeout)
    else:
        p = run([PYTHON, PEERS / "netgen_fixed_surface.py", surface, size, out], timeout)
    if p.returncode != 0:
        return None, (p.stderr.strip().splitlines() or ["exit %d" % p.returncode])[-1]
    return out, ""


def summary_cells(row, before, after):
    def pair(key, fmt):
        return f"{fmt % before[key]} → {fmt % after[key]}"
    row["tets"] = f"{before['tets']} → {after['tets']}"
    row["eta"] = pair("eta_mean", "%.4f")
    row["eta_half"] = f"{100 * before['eta_frac_above_half']:.2f} → {100 * after['eta_frac_above_half']:.2f}"
    row["dihedral_min"] = pair("dihedral_min", "%.2f")
    row["below10"] = pair("tets_with_dihedral_below_10_deg", "%d")


def optimize_row(tetfront, surface, mesh, mesher, tmp, timeout):
    out, report = tmp / f"{mesher}.opt.mesh", tmp / f"{mesher}.json"
    row = {"input": surface.name, "mesher": mesher}
    p = run([tetfront, "optimize", mesh, "-o", out, "--quiet", "--report", report], timeout)
    if p.returncode != 0:
        row["kept"] = "FAILED: " + (p.stderr.strip().splitlines() or [f"exit {p.returncode}"])[-1]
        return row, False
    r = json.loads(report.read_text())
    summary_cells(row, r["optimization"]["before"], r["optimization"]["after"])
    row["opt_s"] = "%.2f" % r["seconds"]["optimize"]
    check = run([tetfront, "check", out, "--surface", surface], timeout)
    kept = check.returncode == 0 and "verdict: valid" in check.stdout and r["certified"]
    row["kept"] = "yes" if kept else "NO: " + check.stdout.strip().splitlines()[-1]
    return row, kept


def tetfront_row(tetfront, surface, tmp, timeout):
    """tetfront's own mesh (generation + optimisation) and its h_E."""
    out, report = tmp / "tetfront.mesh", tmp / "tetfront.json"
    p = run([tetfront, "mesh", surface, "-o", out, "--quiet", "--report", report], timeout)
    p.check_returncode()
    r = json.loads(report.read_text())
    row = {"input": surface.name, "mesher": "tetfront mesh (its own)"}
    summary_cells(row, r["optimization"]["before"], r["optimization"]["after"])
    row["opt_s"] = "%.2f" % r["seconds"]["optimize"]
    row["kept"] = "yes" if r["certified"] else "NO"
    return row, r["size"]


def markdown(rows):
    lines = ["| " + " | ".join(title for _, title in COLUMNS) + " |",
             "|" + "---|" * len(COLUMNS)]
    for row in rows:
        lines.append("| " + " | ".join(str(row.get(key, "—")) for key, _ in COLUMNS) + " |")
    return "\n".join(lines)


def main(argv):
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("--tetfront", default=str(REPO / "build" / "tetfront"))
    parser.add_argument("--surfaces", help="also every .off in this directory")
    parser.add_argument("--csv", help="write the table as CSV here too")
    parser.add_argument("--timeout", type=float, default=600)
    args = parser.parse_args(argv)
    inputs = [REPO / "data" / name for name in ("cube_h12.off", "sphere.off", "torus.off")]
    if args.surfaces:
        inputs += sorted(Path(args.surfaces).glob("*.off"))
    peers, missing = available_peers()
    for m in missing:
        print(f"left out: {m}", file=sys.stderr)
    rows, ok = [], True
    with tempfile.TemporaryDirectory() as scratch:
        for surface in inputs:
            tmp = Path(scratch) / surface.stem
            tmp.mkdir()
            own, size = tetfront_row(args.tetfront, surface, tmp, args.timeout)
            for peer in peers:
                mesh, why = peer_mesh(peer, surface, size, tmp, args.timeout)
                if mesh is None:
                    rows.append({"input": surface.name, "mesher": peer, "kept": "no mesh: " + why})
                    continue
                row, good = optimize_row(args.tetfront, surface, mesh, peer, tmp, args.timeout)
                rows.append(row)
                ok = ok and good
            rows.append(own)
    print(markdown(rows))
    if args.csv:
        with open(args.csv, "w", newline="") as f:
            writer = csv.DictWriter(f, fieldnames=[key for key, _ in COLUMNS])
            writer.writeheader()
            writer.writerows(rows)
    return 0 if ok else 1


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
