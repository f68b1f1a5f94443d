#!/usr/bin/python3
"""The Table I gait of [UVPDW] and the l_T panel of its Fig. 10, through the Python module.

    PYTHONPATH=build/release/python /usr/bin/python3 examples/table1_fig10.py --out results/

prints the Table I gait (fixed point, period, speed, specific resistance, multipliers) and
writes table1_gait.png (angles over one step) and fig10_lT.png (walking speed against the
torso length l_T for R = 0.1 .. 0.4 m; stable gaits solid, unstable dashed), in about two
seconds. --quick uses two radii and coarse steps.
"""

import argparse
import os
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402

import gaitcont  # noqa: E402

TABLE1 = os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "data", "params",
                      "table1.yaml")


def table1_gait(params, out_dir):
    g = gaitcont.gait(params, sample_dt=0.002)
    if not g.converged:
        sys.exit(f"no Table I gait: {g.message}")
    print("Table I gait (torso_biped, psi = 0, phi = 0.01 rad)")
    for name, value in zip(g.section, g.fixed_point):
        print(f"  {name:<10} = {value:+.12f}")
    print(f"  period T = {g.period:.9f} s, step length = {g.step_length:.9f} m, "
          f"speed = {g.speed:.9f} m/s")
    print(f"  specific resistance = {g.specific_resistance:.12f} (tan(phi) = {np.tan(0.01):.12f})")
    print("  multipliers: " + ", ".join(f"{m:.6g}" for m in g.multipliers)
          + f" -> {'stable' if g.stable else 'unstable'}")

    tr = g.trajectory
    fig, (ax1, ax2) = plt.subplots(2, 1, figsize=(6, 5), sharex=True)
    for col in ("theta1", "theta2", "theta3"):
        ax1.plot(tr["t"], tr[col], label=col)
    ax1.set_ylabel("angle (rad)")
    ax1.legend()
    for col in ("u1", "u2"):
        ax2.plot(tr["t"], tr[col], label=col)
    ax2.set_xlabel("t (s)")
    ax2.set_ylabel("torque (N m)")
    ax2.legend()
    fig.suptitle(f"Table I gait: one step, v = {g.speed:.4f} m/s")
    fig.tight_layout()
    path = os.path.join(out_dir, "table1_gait.png")
    fig.savefig(path, dpi=100)
    plt.close(fig)
    return path


def fig10_lT_panel(params, out_dir, radii, step):
    fig, ax = plt.subplots(figsize=(6, 4))
    for R in radii:
        # Walking from the default start fails at small R: start from a gait continued in R
        # from Table I's R = 0.3, as `gaitcont study fig10` does.
        guess = None
        if R != 0.3:
            to_R = gaitcont.branch(params, param="R", from_=0.3, to=R, step=0.05,
                                   detect_bifurcations=False)
            guess = to_R.z[-1] if to_R.points["value"][-1] == R else to_R.z[0]
        b = gaitcont.branch(params.replace(R=R), param="l_T", from_=0.0, to=1.0, start=0.3,
                            step=step, guess=guess)
        x, v, stable = b.points["value"], b.points["speed"], b.points["stable"] > 0
        line, = ax.plot(x, np.where(stable, v, np.nan), label=f"R = {R} m")
        ax.plot(x, np.where(stable, np.nan, v), "--", color=line.get_color())
        for e in b.events:
            if e.event == "period_doubling":
                ax.plot(e.value, e.speed, "o", color=line.get_color())
        print(f"  R = {R}: {len(b.points)} points, l_T in [{x.min():.3f}, {x.max():.3f}], "
              f"events: {', '.join(e.event for e in b.events)}")
    ax.set_xlabel("torso length l_T (m)")
    ax.set_ylabel("walking speed (m/s)")
    ax.set_title("Fig. 10, l_T panel (solid: stable; o: period doubling)")
    ax.legend()
    fig.tight_layout()
    path = os.path.join(out_dir, "fig10_lT.png")
    fig.savefig(path, dpi=100)
    plt.close(fig)
    return path


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--out", default=".", help="directory of the PNG files")
    parser.add_argument("--params", default=TABLE1, help="parameter file (Table I)")
    parser.add_argument("--quick", action="store_true", help="coarse steps, two radii")
    args = parser.parse_args()
    os.makedirs(args.out, exist_ok=True)
    params = gaitcont.Params(args.params)
    print("wrote", table1_gait(params, args.out))
    radii = [0.2, 0.3] if args.quick else [0.1, 0.2, 0.3, 0.4]
    step = 0.1 if args.quick else 1.0 / 60.0
    print("Fig. 10, l_T panel")
    print("wrote", fig10_lT_panel(params, args.out, radii, step))


if __name__ == "__main__":
    main()
