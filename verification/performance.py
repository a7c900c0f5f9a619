"""Wall time per time step of the filament solver against the resolution N.

``python -m verification.performance`` prints, for a local and a non-local sedimentation
scene (the thesis's chapter-4 set-up), the wall time per step and its growth exponent
between successive N (expected ~1 for local scenes, whose cost is O(N), and ~2 for
non-local ones once the O(N^2) operator dominates the Python overhead).
"""

from __future__ import annotations

import argparse

import numpy as np

from solvers.filament import (
    Gravity,
    Resolution,
    Scene,
    SemiImplicitBDF2,
    StraightFilament,
    simulate,
)

__all__ = ["step_cost", "cost_table", "main"]


def step_cost(N: int, hydrodynamics: str, steps: int = 200) -> float:
    """Seconds per step of a bending, sedimenting filament (beta = 1, theta0 = pi/4)."""
    scene = Scene(gravity=Gravity(beta=1.0), hydrodynamics=hydrodynamics,
                  initial=StraightFilament(angle=-np.pi / 4))
    dt = 1e-3
    result = simulate(scene, Resolution(N=N, dt=dt), t_end=steps * dt,
                      integrator=SemiImplicitBDF2(startup_doublings=0))
    return result.wall_time / result.steps


def cost_table(sizes=(32, 64, 128, 256, 512), steps: int = 200) -> list[dict]:
    rows = []
    for hydrodynamics in ("local", "nonlocal"):
        previous = None
        for N in sizes:
            seconds = step_cost(N, hydrodynamics, steps)
            exponent = None if previous is None else \
                float(np.log(seconds / previous[1]) / np.log(N / previous[0]))
            rows.append({"hydrodynamics": hydrodynamics, "N": N, "ms_per_step": 1e3 * seconds,
                         "exponent": exponent})
            previous = (N, seconds)
    return rows


def main(argv=None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--sizes", type=int, nargs="+", default=[32, 64, 128, 256, 512])
    parser.add_argument("--steps", type=int, default=200)
    args = parser.parse_args(argv)
    print(f"{'hydrodynamics':14s} {'N':>5s} {'ms/step':>9s} {'growth exponent':>16s}")
    for row in cost_table(tuple(args.sizes), args.steps):
        exp = "" if row["exponent"] is None else f"{row['exponent']:.2f}"
        print(f"{row['hydrodynamics']:14s} {row['N']:5d} {row['ms_per_step']:9.3f} {exp:>16s}")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
