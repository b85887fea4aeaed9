"""Checks a contact sheet's CSV against the renderer's single runs.

    /usr/bin/python3 sheet_check.py RENDER METRICS SCENE SIZE SHEET.csv DIR ROOT [--plant ROW=NAME]

For each row of SHEET.csv (brdf-render SCENE --compare ... --csv), renders
SCENE at SIZE through the exact engine and through that row's
configuration alone (brdf-render --squarings K or --pow ID, into DIR) and
requires the row to hold that run's figures: PSNR and SSIM of its image
against the exact one (brdf-image-metrics, to 1e-6), the worst and mean
specular error and the fragments simulated (as the report prints them);
its latency in cycles from the datapath description (ROOT/rtl/datapaths.cmake)
and in ns from the committed cost sweep (ROOT/docs/cost/sweep.csv).
--plant ROW=NAME renders configuration NAME for row ROW (a planted fault
the check must catch). Exit 0 when all agree, 1 (each difference on a line)
when not, 2 on bad usage.
"""
import csv
import re
import subprocess
import sys


def run(cmd):
    out = subprocess.run(cmd, capture_output=True, text=True)
    if out.returncode != 0:
        raise SystemExit(f"sheet_check.py: {' '.join(cmd)} exited {out.returncode}: {out.stderr}")
    return out.stdout


def config_args(name):
    if name == "paper":
        return ["--squarings", "0"]
    if re.fullmatch(r"k[0-3]", name):
        return ["--squarings", name[1]]
    return ["--pow", name]


def latencies(root):
    text = open(f"{root}/rtl/datapaths.cmake").read()
    table = {}
    for dp, key in (("block", lambda v: "paper" if v == "0" else "k" + v), ("pow", lambda v: v)):
        values = re.search(rf"set\(BRDF_DATAPATH_{dp}_CONFIGURATIONS ([^)]*)\)", text).group(1).split()
        cycles = re.search(rf"set\(BRDF_DATAPATH_{dp}_LATENCIES ([^)]*)\)", text).group(1).split()
        for v, c in zip(values, cycles):
            table[key(v)] = c
    return table


def expected(args, name, row_name, sweep, cycles):
    """The figures of row_name's configuration, rendered as name."""
    render, metrics, scene, size, _, out_dir, _ = args
    png = f"{out_dir}/{row_name}.png"
    report = run([render, scene, "--size", size, "-o", png] + config_args(name))
    figures = dict(zip(["psnr_db", "ssim"], [
        float(line.split()[1]) for line in run([metrics, f"{out_dir}/exact.png", png]).splitlines()
        if line.split()[0] in ("psnr_rgb", "ssim_rgb")]))
    m = re.search(r"worst ([0-9.e+-]+) at .*mean ([0-9.e+-]+) over", report)
    figures["spec_error_worst"], figures["spec_error_mean"] = float(m.group(1)), float(m.group(2))
    figures["fragments_simulated"] = re.search(r"evaluated ([0-9]+),", report).group(1)
    figures["latency_cycles"] = cycles[name]
    s = sweep[name if name in ("paper", "k1", "k2", "k3") else "pow_" + name]
    figures["hx8k_latency_ns"], figures["up5k_latency_ns"] = s["hx8k_latency_ns"], s["up5k_latency_ns"]
    return figures


def agree(key, got, want):
    if isinstance(want, float):
        # The report prints the errors to 6 and 3 significant digits.
        rel = {"spec_error_worst": 1e-5, "spec_error_mean": 1e-2}.get(key, 0.0)
        return abs(float(got) - want) <= max(1e-6, rel * abs(want))
    return got == want


def main(argv):
    if len(argv) not in (8, 10):
        print(__doc__.strip().splitlines()[2].strip(), file=sys.stderr)
        return 2
    args = argv[1:8]
    plant = dict([argv[9].split("=")]) if len(argv) == 10 else {}
    render, _, scene, size, sheet_csv, out_dir, root = args
    run([render, scene, "--size", size, "--engine", "exact", "-o", f"{out_dir}/exact.png"])
    with open(f"{root}/docs/cost/sweep.csv") as f:
        sweep = {r["id"]: r for r in csv.DictReader(f)}
    cycles = latencies(root)
    bad = 0
    with open(sheet_csv) as f:
        rows = list(csv.DictReader(f))
    for row in rows:
        name = row["configuration"]
        want = expected(args, plant.get(name, name), name, sweep, cycles)
        for key, value in want.items():
            if not agree(key, row[key], value):
                print(f"sheet_check.py: row {name}: {key} {row[key]}; its single run gives {value}")
                bad += 1
    print(f"sheet_check.py: {len(rows)} rows, {bad} differences")
    return 1 if bad or not rows else 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
