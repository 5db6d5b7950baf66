"""Solvers of the DC motor exercises (section 1.1 of the notes)."""

from __future__ import annotations

import math

from grader.robotics import motors

from .base import Solution, Step, solver
from .format import latex_number as n

RPM = 60.0 / (2.0 * math.pi)


@solver(
    "motors.steady_state",
    inputs=("V", "R", "k", "tau_load"),
    outputs=("current", "speed_rpm", "back_emf", "no_load_rpm", "speed_rad_s", "speed_no_drop_rpm"),
)
def steady_state(p):
    """Steady state of a DC motor with k_t = k_v = k under a constant load torque."""
    V, R, k, tau_L = (float(p[x]) for x in ("V", "R", "k", "tau_load"))
    s = motors.steady_state(V, R, k, k, tau_load=tau_L)
    w0 = motors.no_load_speed(V, k)
    steps = [
        Step("Torque balance at constant speed", r"k_t\,i = \tau_L \;\Rightarrow\; i = \frac{\tau_L}{k_t}",
             rf"= \frac{{{n(tau_L)}}}{{{n(k)}}} = {n(s.current)}\ \mathrm{{A}}"),
        Step("Armature equation at constant current", r"V = R\,i + k_v\,\omega \;\Rightarrow\; \omega = \frac{V - R\,i}{k_v}",
             rf"= \frac{{{n(V)} - {n(R)} \cdot {n(s.current)}}}{{{n(k)}}} = {n(s.speed)}\ \mathrm{{rad/s}} = {n(s.speed * RPM)}\ \mathrm{{rpm}}"),
        Step("Back emf", r"v_{emf} = k_v\,\omega", rf"= {n(k)} \cdot {n(s.speed)} = {n(s.back_emf)}\ \mathrm{{V}}"),
        Step("No-load speed", r"\omega_0 = V / k_v", rf"= {n(V)} / {n(k)} = {n(w0)}\ \mathrm{{rad/s}} = {n(w0 * RPM)}\ \mathrm{{rpm}}"),
    ]
    answers = {"current": s.current, "speed_rpm": s.speed * RPM, "back_emf": s.back_emf, "no_load_rpm": w0 * RPM,
               "speed_rad_s": s.speed, "speed_no_drop_rpm": w0 * RPM}
    return Solution(answers, steps)
