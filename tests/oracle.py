"""An independent solution of docs/model.md's landing, for the tests only.

Written from the equations, not from spinup_cli's code, and integrated with
scipy's DOP853. Shares no function with the package under test.
"""

import math

import numpy as np
from scipy.integrate import solve_ivp

B747 = dict(
    m=295743.0,
    n=16,
    k=5.0e6,
    c=5.473e6,
    g=9.81,
    R=0.622,
    kt=1.7e6,
    mt=110.0,
    rr=0.255,
    mr=74.4,
    s0=1.0,
    s1=0.1487,
    s2=0.0038,
    muc=0.5,
    mus=0.9,
    vs=12.5,
)


def inertia(p=B747):
    return p["mt"] * p["R"] ** 2 + p["mr"] / 2 * p["rr"] ** 2 + p["mr"] / 2 * p["rr"] ** 2 / 2


def static_radius(p=B747):
    return p["R"] - p["m"] * p["g"] / p["n"] / p["kt"] / 3


def model(s0, v, sink, vertical_load="gear", limit=1.0, p=B747, energy=False):
    """The landing as scipy takes it: ``(rhs, contact, y0)``, from docs/model.md.

    energy: also integrate the friction power F_x v_r and the drag's power
    F_x v (two more states; without them, the model the benchmarks time).
    """
    I = inertia(p)
    r_static = static_radius(p)

    def contact(y):
        z, zd, w, zt = y[:4]
        if vertical_load == "gear":
            F = max((p["c"] * zd + p["k"] * z) / p["n"], 0.0)
        else:
            F = p["m"] * p["g"] / p["n"]
        re = p["R"] - F / p["kt"] / 3
        vr = v - re * w
        gs = p["muc"] + (p["mus"] - p["muc"]) * math.exp(-math.sqrt(abs(vr / p["vs"])))
        dzt = vr - p["s0"] * abs(vr) * zt / gs
        mu = min(max(p["s0"] * zt + p["s1"] * dzt + p["s2"] * vr, -limit), limit)
        return F, re, vr / v, dzt, mu

    def rhs(t, y):
        F, re, lam, dzt, mu = contact(y)
        z, zd = y[0], y[1]
        rates = [
            zd,
            p["g"] - (p["c"] * zd + p["k"] * z) / p["m"],
            mu * F * re / I,
            dzt,
            F * abs(lam),
        ]
        if energy:
            rates += [mu * F * lam * v, mu * F * v]  # F_x v_r, and the drag's power F_x v
        return rates

    y0 = [0.0, sink, (1 - s0) * v / r_static, 0.0, 0.0]
    return rhs, contact, y0 + [0.0, 0.0] if energy else y0


def landing(
    s0,
    v,
    sink,
    vertical_load="gear",
    limit=1.0,
    rtol=1e-12,
    atol=1e-12,
    p=B747,
    duration=2.0,
):
    """Wear, spin-up time, peaks, friction energy, the wheel's energy and the
    drag's work of one landing, by DOP853. Peaks over a fine grid of the dense
    output and the solver's own steps."""
    rhs, contact, y0 = model(s0, v, sink, vertical_load, limit, p, energy=True)

    def spun_up(t, y):
        return abs(contact(y)[2]) - 0.01

    spun_up.direction = -1
    sol = solve_ivp(
        rhs,
        (0, duration),
        y0,
        method="DOP853",
        rtol=rtol,
        atol=atol,
        events=spun_up,
        dense_output=True,
    )
    assert sol.success, sol.message
    if abs(contact(y0)[2]) <= 0.01:
        t_spin = 0.0
    else:
        t_spin = sol.t_events[0][0] if len(sol.t_events[0]) else float("nan")
    times = np.union1d(sol.t, np.linspace(0, duration, 20001))
    states = sol.sol(times).T
    obs = [contact(y) for y in states]
    drag = np.array([abs(o[4]) * o[0] for o in obs])
    w0, w1 = y0[2], sol.y[2, -1]
    return dict(
        wear=sol.y[4, -1],
        spinup_time=t_spin,
        peak_load=max(o[0] for o in obs),
        peak_friction=max(abs(o[4]) for o in obs),
        peak_drag=drag.max(),
        peak_drag_time=times[drag.argmax()],
        friction_energy=sol.y[5, -1],
        wheel_energy=0.5 * inertia(p) * (w1**2 - w0**2),
        drag_work=sol.y[6, -1],
    )
