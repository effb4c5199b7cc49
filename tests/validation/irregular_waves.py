#!/usr/bin/python3
"""Irregular waves in cases/waveflume2d (waveflume2d_irregular_Def.xml): spectrum and Hm0 at the gauges.

Runs gencase and the solver on the flume with a piston_spectrum paddle (or, with --reuse, reads
the run left in WORK), then, for each water level gauge (gauges/level_x1.csv, ...), over the
window [--t0, --t1]:

- eta = level - its mean over the window, resampled on the gauge's mean interval;
- Hm0 = 4 sqrt(m0), m0 the variance of eta (the whole spectrum's zeroth moment);
- m0 over the generated band [0.5 fp, 3 fp] alone (Hm0_band), from the periodogram of the
  whole window (so that it is the part of the same variance);
- the spectral density by Welch's method (Hann windows of --segment seconds, half overlap)
  for the plot, and its peak period Tp;
- the same for the theoretical linear elevation the generator writes for the gauge's x
  (wavemaker_10.csv, _2, _3: the <savemotion> rows of the case, in the gauges' order), the sum
  of the same components with the same phases: its Hm0 over the same window is what a perfect
  flume would read there, so measured / theory isolates the flume's error from the sampling
  variability of a finite record, and theory / Hs shows that variability. The case uses the
  `regular` discretisation: its components are odd multiples of df/2 (df the bin width), so
  over a window of 2/df (48 s for the case's 50 components) they are orthogonal and the
  generator's series has Hm0 = Hs exactly; the default window [10, 58] s is one such.

Targets from the case: Hs, Tp, gamma of its <piston_spectrum>. Exits 1 when Hm0 is not within
--hm0-tol (relative) of Hs at every gauge checked (--check), 2 on a failed or missing run.
Writes OUT/irregular_waves.csv (one row per gauge), OUT/irregular_waves_bands.csv (per gauge and
frequency band: the band's share of the generator's m0 and the amplitude ratio SPH / generator
there, from the two periodograms over the window: which frequencies lose height) and
OUT/irregular_waves.png (spectra against the target JONSWAP density, and an excerpt of the
records).

Runs with /usr/bin/python3 (Debian's python3-numpy, python3-matplotlib).
"""
import argparse
import csv
import math
import pathlib
import subprocess
import sys
import xml.etree.ElementTree as ET

import numpy as np

sys.path.insert(0, str(pathlib.Path(__file__).resolve().parents[2] / "scripts/pylib"))
from runs import RunError, run_is_current, write_case  # noqa: E402

SOURCE_DIR = pathlib.Path(__file__).resolve().parents[2]
DEFAULT_CASE = SOURCE_DIR / "cases/waveflume2d/waveflume2d_irregular_Def.xml"


def read_columns(path, columns):
    """The named columns (by position in `columns`: index or header name) of a CSV file."""
    with open(path) as f:
        header = f.readline().strip().split(",")
        data = np.loadtxt(f, delimiter=",", ndmin=2)
    idx = [c if isinstance(c, int) else header.index(c) for c in columns]
    return [data[:, i] for i in idx]


def jonswap(f, hs, tp, gamma):
    """The target density on [0.5 fp, 3 fp], normalised there to Hs^2 / 16 (docs/WAVES.md)."""
    fp = 1.0 / tp

    def shape(x):
        sigma = np.where(x <= fp, 0.07, 0.09)
        return x ** -5 * np.exp(-1.25 * (fp / x) ** 4) * gamma ** np.exp(-((x - fp) ** 2) / (2 * sigma ** 2 * fp ** 2))

    band = np.linspace(0.5 * fp, 3 * fp, 20001)
    c = hs * hs / 16 / np.trapz(shape(band), band)
    return np.where((f >= 0.5 * fp) & (f <= 3 * fp), c * shape(np.maximum(f, 1e-9)), 0.0)


def welch(eta, dt, segment):
    """One-sided spectral density of eta (m^2/Hz) by Welch's method, Hann, half overlap."""
    n = int(round(segment / dt))
    n = min(n, len(eta))
    step = n // 2
    w = np.hanning(n)
    scale = dt / np.sum(w * w)
    acc, count = np.zeros(n // 2 + 1), 0
    for s in range(0, len(eta) - n + 1, step):
        x = eta[s:s + n] - eta[s:s + n].mean()
        acc += np.abs(np.fft.rfft(x * w)) ** 2
        count += 1
    psd = acc * scale / count
    psd[1:-1] *= 2
    return np.fft.rfftfreq(n, dt), psd


def analyse(t, level, t0, t1, segment, fp):
    """Hm0, Hm0 over the band, Tp and the spectrum of a level record over [t0, t1]."""
    keep = (t >= t0) & (t <= t1)
    t, level = t[keep], level[keep]
    dt = float(np.mean(np.diff(t)))
    grid = np.arange(t[0], t[-1], dt)
    eta = np.interp(grid, t, level)
    eta -= eta.mean()
    f, s = welch(eta, dt, segment)
    # The periodogram of the whole window: its sum is the variance (Parseval), so the band's part
    # is a part of the same m0.
    spectrum = np.abs(np.fft.rfft(eta)) ** 2 / len(eta) ** 2
    spectrum[1:] *= 2
    freq = np.fft.rfftfreq(len(eta), dt)
    band = (freq >= 0.5 * fp) & (freq <= 3 * fp)
    return {
        "hm0": 4 * float(np.std(eta)),
        "hm0_band": 4 * math.sqrt(float(np.sum(spectrum[band]))),
        "tp": 1.0 / f[1:][np.argmax(s[1:])],
        "f": f, "s": s, "t": grid, "eta": eta, "freq": freq, "periodogram": spectrum,
    }


# Frequency bands, in units of fp, of the per-band amplitude ratio SPH / generator.
BANDS = [(0.5, 0.85), (0.85, 1.1), (1.1, 1.35), (1.35, 1.6), (1.6, 2.0), (2.0, 3.0)]


def band_ratios(m, th, fp):
    """For each band: its share of the generator's m0 and sqrt(m0 SPH / m0 generator) there,
    from the two records' periodograms over the same window: which frequencies lose height."""
    out = []
    for lo, hi in BANDS:
        sel = lambda r: (r["freq"] >= lo * fp) & (r["freq"] < hi * fp)  # noqa: E731
        e_th = float(np.sum(th["periodogram"][sel(th)]))
        e_m = float(np.sum(m["periodogram"][sel(m)]))
        share = e_th / float(np.sum(th["periodogram"][1:]))
        out.append((lo, hi, share, math.sqrt(e_m / e_th) if e_th > 0 else float("nan")))
    return out


def main():
    p = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument("--gencase", default=str(SOURCE_DIR / "build/release/gencase/gencase"))
    p.add_argument("--solver", default=str(SOURCE_DIR / "build/release/solver/solver"))
    p.add_argument("--case", default=str(DEFAULT_CASE))
    p.add_argument("--work", required=True, help="folder for the case copy and the run dir")
    p.add_argument("--out", required=True, help="folder for the CSV file and the plot")
    p.add_argument("--dp", type=float, default=None, help="particle spacing (default: the case's)")
    p.add_argument("--threads", type=int, default=0)
    p.add_argument("--reuse", action="store_true", help="analyse the finished run in WORK")
    p.add_argument("--gauges", default="level_x1,level_x2,level_x3")
    p.add_argument("--theory", default="wavemaker_10.csv,wavemaker_10_2.csv,wavemaker_10_3.csv",
                   help="the generator's elevation file for each gauge, in the same order")
    p.add_argument("--t0", type=float, default=10.0, help="start of the analysis window, s")
    p.add_argument("--t1", type=float, default=58.0, help="end of the analysis window, s")
    p.add_argument("--segment", type=float, default=20.48, help="Welch segment length, s")
    p.add_argument("--hm0-tol", type=float, default=0.10)
    p.add_argument("--check", default="level_x1,level_x2,level_x3", help="gauges held to --hm0-tol")
    a = p.parse_args()
    work, out = pathlib.Path(a.work), pathlib.Path(a.out)
    work.mkdir(parents=True, exist_ok=True)
    out.mkdir(parents=True, exist_ok=True)

    root = ET.parse(a.case).getroot()
    paddle = root.find("execution/special/wavepaddles/piston_spectrum")
    if paddle is None:
        print(f"{a.case}: no <piston_spectrum> under <execution><special><wavepaddles>", file=sys.stderr)
        return 2
    hs = float(paddle.find("waveheight").get("value"))
    tp = float(paddle.find("waveperiod").get("value"))
    gamma = float(paddle.find("peakcoef").get("value"))
    tmax = float(next(e.get("value") for e in root.iter("parameter") if e.get("key") == "TimeMax"))
    dp = a.dp or float(root.find("casedef/geometry/definition").get("dp"))
    if not a.t0 < a.t1 <= tmax:
        print(f"the window [{a.t0:g}, {a.t1:g}] s is not inside the run (TimeMax {tmax:g} s)", file=sys.stderr)
        return 2

    xml_path = work / "waveflume2d_irregular_Def.xml"
    xml_text = write_case(pathlib.Path(a.case), dp, xml_path)
    run = work / "run"
    if a.reuse:
        if not run_is_current(run, xml_text, tmax, []):
            print(f"{run}: no finished run of this case and dp to reuse (run without --reuse)", file=sys.stderr)
            return 2
    else:
        for cmd in ([a.gencase, "-q", str(xml_path), str(run)],
                    [a.solver, str(run), "-q", "--threads", str(a.threads)]):
            print("+", " ".join(cmd), flush=True)
            if subprocess.run(cmd).returncode != 0:
                print(f"{cmd[0]} failed", file=sys.stderr)
                return 2
        (run / "source_Def.xml").write_bytes(xml_text)  # what --reuse checks

    fp = 1.0 / tp
    check = set(a.check.split(",")) if a.check else set()
    rows, results, ok = [], {}, True
    for name, theory_file in zip(a.gauges.split(","), a.theory.split(",")):
        t, xs, z = read_columns(run / "gauges" / (name + ".csv"), [0, 1, 3])
        tt, eta_t = read_columns(run / theory_file, ["time_s", "elevation_m"])
        x = float(xs[0])
        m = analyse(t, z, a.t0, a.t1, a.segment, fp)
        th = analyse(tt, eta_t, a.t0, a.t1, a.segment, fp)
        err_hs, err_th = m["hm0"] / hs - 1, m["hm0"] / th["hm0"] - 1
        good = name not in check or abs(err_hs) <= a.hm0_tol
        ok &= good
        results[name] = (x, m, th)
        rows.append([name, x, m["hm0"], m["hm0_band"], m["tp"], th["hm0"], th["tp"], hs, err_hs, err_th])
        print(f"{name} (x = {x:g} m): Hm0 {m['hm0']:.4f} m ({100 * err_hs:+.1f} % of Hs {hs:g}; "
              f"{100 * err_th:+.1f} % of the generator's {th['hm0']:.4f} m), in the band {m['hm0_band']:.4f} m, "
              f"Tp {m['tp']:.3f} s (generator {th['tp']:.3f} s){'' if good else '  FAIL'}")
    band_rows = []
    for name, (x, m, th) in results.items():
        ratios = band_ratios(m, th, fp)
        print(f"  {name}: amplitude SPH / generator by band (f/fp: share of m0, ratio): " +
              ", ".join(f"{lo:g}-{hi:g}: {100 * share:.1f} % {ratio:.3f}" for lo, hi, share, ratio in ratios))
        band_rows += [[name, x, lo, hi, share, ratio] for lo, hi, share, ratio in ratios]
    with open(out / "irregular_waves_bands.csv", "w", newline="") as f:
        w = csv.writer(f)
        w.writerow(["gauge", "x_m", "f_over_fp_lo", "f_over_fp_hi", "generator_m0_share", "amplitude_ratio_sph_over_generator"])
        w.writerows(band_rows)
    with open(out / "irregular_waves.csv", "w", newline="") as f:
        w = csv.writer(f)
        w.writerow(["gauge", "x_m", "Hm0_m", "Hm0_band_m", "Tp_s", "Hm0_generator_m", "Tp_generator_s",
                    "Hs_m", "Hm0_rel_error_vs_Hs", "Hm0_rel_error_vs_generator"])
        w.writerows(rows)
    try:
        import matplotlib
        matplotlib.use("Agg")
        import matplotlib.pyplot as plt
    except ImportError:
        return 0 if ok else 1
    fig, ax = plt.subplots(2, len(results), figsize=(4.2 * len(results), 6.4), squeeze=False)
    for col, (name, (x, m, th)) in enumerate(results.items()):
        f = np.linspace(0.01, 3.5 * fp, 500)
        axis = ax[0, col]
        axis.plot(f, jonswap(f, hs, tp, gamma), "k:", label=f"target JONSWAP (Hs {hs:g} m)")
        axis.plot(th["f"], th["s"], c="0.5", label=f"generator at x, Hm0 {th['hm0']:.4f}")
        axis.plot(m["f"], m["s"], c="C0", label=f"SPH gauge, Hm0 {m['hm0']:.4f}")
        axis.set_xlim(0, 3.5 * fp)
        axis.set_xlabel("f [Hz]")
        axis.set_ylabel("S [m²/Hz]")
        axis.set_title(f"{name}, x = {x:g} m")
        axis.legend(fontsize=7)
        axis = ax[1, col]
        show = (m["t"] >= a.t0) & (m["t"] <= a.t0 + 15)
        show_t = (th["t"] >= a.t0) & (th["t"] <= a.t0 + 15)
        axis.plot(th["t"][show_t], th["eta"][show_t], c="0.5", lw=0.8, label="generator")
        axis.plot(m["t"][show], m["eta"][show], c="C0", lw=0.8, label="SPH")
        axis.set_xlabel("t [s]")
        axis.set_ylabel("eta [m]")
        axis.legend(fontsize=7)
    fig.suptitle(f"irregular waves, dp {dp:g} m, window {a.t0:g}-{a.t1:g} s")
    fig.tight_layout()
    fig.savefig(out / "irregular_waves.png", dpi=110)
    return 0 if ok else 1


if __name__ == "__main__":
    try:
        sys.exit(main())
    except RunError as e:
        print(e, file=sys.stderr)
        sys.exit(2)
