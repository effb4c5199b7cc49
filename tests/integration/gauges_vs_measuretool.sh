#!/usr/bin/env bash
# The solver's run-time gauges and measuretool agree on the same particles: a short 2D dam
# break with two swl gauges, a velocity gauge, two maxz columns, a runup line along the floor
# (the front's tip) and a flow section, then measuretool on its parts with the same lines,
# point, columns, line and section. At every part time the swl positions, the columns' tops,
# the run-up tip and the volume beyond the section must be the same numbers (the same code on the same particles), the velocities equal to float rounding
# (measuretool prints floats with 9 significant digits), and the water must have crossed the
# section and risen at the column downstream.
#
# usage: gauges_vs_measuretool.sh GENCASE SOLVER MEASURETOOL CASE_DEF.xml WORKDIR
set -euo pipefail
gencase=$1 solver=$2 measuretool=$3 def=$4 work=$5
export OMP_WAIT_POLICY=PASSIVE
rm -rf "$work"
mkdir -p "$work"
"$gencase" -q "$def" "$work/run"
"$solver" "$work/run" -q --threads 2 --tmax 0.12 --tout 0.02
"$measuretool" "$work/run" -q --swl front=0.02,0,0.05:2.3,0,0.05:0.01 --swl level=0.3,0,0.01:0.3,0,1.4:0.01 \
  --point 0.5,0,0.1 --vars vel --maxz top_x0.3=0.3,0,0:1.4:0.02 --maxz top_x0.7=0.7,0,0:1.4 \
  --flow past_x0.65=0.65,0,0:1,0,0 --runup tip=0.3,0,0.05:2.3,0,0.05:0.03 --csv "$work/measuretool.csv"
/usr/bin/python3 - "$work" <<'PY'
import csv, math, sys
work = sys.argv[1]
def rows(path):
    with open(path) as f:
        r = list(csv.reader(f))
    return r[0], {float(x[0]): x for x in r[1:]}
_, mt = rows(work + "/measuretool.csv")
_, front = rows(work + "/run/gauges/front.csv")
_, level = rows(work + "/run/gauges/level_x0.3.csv")
_, vel = rows(work + "/run/gauges/vel_x0.5.csv")
_, top03 = rows(work + "/run/gauges/top_x0.3.csv")
_, top07 = rows(work + "/run/gauges/top_x0.7.csv")
_, past = rows(work + "/run/gauges/past_x0.65.csv")
_, tip = rows(work + "/run/gauges/tip.csv")
checked = 0
last = max(mt)
for t, m in mt.items():
    if t == last and t not in front:
        continue  # the final state: gauges are computed at step starts, and no step starts there
    assert t in front and t in level and t in vel, "no gauge row at part time %r" % t
    assert m[4:7] == front[t][1:4], "front at t %r: measuretool %s, gauge %s" % (t, m[4:7], front[t][1:4])
    assert m[7:10] == level[t][1:4], "level at t %r: measuretool %s, gauge %s" % (t, m[7:10], level[t][1:4])
    for c in range(3):
        a, b = float(m[1 + c]), float(vel[t][1 + c])
        assert abs(a - b) <= 1e-8 + 1e-7 * abs(b), "vel[%d] at t %r: measuretool %r, gauge %r" % (c, t, a, b)
    assert m[10] == top03[t][1] and m[11] == top07[t][1], "maxz at t %r: measuretool %s, gauges %s %s" % (t, m[10:12], top03[t][1], top07[t][1])
    # The volume beyond and what crossed: the same; the discharge over a different interval
    # (the gauge's rows every 0.01 s, the parts every 0.02 s).
    assert m[12:15] == tip[t][1:4], "runup at t %r: measuretool %s, gauge %s" % (t, m[12:15], tip[t][1:4])
    assert m[15:17] == past[t][1:3], "flow at t %r: measuretool %s, gauge %s" % (t, m[15:17], past[t][1:3])
    checked += 1
t_end = max(t for t in mt if t in past)
assert float(past[t_end][2]) > 0, "no water crossed x = 0.65 m by t %g" % t_end
assert float(top07[t_end][1]) > 0, "the column at x = 0.7 m stayed dry to t %g" % t_end
assert 0.65 < float(tip[t_end][1]) < 1.2, "the front's tip at x = %s at t %g" % (tip[t_end][1], t_end)
# The tip is the last particle, the swl front the interpolated surface beyond it: within a dp
# (docs/TOOLS.md: the front on a horizontal line lies 0.69 dp beyond the last particle in 2D).
lead = float(front[t_end][1]) - float(tip[t_end][1])
assert 0 <= lead <= 0.02, "the swl front %s m ahead of the runup tip at t %g (expected 0 to dp)" % (lead, t_end)
assert checked >= 3, "only %d part times compared" % checked
print("gauges and measuretool agree at %d part times (swl, maxz, runup and flow identical, velocity within "
      "float rounding); %s m^2 crossed x = 0.65 m, the water at x = 0.7 m %s m high, the tip at x = %s m"
      % (checked, past[t_end][2], top07[t_end][1], tip[t_end][1]))
PY
