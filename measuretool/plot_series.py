"""Plots a measuretool CSV series: one panel per variable (all points in it), one per
free-surface line, one per --maxz column and per --flow quantity (crossed, discharge); or a
force series (computeforces --plot, or a <force> gauge's RUNDIR/gauges/NAME.csv): the force's
components in one panel, the moment's in another. Run by measuretool --plot as
/usr/bin/python3 -c SCRIPT CSV PNG (the text
of this file is built into measuretool); also usable on its own:
/usr/bin/python3 measuretool/plot_series.py series.csv series.png

Given the solver's floating body series instead (RUNDIR/floating/mkMK.csv, one or more, as
measuretool --bodies-plot passes them), plots the bodies together: the centre's displacement, velocity, angular
velocity, angles, fluid force and torque, contact force and torque, one panel each, dropping
the panels that are zero throughout:
/usr/bin/python3 measuretool/plot_series.py RUN/floating/mk*.csv bodies.png
"""

import csv
import math
import re
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

FORCE_COLUMN = re.compile(r"^([fm])([xyz]) \[(.*)\]$")
POINT_COLUMN = re.compile(r"^p(\d+) (velx|vely|velz|rho|press|mass|kcorr) \[(.*)\]$")
PARTICLE_COLUMN = re.compile(r"^(.+) (zmax|beyond|crossed|discharge) \[(.*)\]$")
SWL_COLUMN = re.compile(r"^(.+) ([xyz]) \[m\]$")
TITLES = {"velx": "velocity x", "vely": "velocity y", "velz": "velocity z",
          "rho": "density", "press": "pressure", "mass": "interpolated mass",
          "kcorr": "kernel sum", "force": "fluid force", "moment": "moment"}
MAX_LEGEND = 12


def number(text):
    try:
        return float(text)
    except ValueError:
        return math.nan  # the dummy, whatever its text


def main(csv_path, png_path):
    with open(csv_path, newline="") as f:
        rows = list(csv.reader(f))
    if not rows:
        sys.exit(f"{csv_path}: empty")
    header, data = rows[0], [[number(v) for v in r] for r in rows[1:] if r]
    columns = list(zip(*data)) if data else [[] for _ in header]
    time = columns[0]

    panels = {}  # variable -> (unit, [(label, values)])
    swl = {}  # line name -> {axis: values}
    for name, values in zip(header[1:], columns[1:]):
        m = FORCE_COLUMN.match(name)  # a force series: computeforces, a <force> gauge
        if m:
            var = "force" if m.group(1) == "f" else "moment"
            unit_series = panels.setdefault(var, (m.group(3), []))
            unit_series[1].append((f"{m.group(1)}{m.group(2)}", values))
            continue
        m = PARTICLE_COLUMN.match(name)  # --maxz columns, --flow sections
        if m and m.group(2) != "beyond":  # (the volume beyond: crossed holds its change)
            panels.setdefault(f"{m.group(1)}: {m.group(2)}", (m.group(3), []))[1].append((m.group(1), values))
            continue
        if m:
            continue
        m = POINT_COLUMN.match(name)
        if m:
            unit_series = panels.setdefault(m.group(2), (m.group(3), []))
            unit_series[1].append((f"p{m.group(1)}", values))
            continue
        m = SWL_COLUMN.match(name)
        if m:
            swl.setdefault(m.group(1), {})[m.group(2)] = values

    def varies(values):
        finite = [v for v in values if not math.isnan(v)]
        return bool(finite) and (max(finite) - min(finite) > 0 or max(map(abs, finite)) > 0)

    # Drop panels whose every series is zero or dummy (vely in 2D).
    panels = {k: v for k, v in panels.items() if any(varies(s) for _, s in v[1])}
    count = len(panels) + len(swl)
    if count == 0:
        sys.exit(f"{csv_path}: no series to plot")
    fig, axes = plt.subplots(count, 1, figsize=(9, 2.6 * count + 0.6), sharex=True,
                             squeeze=False)
    axes = [a[0] for a in axes]
    for ax, (var, (unit, series)) in zip(axes, panels.items()):
        for label, values in series:
            ax.plot(time, values, label=label, lw=1.0 if len(series) <= MAX_LEGEND else 0.5)
        ax.set_ylabel(f"{TITLES.get(var, var)} [{unit}]")
        if len(series) <= MAX_LEGEND:
            ax.legend(fontsize="small", ncol=min(len(series), 6))
        ax.grid(alpha=0.3)
    for ax, (name, coords) in zip(axes[len(panels):], swl.items()):
        # The coordinate the surface moves along: the one that varies most (z on a tie).
        def spread(axis):
            finite = [v for v in coords.get(axis, []) if not math.isnan(v)]
            return max(finite) - min(finite) if finite else -1.0
        axis = max(["z", "x", "y"], key=spread)
        ax.plot(time, coords[axis], color="tab:blue")
        ax.set_ylabel(f"{name}: surface {axis} [m]")
        ax.grid(alpha=0.3)
    axes[-1].set_xlabel("time [s]")
    # (a temporary CSV, written for the plot alone, is named after the PNG)
    title = csv_path.split("/")[-1]
    fig.suptitle(png_path.split("/")[-1].removesuffix(".png") if ".tmp" in title else title)
    fig.tight_layout()
    fig.savefig(png_path, dpi=120, format="png")


BODY_PANELS = (("centre - start [m]", ("cx", "cy", "cz")), ("velocity [m/s]", ("vx", "vy", "vz")),
               ("angular velocity [rad/s]", ("wx", "wy", "wz")),
               ("roll, pitch, yaw [deg]", ("roll", "pitch", "yaw")),
               ("fluid force [N]", ("fx", "fy", "fz")), ("fluid torque [N m]", ("tx", "ty", "tz")),
               ("contact force [N]", ("cfx", "cfy", "cfz")),
               ("contact torque [N m]", ("ctx", "cty", "ctz")))


def is_body_series(path):
    with open(path, newline="") as f:
        return f.readline().startswith("time;cx;cy;cz;")


def bodies(csv_paths, png_path):
    """The floating bodies' series of csv_paths together in one figure."""
    series = []
    for path in csv_paths:
        with open(path, newline="") as f:
            rows = [r for r in csv.reader(f, delimiter=";") if r]
        if len(rows) < 2:
            sys.exit(f"{path}: no rows to plot")
        header = rows[0]
        columns = {name: [number(r[k]) for r in rows[1:]] for k, name in enumerate(header)}
        missing = [c for _, names in BODY_PANELS for c in names if c not in columns]
        if missing:
            sys.exit(f"{path}: not a floating body series (no column {missing[0]})")
        for c in ("cx", "cy", "cz"):  # displacements: a body moves little against where it is
            columns[c] = [v - columns[c][0] for v in columns[c]]
        series.append((path.split("/")[-1].removesuffix(".csv"), columns))

    def varies(values):
        return any(v != 0 and not math.isnan(v) for v in values)

    panels = [(title, [c for c in names if any(varies(s[c]) for _, s in series)])
              for title, names in BODY_PANELS]
    panels = [(title, names) for title, names in panels if names]
    fig, axes = plt.subplots(len(panels), 1, figsize=(9, 2.2 * len(panels) + 0.6), sharex=True,
                             squeeze=False)
    for ax, (title, names) in zip((a[0] for a in axes), panels):
        for label, s in series:
            for c in names:
                ax.plot(s["time"], s[c], lw=1.0, label=f"{label} {c}" if len(series) > 1 else c)
        ax.set_ylabel(title)
        ax.legend(fontsize="small", ncol=min(6, len(names) * len(series)))
        ax.grid(alpha=0.3)
    axes[-1][0].set_xlabel("time [s]")
    fig.suptitle(", ".join(label for label, _ in series))
    fig.tight_layout()
    fig.savefig(png_path, dpi=120, format="png")


if __name__ == "__main__":
    if len(sys.argv) < 3:
        sys.exit("usage: plot_series.py SERIES.csv OUT.png, or plot_series.py mkMK.csv [...] OUT.png")
    if is_body_series(sys.argv[1]):
        bodies(sys.argv[1:-1], sys.argv[-1])
    elif len(sys.argv) != 3:
        sys.exit("usage: plot_series.py SERIES.csv OUT.png (one measuretool series)")
    else:
        main(sys.argv[1], sys.argv[2])
