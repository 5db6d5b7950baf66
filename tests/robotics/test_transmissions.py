"""Transmissions and motors: hand values, optimality by sampling, energy and balance routes."""

import math

import numpy as np
import pytest

from grader.robotics import motors
from grader.robotics import transmissions as tr
from helpers import random_cases

SEED = 7


def test_ratios_hand_values():
    assert tr.chain_ratio([50, 3]) == 150
    assert tr.harmonic_drive_ratio(flexspline_teeth=200) == 100  # eq. 6-7
    assert tr.harmonic_drive_ratio(circular_spline_teeth=202) == 100  # erratum 2: (N_CS - 2) / 2
    assert tr.harmonic_drive_ratio(100, 104) == 25  # general form N_FS / (N_CS - N_FS)
    assert tr.gear_ratio(driving=20, driven=60) == 3  # erratum 1: r2 / r1, not r1 / r2
    assert tr.belt_ratio(0.02, 0.05) == pytest.approx(2.5)


@random_cases(200, seed=SEED + 0)
def test_optimal_ratio_maximises_link_acceleration(rng):
    J_m, J_l, tau = 10 ** rng.uniform(-6, -3), 10 ** rng.uniform(-2, 1), rng.uniform(0.05, 5)
    eta_opt = tr.optimal_ratio(J_m, J_l)
    etas = eta_opt * np.linspace(0.2, 5, 4001)
    acc = etas * tau / (J_l + etas**2 * J_m)  # independent route: eq. (11) solved for the acceleration
    assert tr.optimal_link_acceleration(tau, J_m, J_l) == pytest.approx(acc.max(), rel=1e-6)
    assert etas[acc.argmax()] == pytest.approx(eta_opt, rel=2e-3)
    # equal inertia split (erratum 4): reflected link inertia equals the motor inertia
    assert J_l / eta_opt**2 == pytest.approx(J_m)
    assert tr.motor_torque_for_acceleration(J_m, J_l, eta_opt, 1.0) == pytest.approx(2 * math.sqrt(J_m * J_l))


@random_cases(200, seed=SEED + 1)
def test_optimal_ratio_with_load_by_sampling(rng):
    J_m, J_l = 10 ** rng.uniform(-6, -3), 10 ** rng.uniform(-2, 1)
    tau = rng.uniform(0.1, 5)
    eta0 = math.sqrt(J_l / J_m)
    tau_L = rng.uniform(0, 0.5) * eta0 * tau  # a load the motor can still overcome
    best = tr.optimal_ratio_with_load(tau, J_m, J_l, tau_L)
    etas = best * np.linspace(0.5, 2, 20001)
    acc = (etas * tau - tau_L) / (J_l + etas**2 * J_m)
    assert etas[acc.argmax()] == pytest.approx(best, rel=1e-3)
    assert tr.max_link_acceleration(tau, J_m, J_l, best, tau_L) >= acc.max() * (1 - 1e-9)


@random_cases(200, seed=SEED + 2)
def test_torque_and_acceleration_are_inverse(rng):
    J_m, J_l = 10 ** rng.uniform(-6, -3), 10 ** rng.uniform(-2, 1)
    eta, acc, tau_L = rng.uniform(5, 300), rng.uniform(-20, 20), rng.uniform(0, 10)
    tau = tr.motor_torque_for_acceleration(J_m, J_l, eta, acc, tau_load=tau_L)
    assert tr.max_link_acceleration(tau, J_m, J_l, eta, tau_L) == pytest.approx(acc, abs=1e-9)


@random_cases(200, seed=SEED + 3)
def test_reflected_inertia_by_kinetic_energy(rng):
    J_m = 10 ** rng.uniform(-6, -3)
    stages = [(rng.uniform(1.5, 50), 10 ** rng.uniform(-5, 0)) for _ in range(rng.integers(1, 5))]
    w_m = rng.uniform(1, 500)
    # independent route: 1/2 J_eq w_m^2 equals the sum of every body's 1/2 J_k w_k^2
    energy, w = 0.5 * J_m * w_m**2, w_m
    for eta, J in stages:
        w /= eta
        energy += 0.5 * J * w**2
    assert 0.5 * tr.reflected_inertia(J_m, stages) * w_m**2 == pytest.approx(energy)


@random_cases(200, seed=SEED + 4)
def test_motor_torque_with_friction_by_power_balance(rng):
    J_m, J_l, eta = 10 ** rng.uniform(-6, -3), 10 ** rng.uniform(-2, 1), rng.uniform(5, 200)
    a, w, tau_L, b_m, b_l = rng.uniform(-10, 10), rng.uniform(-3, 3), rng.uniform(0, 5), rng.uniform(0, 1e-3), rng.uniform(0, 1)
    tau = tr.motor_torque_for_acceleration(J_m, J_l, eta, a, link_speed=w, tau_load=tau_L, b_m=b_m, b_l=b_l)
    w_m = eta * w
    # power in = rate of kinetic energy + dissipated + load power (lossless gears)
    power = J_m * (eta * a) * w_m + J_l * a * w + b_m * w_m**2 + b_l * w**2 + tau_L * w
    assert tau * w_m == pytest.approx(power, rel=1e-9, abs=1e-12)


@random_cases(200, seed=SEED + 5)
def test_torque_through_stages_by_power_balance(rng):
    J_m = 10 ** rng.uniform(-6, -3)
    stages = [(rng.uniform(1.5, 30), 10 ** rng.uniform(-5, 0)) for _ in range(rng.integers(1, 4))]
    a, w, tau_L, b_m, b_l = rng.uniform(-10, 10), rng.uniform(-3, 3), rng.uniform(0, 5), rng.uniform(0, 1e-3), rng.uniform(0, 1)
    tau = tr.motor_torque_through_stages(J_m, stages, a, link_speed=w, tau_load=tau_L, b_m=b_m, b_l=b_l)
    # independent route: input power = d/dt kinetic energy of every body + friction + load power
    eta_cum = 1.0
    for eta, _ in stages:
        eta_cum *= eta
    w_m, a_m = eta_cum * w, eta_cum * a
    power = J_m * a_m * w_m + b_m * w_m**2 + b_l * w**2 + tau_L * w
    ratio = 1.0
    for eta, J in stages:
        ratio *= eta
        power += J * (a_m / ratio) * (w_m / ratio)
    assert tau * w_m == pytest.approx(power, rel=1e-9, abs=1e-12)
    if len(stages) == 1:
        eta, J = stages[0]
        assert tau == pytest.approx(tr.motor_torque_for_acceleration(J_m, J, eta, a, link_speed=w, tau_load=tau_L,
                                                                     b_m=b_m, b_l=b_l))


@random_cases(200, seed=SEED + 6)
def test_dc_motor_steady_state_satisfies_both_equations(rng):
    V, R, k_t, k_v = rng.uniform(5, 48), rng.uniform(0.2, 5), rng.uniform(0.01, 0.5), rng.uniform(0.01, 0.5)
    tau_L, b = rng.uniform(0, 0.5), rng.uniform(0, 1e-3)
    s = motors.steady_state(V, R, k_t, k_v, tau_load=tau_L, b=b)
    assert motors.armature_voltage(R, s.current, k_v, s.speed) == pytest.approx(V)
    assert motors.rotor_acceleration(1e-4, k_t, s.current, s.speed, b, tau_L) == pytest.approx(0, abs=1e-7)


def test_dc_motor_limits():
    s = motors.steady_state(24, 2, 0.1, 0.1)
    assert s.speed == pytest.approx(motors.no_load_speed(24, 0.1))
    stall = motors.stall_torque(24, 2, 0.1)
    assert motors.steady_state(24, 2, 0.1, 0.1, tau_load=stall).speed == pytest.approx(0, abs=1e-12)


@pytest.mark.parametrize("call, match", [
    (lambda: tr.harmonic_drive_ratio(), "neither"),
    (lambda: tr.harmonic_drive_ratio(100, 100), "more circular spline teeth"),
    (lambda: tr.gear_ratio(0, 10), "positive driving size"),
    (lambda: tr.chain_ratio([2, -1]), "positive reduction ratio"),
    (lambda: tr.optimal_ratio(0, 1), "positive motor inertia"),
    (lambda: motors.steady_state(24, 0, 0.1, 0.1), "positive R"),
    (lambda: motors.rotor_acceleration(0, 0.1, 1), "positive rotor inertia"),
])
def test_errors(call, match):
    with pytest.raises(ValueError, match=match):
        call()
