"""What the validation scripts share to make and reuse their runs: the case copy at a given dp
and the test of whether a finished run can be reused."""
import json
import re
import shutil
import subprocess
import xml.etree.ElementTree as ET
from pathlib import Path


class RunError(Exception):
    pass


def run_steps(steps, run_dir: Path) -> None:
    """Runs each command of `steps` (gencase, then the solver on run_dir), echoed; raises RunError
    when one cannot start or exits non-zero, with the last 20 lines of run_dir/run.log."""
    for cmd in steps:
        print("+", " ".join(cmd), flush=True)
        try:
            result = subprocess.run(cmd)
        except OSError as e:
            raise RunError(f"cannot run {cmd[0]}: {e}") from e
        if result.returncode != 0:
            log = Path(run_dir) / "run.log"
            tail = log.read_text().splitlines()[-20:] if log.exists() else []
            raise RunError(f"{cmd[0]} exited {result.returncode}\n" + "\n".join(tail))


def set_parameter(text: str, key: str, value) -> str:
    """The case XML text with <parameter key="KEY"> set to value; exactly one such element."""
    new, n = re.subn(r'(<parameter key="%s" value=")[^"]*(")' % key, r"\g<1>%s\g<2>" % value, text)
    if n != 1:
        raise RunError(f"the case has {n} <parameter key=\"{key}\"> elements, expected 1")
    return new


def put_parameter(text: str, key: str, value) -> str:
    """The case XML text with <parameter key="KEY"> set to value, added at the end of
    <parameters> when the case has none."""
    if re.search(r'<parameter key="%s"' % key, text):
        return set_parameter(text, key, value)
    new, n = re.subn(r"(\s*)</parameters>", r'\g<1>    <parameter key="%s" value="%s" />\g<1></parameters>' % (key, value),
                     text, count=1)
    if n != 1:
        raise RunError("the case has no </parameters> to add %s to" % key)
    return new


def set_dp(text: str, dp: float) -> str:
    """The case XML text with <definition dp> set to dp."""
    new, n = re.subn(r'<definition dp="[^"]*"', '<definition dp="%g"' % dp, text)
    if n != 1:
        raise RunError("the case has no single <definition dp=...>")
    return new


def set_level_gauges(text: str, xs) -> str:
    """The case XML text with the gauges after <gauges><default> replaced by water-level gauges
    g01, g02, ... at the x of `xs` (vertical lines from z = 0.05 to 0.55 m, coefdp 0.25)."""
    gauges = "".join(
        f'<swl name="g{k + 1:02d}"><point0 x="{x:g}" y="0" z="0.05" /><point2 x="{x:g}" y="0" z="0.55" />'
        f'<pointdp coefdp="0.25" /></swl>\n'
        for k, x in enumerate(xs)
    )
    new, n = re.subn(r"(<gauges>.*?</default>).*?(</gauges>)", lambda m: m.group(1) + "\n" + gauges + m.group(2),
                     text, flags=re.S)
    if n != 1:
        raise RunError("the case has no <gauges> with a <default>")
    return new


def write_case(case: Path, dp: float, dest: Path) -> bytes:
    """Writes the case XML with <definition dp> set to dp; returns the bytes written."""
    parser = ET.XMLParser(target=ET.TreeBuilder(insert_comments=True))
    tree = ET.parse(case, parser)
    definition = tree.getroot().find("casedef/geometry/definition")
    if definition is None:
        raise RunError(f"{case}: no <casedef><geometry><definition> element to set dp on")
    definition.set("dp", repr(dp))
    text = ET.tostring(tree.getroot(), encoding="unicode").encode()
    dest.write_bytes(text)
    return text


def run_is_current(run_dir: Path, xml_text: bytes, tmax: float, binaries) -> bool:
    """A finished run that reached tmax, made from the same XML, newer than the binaries."""
    info_path, src_copy = run_dir / "run.json", run_dir / "source_Def.xml"
    if not info_path.exists() or not src_copy.exists() or src_copy.read_bytes() != xml_text:
        return False
    try:
        info = json.loads(info_path.read_text())
    except json.JSONDecodeError:
        return False
    if info.get("exit_reason") != "finished" or info.get("sim_time", 0) < tmax - 1e-9:
        return False
    made = info_path.stat().st_mtime
    return all(Path(b).stat().st_mtime < made for b in binaries)


def water_lost(run_dir: Path, max_lost: float) -> str:
    """What the finished run in run_dir excluded (run.json), as one line, or '' when nothing.
    Raises RunError when it is more than max_lost of the fluid particles: an analysis that
    takes the water's volume as given would no longer measure what it says."""
    info = json.loads((run_dir / "run.json").read_text())
    excluded = info.get("excluded", {})
    if not excluded:
        return ""
    fraction = sum(excluded.values()) / info["fluid_particles"]
    what = (f"{run_dir}: the run excluded {', '.join(f'{n} {why}' for why, n in excluded.items())}, "
            f"{fraction:.2%} of the fluid (run.log has each one)")
    if fraction > max_lost:
        raise RunError(f"{what}: water has left the flume; find where it leaves (the particles' last positions) "
                       "and close the gap, or allow the loss with --max-lost")
    return what



def case_time_max(case: Path) -> float:
    """The case XML's TimeMax parameter."""
    for p in ET.parse(case).getroot().iter("parameter"):
        if p.get("key") == "TimeMax":
            return float(p.get("value"))
    raise RunError(f"{case}: no <parameter key=\"TimeMax\">")


def run_or_reuse(case: Path, run_dir: Path, gencase: str, solver: str, threads: int, tmax: float,
                 rerun: bool = False, solver_args=()) -> Path:
    """Runs gencase and the solver (to tmax, with solver_args) on the case XML into run_dir, or
    reuses the finished run there when it is current (run_is_current); keeps the XML as
    run_dir/source_Def.xml."""
    xml_text = Path(case).read_bytes()
    if not rerun and run_is_current(run_dir, xml_text, tmax, [gencase, solver]):
        print(f"[{run_dir.name}] reusing the finished run in {run_dir}")
        return run_dir
    shutil.rmtree(run_dir, ignore_errors=True)
    run_dir.parent.mkdir(parents=True, exist_ok=True)
    cmd = [solver, str(run_dir), "--threads", str(threads), "-q", "--tmax", repr(tmax)]
    run_steps(([gencase, "-q", str(case), str(run_dir)], cmd + list(solver_args)), run_dir)
    (run_dir / "source_Def.xml").write_bytes(xml_text)
    return run_dir


def read_series_csv(path: Path, sep: str):
    """The columns of a CSV with a header line (the solver's floating/mkMK.csv with ";", its
    gauges with ","), by the header's names without their units ("swlz [m]" -> "swlz")."""
    import numpy as np
    with open(path) as f:
        header = f.readline().strip().split(sep)
    data = np.loadtxt(path, delimiter=sep, skiprows=1, ndmin=2)
    return {name.split(" ")[0]: data[:, i] for i, name in enumerate(header)}


def move_body_box(root, case: Path, point_xz, size_xz) -> None:
    """Sets the x and z of <point> and <size> of the case's one <drawbox comment="the body...">
    (a floating body the validation scripts move with dp)."""
    bodies = [b for b in root.iter("drawbox") if b.get("comment", "").startswith("the body")]
    if len(bodies) != 1:
        raise RunError(f"{case}: expected one <drawbox comment=\"the body...\">, found {len(bodies)}")
    point, size = bodies[0].find("point"), bodies[0].find("size")
    point.set("x", repr(point_xz[0]))
    point.set("z", repr(point_xz[1]))
    size.set("x", repr(size_xz[0]))
    size.set("z", repr(size_xz[1]))
