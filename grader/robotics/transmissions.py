"""Transmissions: reduction ratios, the optimal ratio and the motor torque it takes
(sections 1.2-1.4 of the notes, with errata 1-5).

A reduction ratio ``eta`` is *input (motor-side) speed over output (link-side) speed*,
so ``eta > 1`` for a reducer and, for a chain of stages, ``eta = prod(eta_i)``::

    w_m = eta w_l,    dw_m/dt = eta dw_l/dt,    tau_l = eta tau_m   (ideal, lossless)

An inertia ``J_k`` that sits after stages ``1..k`` is seen from the motor as
``J_k / (eta_1 ... eta_k)^2`` (erratum 5).
"""

from __future__ import annotations

import math
from collections.abc import Iterable, Sequence

__all__ = [
    "belt_ratio",
    "chain_ratio",
    "gear_ratio",
    "harmonic_drive_ratio",
    "max_link_acceleration",
    "motor_torque_for_acceleration",
    "motor_torque_through_stages",
    "optimal_link_acceleration",
    "optimal_ratio",
    "optimal_ratio_with_load",
    "reflected_inertia",
]


def _positive(name: str, value: float) -> float:
    if not value > 0:
        raise ValueError(f"Expected a positive {name}, got {value!r}")
    return value


def chain_ratio(ratios: Iterable[float]) -> float:
    """Reduction ratio of stages in series, ``eta = prod_i eta_i`` (eq. 5).

    >>> chain_ratio([50, 3])
    150
    """
    total = 1
    for r in ratios:
        total *= _positive("reduction ratio", r)
    return total


def harmonic_drive_ratio(
    flexspline_teeth: int | None = None, circular_spline_teeth: int | None = None
) -> float:
    """Reduction ratio of a harmonic drive (eqs. 6-7, erratum 2).

    ``eta = N_FS / (N_CS - N_FS)``; the circular spline has two teeth more than the
    flexspline (``N_CS = N_FS + 2``), so ``eta = N_FS / 2`` from the flexspline count
    alone and ``eta = (N_CS - 2) / 2`` from the circular spline count alone. With the
    circular spline fixed and the output on the flexspline, the output turns opposite
    to the wave generator.

    >>> harmonic_drive_ratio(flexspline_teeth=200)
    100.0
    >>> harmonic_drive_ratio(circular_spline_teeth=202)
    100.0
    >>> harmonic_drive_ratio(160, 162)
    80.0
    """
    fs, cs = flexspline_teeth, circular_spline_teeth
    if fs is None and cs is None:
        raise ValueError("Expected the flexspline or the circular spline teeth count, got neither")
    if fs is None:
        fs = cs - 2
    if cs is None:
        cs = fs + 2
    _positive("flexspline teeth count", fs)
    if cs <= fs:
        raise ValueError(
            f"Expected more circular spline teeth than flexspline teeth, got N_CS={cs}, N_FS={fs}"
        )
    return fs / (cs - fs)


def gear_ratio(driving: float, driven: float) -> float:
    """Reduction ratio of a gear pair, ``eta = r_driven / r_driving`` (eq. 8, erratum 1).

    Radii, diameters or teeth counts all work, as long as both are of the same kind:
    equal tangential speed at the contact gives ``w_in r_in = w_out r_out``. An
    external pair reverses the direction of rotation.

    >>> gear_ratio(driving=20, driven=60)
    3.0
    """
    return _positive("driven size", driven) / _positive("driving size", driving)


def belt_ratio(driving_diameter: float, driven_diameter: float) -> float:
    """Reduction ratio of a belt (or chain) drive, ``eta = d_driven / d_driving``.

    Unlike an external gear pair, a belt keeps the direction of rotation.

    >>> belt_ratio(0.02, 0.05)
    2.5
    """
    return gear_ratio(driving_diameter, driven_diameter)


def reflected_inertia(J_m: float, stages: Sequence[tuple[float, float]]) -> float:
    """Total inertia seen at the motor shaft [kg m^2].

    ``stages`` lists ``(eta_k, J_k)`` from the motor outwards: ``J_k`` turns after
    stage ``k``. Then ``J_eq = J_m + sum_k J_k / (eta_1 ... eta_k)^2`` (erratum 5).

    >>> reflected_inertia(1e-4, [(10, 0.0), (10, 1.0)])
    0.0002
    """
    total, cumulative = J_m, 1.0
    for eta, J in stages:
        cumulative *= _positive("reduction ratio", eta)
        total += J / cumulative**2
    return total


def motor_torque_for_acceleration(
    J_m: float,
    J_l: float,
    eta: float,
    link_acceleration: float,
    *,
    link_speed: float = 0.0,
    tau_load: float = 0.0,
    b_m: float = 0.0,
    b_l: float = 0.0,
) -> float:
    """Motor torque that gives the link the acceleration ``link_acceleration`` [N m].

    With ``dw_m/dt = eta dw_l/dt`` (erratum 3)::

        tau_m = J_m eta a_l + b_m eta w_l + (J_l a_l + b_l w_l + tau_load) / eta

    This holds for *any* ratio (eq. 11); at the optimal ratio it is
    ``2 sqrt(J_m J_l) a_l`` (erratum 4). For several stages, pass the reflected
    inertia of the intermediate elements (:func:`reflected_inertia`) as ``J_m``.

    >>> motor_torque_for_acceleration(J_m=1e-4, J_l=0.25, eta=50, link_acceleration=2.0)
    0.02
    """
    _positive("reduction ratio", eta)
    motor_side = J_m * eta * link_acceleration + b_m * eta * link_speed
    link_side = J_l * link_acceleration + b_l * link_speed + tau_load
    return motor_side + link_side / eta


def motor_torque_through_stages(
    J_m: float,
    stages: Sequence[tuple[float, float]],
    link_acceleration: float,
    *,
    link_speed: float = 0.0,
    tau_load: float = 0.0,
    b_m: float = 0.0,
    b_l: float = 0.0,
) -> float:
    """Motor torque for a link acceleration through several stages [N m].

    ``stages`` lists ``(eta_k, J_k)`` from the motor outwards, the last ``J_k`` being
    the link. With ``eta = prod eta_k`` and ``J_eq`` from :func:`reflected_inertia`::

        tau_m = J_eq eta a_l + b_m eta w_l + (b_l w_l + tau_load) / eta

    >>> motor_torque_through_stages(1e-4, [(5, 2e-3), (10, 0.25)], link_acceleration=2.0)
    0.02
    """
    eta = chain_ratio(r for r, _ in stages)
    J_eq = reflected_inertia(J_m, stages)
    return J_eq * eta * link_acceleration + b_m * eta * link_speed + (b_l * link_speed + tau_load) / eta


def max_link_acceleration(tau_m: float, J_m: float, J_l: float, eta: float, tau_load: float = 0.0) -> float:
    """Largest link acceleration a motor torque allows [rad/s^2].

    Solving eq. (11) for the acceleration: ``a_l = (eta tau_m - tau_load) / (J_l + eta^2 J_m)``.

    >>> max_link_acceleration(tau_m=0.02, J_m=1e-4, J_l=0.25, eta=50)
    2.0
    """
    _positive("reduction ratio", eta)
    return (eta * tau_m - tau_load) / (J_l + eta**2 * J_m)


def optimal_ratio(J_m: float, J_l: float) -> float:
    """Reduction ratio that maximises the link acceleration for a given motor torque,
    ``eta* = sqrt(J_l / J_m)`` (eq. 9).

    At ``eta*`` the link inertia reflected to the motor equals the motor inertia
    (``J_l / eta*^2 = J_m``): the torque is split equally between the two.

    >>> optimal_ratio(J_m=1e-4, J_l=0.25)
    50.0
    """
    return math.sqrt(_positive("link inertia", J_l) / _positive("motor inertia", J_m))


def optimal_link_acceleration(tau_m: float, J_m: float, J_l: float) -> float:
    """Link acceleration at the optimal ratio, ``a_l = tau_m / (2 sqrt(J_m J_l))``.

    >>> optimal_link_acceleration(tau_m=0.02, J_m=1e-4, J_l=0.25)
    2.0
    """
    return tau_m / (2.0 * math.sqrt(_positive("motor inertia", J_m) * _positive("link inertia", J_l)))


def optimal_ratio_with_load(tau_m: float, J_m: float, J_l: float, tau_load: float) -> float:
    """Ratio that maximises ``(eta tau_m - tau_load) / (J_l + eta^2 J_m)`` with a load torque.

    Setting the derivative to zero gives ``J_m tau_m eta^2 - 2 J_m tau_load eta - J_l tau_m = 0``::

        eta* = (tau_load + sqrt(tau_load^2 + tau_m^2 J_l / J_m)) / tau_m

    which is ``sqrt(J_l / J_m)`` when ``tau_load = 0``.

    >>> optimal_ratio_with_load(tau_m=0.02, J_m=1e-4, J_l=0.25, tau_load=0.0)
    50.0
    """
    _positive("motor torque", tau_m)
    return (tau_load + math.sqrt(tau_load**2 + tau_m**2 * J_l / J_m)) / tau_m
