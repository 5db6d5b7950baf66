"""DC motor equations (section 1.1 of the notes).

Armature (electrical) equation and rotor (mechanical) equation of a permanent-magnet
DC motor::

    V = R i + L di/dt + k_v w          (electrical)
    J dw/dt = k_t i - b w - tau_load   (mechanical)

with ``V`` the armature voltage [V], ``R`` the armature resistance [ohm], ``L`` the
armature inductance [H], ``i`` the armature current [A], ``k_v`` the back-emf
constant [V s/rad], ``w`` the rotor speed [rad/s], ``k_t`` the torque constant
[N m/A], ``J`` the rotor inertia [kg m^2], ``b`` the viscous friction [N m s/rad].
In SI units ``k_t == k_v`` for an ideal motor; both are kept separate here because
exercises often give them separately.
"""

from __future__ import annotations

from dataclasses import dataclass

__all__ = [
    "SteadyState",
    "armature_voltage",
    "back_emf",
    "motor_torque",
    "no_load_speed",
    "rotor_acceleration",
    "stall_torque",
    "steady_state",
]


def back_emf(k_v: float, speed: float) -> float:
    """Back electromotive force ``v_emf = k_v w`` [V].

    >>> back_emf(0.05, 200.0)
    10.0
    """
    return k_v * speed


def armature_voltage(
    R: float, current: float, k_v: float, speed: float, L: float = 0.0, di_dt: float = 0.0
) -> float:
    """Armature voltage ``V = R i + L di/dt + k_v w`` [V].

    >>> armature_voltage(R=2.0, current=1.5, k_v=0.05, speed=200.0)
    13.0
    """
    return R * current + L * di_dt + k_v * speed


def motor_torque(k_t: float, current: float) -> float:
    """Electromagnetic torque ``tau = k_t i`` [N m].

    >>> motor_torque(0.05, 3.0)
    0.15000000000000002
    """
    return k_t * current


def rotor_acceleration(
    J: float, k_t: float, current: float, speed: float = 0.0, b: float = 0.0,
    tau_load: float = 0.0,
) -> float:
    """Rotor acceleration ``dw/dt = (k_t i - b w - tau_load) / J`` [rad/s^2].

    >>> rotor_acceleration(J=1e-4, k_t=0.05, current=2.0)
    1000.0
    """
    if J <= 0:
        raise ValueError(f"Expected a positive rotor inertia J, got {J!r}")
    return (k_t * current - b * speed - tau_load) / J


@dataclass(frozen=True)
class SteadyState:
    """Operating point of a DC motor at constant voltage (``di/dt = dw/dt = 0``)."""

    speed: float
    """rotor speed w [rad/s]"""
    current: float
    """armature current i [A]"""
    torque: float
    """electromagnetic torque k_t i [N m]"""
    back_emf: float
    """k_v w [V]"""


def steady_state(
    V: float, R: float, k_t: float, k_v: float, tau_load: float = 0.0, b: float = 0.0
) -> SteadyState:
    """Steady state of a DC motor under constant voltage and load.

    With ``di/dt = 0`` and ``dw/dt = 0`` the two motor equations give::

        V = R i + k_v w,   k_t i = b w + tau_load
        =>  w = (V - R tau_load / k_t) / (k_v + R b / k_t),   i = (b w + tau_load) / k_t

    >>> s = steady_state(V=24.0, R=2.0, k_t=0.1, k_v=0.1, tau_load=0.2)
    >>> round(s.speed, 6), round(s.current, 6)
    (200.0, 2.0)
    """
    if R <= 0 or k_t <= 0 or k_v <= 0:
        raise ValueError(f"Expected positive R, k_t, k_v, got R={R!r}, k_t={k_t!r}, k_v={k_v!r}")
    speed = (V - R * tau_load / k_t) / (k_v + R * b / k_t)
    current = (b * speed + tau_load) / k_t
    return SteadyState(speed=speed, current=current, torque=k_t * current, back_emf=k_v * speed)


def no_load_speed(V: float, k_v: float) -> float:
    """Speed with no load and no friction, ``w_0 = V / k_v`` [rad/s].

    >>> no_load_speed(24.0, 0.1)
    240.0
    """
    return V / k_v


def stall_torque(V: float, R: float, k_t: float) -> float:
    """Torque at zero speed, ``tau_stall = k_t V / R`` [N m].

    >>> stall_torque(24.0, 2.0, 0.1)
    1.2000000000000002
    """
    return k_t * V / R
