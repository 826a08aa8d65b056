#!/usr/bin/env python3
"""calibrate_i860.py: fit the two factors of the simulated Delta's i860 cost model
(delta_renderer/sim/sim_cost.h, docs/COST_MODEL.md) on the two published calibration cells, and
write them as delta_renderer/sim/sim_cost_calibration.h.

    python3 bench/calibrate_i860.py --claims bench/paper_claims.json --build BUILD \\
        [--out delta_renderer/sim/sim_cost_calibration.h] [--tolerance 1e-4] [--keep DIR]

From the claims file only the "calibration" object is read (each cell: scene, scheme, nodes,
field "rend", seconds); nothing else in it can change the result. Each cell is run on the
simulated Delta (nx_shim/smpirun-delta, BUILD/smpi/delta_renderer/delta_sortlast_smpi) with
section 5's settings: 512 x 512, 20 frames of the zoom-in, subpixel triangles discarded, one
light, group interleaving, the default mesh of the node count. The report gives, per frame
and node, the i860 cycles the model charged before the factors (triangle_cycles,
fragment_cycles); a cell's Rend is the mean over frames of the maximum over nodes of
(T * triangle + F * fragment) / 40 MHz. The maximum makes it piecewise linear: the solver fixes
which node is the slowest in each frame, solves the 2 x 2 system, and repeats until that choice
no longer changes. Then both cells are rerun with the factors (--cost-scales) and their
simulated Rend must be within --tolerance (relative) of the cells; if it is not, the targets
are corrected by the ratio seen and the fit repeated (at most 5 rounds), else the tool fails.
"""
import argparse
import json
import os
import shutil
import subprocess
import sys
import tempfile

HZ = 40.0e6
SETTINGS = ["--res", "512", "--frames", "20", "--subpixel", "discard", "--lights", "1",
            "--distribute", "group-interleave", "--quiet"]


def fail(msg):
    print("calibrate_i860: " + msg, file=sys.stderr)
    sys.exit(1)


def read_cells(path):
    try:
        with open(path) as f:
            claims = json.load(f)
    except (OSError, ValueError) as e:
        fail("cannot read %s: %s" % (path, e))
    cal = claims.get("calibration") if isinstance(claims, dict) else None
    if not isinstance(cal, dict) or len(cal) != 2:
        fail("%s: \"calibration\" must hold exactly two cells" % path)
    cells = []
    for name in sorted(cal):
        c = cal[name]
        try:
            cell = {"name": name, "scene": str(c["scene"]), "scheme": str(c["scheme"]),
                    "nodes": int(c["nodes"]), "field": str(c["field"]), "seconds": float(c["seconds"])}
        except (KeyError, TypeError, ValueError):
            fail("%s: calibration cell %s needs scene, scheme, nodes, field, seconds" % (path, name))
        if cell["field"] != "rend":
            fail("%s: calibration cell %s: only Rend cells can be fitted (field '%s')" % (path, name, cell["field"]))
        if not (cell["seconds"] > 0 and cell["nodes"] >= 1):
            fail("%s: calibration cell %s: seconds and nodes must be positive" % (path, name))
        cells.append(cell)
    return cells


def run_cell(cell, scales, build, root, work):
    prog = os.path.join(build, "smpi", "delta_renderer", "delta_sortlast_smpi")
    if not os.access(prog, os.X_OK):
        fail("no SMPI renderer at %s (configure and build BUILD first)" % prog)
    report = os.path.join(work, "%s-%.9g-%.9g.json" % (cell["name"], scales[0], scales[1]))
    cmd = [os.path.join(root, "nx_shim", "smpirun-delta"), "-np", str(cell["nodes"]), prog,
           "--scene", cell["scene"], "--scheme", cell["scheme"]] + SETTINGS + [
           "--cost-scales", "%.12g,%.12g" % scales, "--report", report]
    p = subprocess.run(cmd, stdout=subprocess.PIPE, stderr=subprocess.PIPE, universal_newlines=True)
    if p.returncode != 0:
        fail("%s failed (status %d):\n%s" % (" ".join(cmd), p.returncode, p.stderr[-2000:]))
    with open(report) as f:
        r = json.load(f)
    if r.get("clock") != "simulated":
        fail("%s did not run on the simulated clock" % prog)
    frames = []
    for fr in r["frames"]:
        frames.append([(n["charged"]["triangle_cycles"], n["charged"]["fragment_cycles"]) for n in fr["nodes"]])
    return frames, r["average"]["rend_s"], " ".join(cmd)


def model_rend(frames, a, b):
    return sum(max((a * t + b * f) / HZ for t, f in nodes) for nodes in frames) / len(frames)


def solve(cells_frames, targets):
    """Factors (a, b) with model_rend(frames_k, a, b) == targets[k] for both cells."""
    a, b = 1.0, 1.0
    for _ in range(100):
        rows = []
        for frames in cells_frames:
            st = sf = 0.0
            for nodes in frames:
                t, f = max(nodes, key=lambda tf: a * tf[0] + b * tf[1])
                st += t
                sf += f
            rows.append((st / len(frames) / HZ, sf / len(frames) / HZ))
        (p, q), (r, s) = rows
        det = p * s - q * r
        if abs(det) < 1e-30 * (abs(p * s) + abs(q * r) + 1e-300):
            fail("the two cells do not separate per-triangle from per-fragment work (singular system)")
        na = (targets[0] * s - q * targets[1]) / det
        nb = (p * targets[1] - r * targets[0]) / det
        if na <= 0 or nb <= 0:
            fail("no positive factors fit the two cells (triangle %.6g, fragment %.6g)" % (na, nb))
        if abs(na - a) <= 1e-12 * na and abs(nb - b) <= 1e-12 * nb:
            return na, nb
        a, b = na, nb
    return a, b


def main():
    ap = argparse.ArgumentParser(description="Fit the i860 cost model on the two calibration cells.")
    ap.add_argument("--claims", required=True, help="bench/paper_claims.json (only its calibration is read)")
    ap.add_argument("--build", required=True, help="a build directory with the SMPI twins (BUILD/smpi)")
    ap.add_argument("--out", default=None, help="the header to write (default delta_renderer/sim/sim_cost_calibration.h)")
    ap.add_argument("--tolerance", type=float, default=1e-4, help="relative error allowed on each cell (1e-4)")
    ap.add_argument("--keep", default=None, help="keep the runs' reports in this folder")
    args = ap.parse_args()
    root = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
    out = args.out or os.path.join(root, "delta_renderer", "sim", "sim_cost_calibration.h")
    cells = read_cells(args.claims)
    targets = [c["seconds"] for c in cells]
    work = args.keep or tempfile.mkdtemp(prefix="calibrate_i860.")
    os.makedirs(work, exist_ok=True)
    try:
        scales = (1.0, 1.0)
        runs = [run_cell(c, scales, args.build, root, work) for c in cells]
        aims = list(targets)
        for _ in range(5):
            scales = solve([r[0] for r in runs], aims)
            runs = [run_cell(c, scales, args.build, root, work) for c in cells]
            got = [r[1] for r in runs]
            errs = [abs(g - t) / t for g, t in zip(got, targets)]
            if max(errs) <= args.tolerance:
                break
            aims = [a * t / g for a, t, g in zip(aims, targets, got)]
        else:
            fail("the simulated Rend did not reach the cells within %g: %s" % (args.tolerance, got))
    finally:
        if not args.keep:
            shutil.rmtree(work, ignore_errors=True)
    lines = [
        "/* sim_cost_calibration.h: the two factors of the simulated Delta's i860 cost model (sim_cost.h),",
        " * fitted on the two published calibration cells and nothing else (docs/COST_MODEL.md).",
        " * Generated by bench/calibrate_i860.py; regenerate only on purpose:",
        " *   python3 bench/calibrate_i860.py --claims bench/paper_claims.json --build BUILD",
        " * Cells (section 5's settings: 512 x 512, 20 frames, subpixel discard, one light, group",
        " * interleaving), published Rend and the simulated Rend with these factors:",
    ]
    for c, r in zip(cells, runs):
        lines.append(" *   %s: %s, %s, %d nodes: %.6f s published, %.6f s simulated" %
                     (c["name"], c["scene"], c["scheme"], c["nodes"], c["seconds"], r[1]))
    lines += [
        " * Tolerance %g (relative)." % args.tolerance,
        " */",
        "#ifndef DELTA_SIM_COST_CALIBRATION_H",
        "#define DELTA_SIM_COST_CALIBRATION_H",
        "#define SIM_COST_TRIANGLE_SCALE %.9g" % scales[0],
        "#define SIM_COST_FRAGMENT_SCALE %.9g" % scales[1],
        "#endif",
    ]
    tmp = out + ".tmp"
    with open(tmp, "w") as f:
        f.write("\n".join(lines) + "\n")
    os.replace(tmp, out)
    print("calibrate_i860: triangle factor %.9g, fragment factor %.9g -> %s" % (scales[0], scales[1], out))
    for c, r in zip(cells, runs):
        print("  %s: published %.6f s, simulated %.6f s" % (c["name"], c["seconds"], r[1]))


if __name__ == "__main__":
    main()
