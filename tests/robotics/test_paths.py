"""Tests of grader.robotics.paths: arc-length property, derivatives by finite differences,
geometry of circles/arcs/helices/ellipses by independent constructions (Rodrigues from
grader.robotics.rotations, mpmath elliptic integrals), frames, vectorisation, errors."""

import math

import mpmath
import numpy as np
import pytest

from grader.robotics.paths import Circle, CircularArc, Ellipse, Helix, Line, Path
from grader.robotics.rotations import matrix_from_axis_angle, skew
from helpers import cases

RNG_SEED = 20240610
H = 1e-5


def unit(v):
    return v / np.linalg.norm(v)


def random_plane(rng):
    """Random unit axis n and a random unit vector orthogonal to it."""
    n = unit(rng.normal(size=3))
    w = rng.normal(size=3)
    return n, unit(w - (w @ n) * n)


def random_paths(rng, count):
    """A mix of every path kind with random parameters."""
    out = []
    for i in range(count):
        kind = i % 7
        c3, c2 = rng.uniform(-2, 2, 3), rng.uniform(-2, 2, 2)
        n, u = random_plane(rng)
        R = rng.uniform(0.2, 3.0)
        if kind == 0:
            out.append(Line(rng.uniform(-2, 2, 3), rng.uniform(-2, 2, 3)))
        elif kind == 1:
            out.append(Line(rng.uniform(-2, 2, 2), rng.uniform(-2, 2, 2)))
        elif kind == 2:
            out.append(Circle(c3, axis=n, start=c3 + R * u, clockwise=bool(rng.integers(2))))
        elif kind == 3:
            out.append(CircularArc(c2, R, phase=rng.uniform(-4, 4), angle=rng.uniform(-6, 6)))
        elif kind == 4:
            out.append(Helix(c3, axis=n, start=c3 + R * u, pitch=rng.uniform(-2, 2), turns=rng.uniform(0.3, 3)))
        elif kind == 5:
            out.append(Ellipse(c2, rng.uniform(0.3, 3), rng.uniform(0.3, 3), orientation=rng.uniform(-3, 3),
                               phase=rng.uniform(-3, 3), angle=rng.uniform(-7, 7)))
        else:
            out.append(Ellipse(c3, rng.uniform(0.3, 3), rng.uniform(0.3, 3), axes=(u, np.cross(n, u)),
                               phase=rng.uniform(-3, 3)))
    return out


PATHS = random_paths(np.random.default_rng(RNG_SEED), 210)


def interior(path, rng, k=6):
    margin = 2 * H * max(path.L, 1)
    return rng.uniform(margin, path.L - margin, k)


@cases("i", range(len(PATHS)))
def test_arc_length_and_derivatives_by_finite_differences(i):
    path = PATHS[i]
    rng = np.random.default_rng(RNG_SEED + i)  # (was seeded by hash(), which changes from run to run)
    s = interior(path, rng)
    t, c = path.tangent(s), path.curvature_vector(s)
    np.testing.assert_allclose(np.linalg.norm(t, axis=-1), 1.0, rtol=0, atol=1e-12)
    h = H * max(path.L, 1)
    fd1 = (path.position(s + h) - path.position(s - h)) / (2 * h)
    fd2 = (path.tangent(s + h) - path.tangent(s - h)) / (2 * h)
    np.testing.assert_allclose(fd1, t, atol=1e-7)
    np.testing.assert_allclose(fd2, c, atol=1e-6 * max(1.0, np.abs(c).max()))
    np.testing.assert_allclose(np.sum(t * c, axis=-1), 0.0, atol=1e-10)  # p' . p'' = 0
    # chord lengths of a fine subdivision add up to the arc length
    grid = np.linspace(0, path.L, 4001)
    chords = np.linalg.norm(np.diff(path.position(grid), axis=0), axis=-1).sum()
    assert chords == pytest.approx(path.L, rel=1e-6) and chords <= path.L * (1 + 1e-12)


@cases("i", range(70))
def test_frame_is_orthonormal_and_frame_rate_matches_finite_differences(i):
    path = PATHS[i]
    s = interior(path, np.random.default_rng(int(path.L * 1e3)), 4)
    if path.dim == 3 and isinstance(path, Line):
        with pytest.raises(ValueError, match="normal="):
            path.frame(s)
        return
    R = path.frame(s)
    d = path.dim
    np.testing.assert_allclose(np.einsum("nij,nik->njk", R, R), np.broadcast_to(np.eye(d), R.shape), atol=1e-12)
    np.testing.assert_allclose(np.linalg.det(R), 1.0, atol=1e-12)
    np.testing.assert_allclose(R[..., 0], path.tangent(s), atol=1e-14)
    h = H * max(path.L, 1)
    dR = (path.frame(s + h) - path.frame(s - h)) / (2 * h)
    S = np.einsum("nij,nkj->nik", dR, R)  # dR/ds R^T = S(w_s)
    w = path.frame_rate(s)
    if d == 2:
        np.testing.assert_allclose(S[:, 1, 0], w, atol=1e-6)
        np.testing.assert_allclose(S[:, 0, 1], -w, atol=1e-6)
    else:
        np.testing.assert_allclose(S, np.array([skew(x) for x in w]), atol=1e-6)


def test_circles_geometry_against_rodrigues():
    rng = np.random.default_rng(RNG_SEED + 1)
    for _ in range(200):
        c = rng.uniform(-3, 3, 3)
        n, u = random_plane(rng)
        R = rng.uniform(0.1, 4)
        start = c + R * u
        angle = rng.uniform(-2 * np.pi, 2 * np.pi)
        arc = CircularArc(c, R, axis=n * rng.uniform(0.5, 3), start=start, angle=angle)  # axis gets normalised
        s = np.linspace(0, arc.L, 11)
        p = arc.position(s)
        np.testing.assert_allclose(np.linalg.norm(p - c, axis=-1), R, rtol=1e-12)
        np.testing.assert_allclose((p - c) @ n, 0.0, atol=1e-12 * R)
        np.testing.assert_allclose(p[0], start, atol=1e-12)
        assert arc.L == pytest.approx(R * abs(angle), rel=1e-14)
        for si, pi in zip(s, p):  # p(s) = c + Rot(n, +-s/R) (start - c)
            expected = c + matrix_from_axis_angle(n, math.copysign(si / R, angle)) @ (start - c)
            np.testing.assert_allclose(pi, expected, atol=1e-12 * max(R, 1))
        # right-hand rule: (p - c) x p' is along +n for a positive sweep
        assert np.sign(np.cross(p[5] - c, arc.tangent(s[5])) @ n) == np.sign(angle)
        np.testing.assert_allclose(arc.curvature_vector(s), -(p - c) / R**2, atol=1e-12)
        full = Circle(c, axis=n, start=start)
        np.testing.assert_allclose(full.position(full.L), start, atol=1e-12)
        assert full.L == pytest.approx(2 * np.pi * R)


def test_planar_circle_is_erratum_39():
    # erratum 39: p(s) = c + R (cos(s/R + phi), sin(s/R + phi)), s in [0, 2 pi R]
    rng = np.random.default_rng(RNG_SEED + 2)
    for _ in range(200):
        c, R, phi = rng.uniform(-3, 3, 2), rng.uniform(0.1, 4), rng.uniform(-7, 7)
        circle = Circle(c, R, phase=phi)
        s = rng.uniform(0, 2 * np.pi * R, 9)
        expected = c + R * np.stack([np.cos(s / R + phi), np.sin(s / R + phi)], -1)
        np.testing.assert_allclose(circle.position(s), expected, atol=1e-12)
        cw = Circle(c, R, phase=phi, clockwise=True)
        expected_cw = c + R * np.stack([np.cos(-s / R + phi), np.sin(-s / R + phi)], -1)
        np.testing.assert_allclose(cw.position(s), expected_cw, atol=1e-12)
        same = Circle(c, start=c + R * np.array([np.cos(phi), np.sin(phi)]))
        np.testing.assert_allclose(same.position(s), expected, atol=1e-12)
        np.testing.assert_allclose(circle.frame_rate(s), 1 / R)
        np.testing.assert_allclose(cw.frame_rate(s), -1 / R)


def test_textbook_values():
    # hand-checked: quarter circle of radius 2 from (2, 0) ends at (0, 2) after pi
    arc = CircularArc([0, 0], radius=2.0, angle=np.pi / 2)
    assert arc.L == pytest.approx(np.pi)
    np.testing.assert_allclose(arc.position(np.pi), [0, 2], atol=1e-15)
    np.testing.assert_allclose(arc.tangent(0.0), [0, 1], atol=1e-15)
    # 3-4-5 line
    line = Line([1, 1], [4, 5])
    assert line.L == 5.0
    np.testing.assert_allclose(line.position(5.0), [4, 5])
    # helix radius 3, pitch 8 pi: rho = sqrt(9 + 16) = 5, one turn has length 10 pi
    h = Helix([0, 0, 0], axis=[0, 0, 1], start=[3, 0, 0], pitch=8 * np.pi)
    assert h.L == pytest.approx(10 * np.pi)
    np.testing.assert_allclose(h.curvature_vector(0.0), [-3 / 25, 0, 0])  # kappa = R / rho^2
    # circle of circumference 2 pi: 4 a E(m) with a = b = 1
    assert Ellipse([0, 0], 1.0, 1.0).L == pytest.approx(2 * np.pi, rel=1e-14)


def test_helix_pitch_radius_and_turns():
    rng = np.random.default_rng(RNG_SEED + 3)
    for _ in range(200):
        c = rng.uniform(-3, 3, 3)
        n, u = random_plane(rng)
        R, pitch, turns = rng.uniform(0.1, 3), rng.uniform(-3, 3), rng.uniform(1.1, 4)
        h = Helix(c, axis=n, start=c + R * u, pitch=pitch, turns=turns)
        rho = np.hypot(R, pitch / (2 * np.pi))
        assert h.L == pytest.approx(2 * np.pi * rho * turns, rel=1e-14)
        s = rng.uniform(0, h.L - 2 * np.pi * rho, 5)
        np.testing.assert_allclose(h.position(s + 2 * np.pi * rho) - h.position(s), np.outer(np.ones(5), pitch * n),
                                   atol=1e-11)
        p = h.position(s)
        radial = (p - c) - np.outer((p - c) @ n, n)
        np.testing.assert_allclose(np.linalg.norm(radial, axis=-1), R, rtol=1e-12)
        np.testing.assert_allclose(h.position(0.0), c + R * u, atol=1e-12)
        # the axial coordinate grows linearly: pitch / (2 pi rho) per unit length
        np.testing.assert_allclose((p - c) @ n, s * pitch / (2 * np.pi * rho), atol=1e-12)
        # right-handed for pitch > 0: tangent at start has a +n x u component
        assert h.tangent(0.0) @ np.cross(n, u) > 0


def ellipse_arc_mpmath(a, b, phi0, phi1):
    """Arc length of (a cos t, b sin t) for t in [phi0, phi1] by incomplete elliptic integrals."""
    if a >= b:
        m = 1 - (b / a) ** 2
        return float(a * (mpmath.ellipe(phi1 - mpmath.pi / 2, m) - mpmath.ellipe(phi0 - mpmath.pi / 2, m)))
    m = 1 - (a / b) ** 2
    return float(b * (mpmath.ellipe(phi1, m) - mpmath.ellipe(phi0, m)))


def test_ellipse_against_elliptic_integrals():
    rng = np.random.default_rng(RNG_SEED + 4)
    for _ in range(80):
        a, b = rng.uniform(0.05, 4, 2)
        c, psi, phase = rng.uniform(-3, 3, 2), rng.uniform(-3, 3), rng.uniform(-3, 3)
        angle = rng.uniform(0.2, 7) * rng.choice([-1, 1])
        e = Ellipse(c, a, b, orientation=psi, phase=phase, angle=angle)
        sgn = np.sign(angle)
        lo, hi = sorted([phase, phase + angle])
        assert e.L == pytest.approx(ellipse_arc_mpmath(a, b, lo, hi), rel=1e-12)
        theta = rng.uniform(0, abs(angle), 3)
        for th in theta:
            lo, hi = sorted([phase, phase + sgn * th])
            assert e.arc_length_at(th) == pytest.approx(ellipse_arc_mpmath(a, b, lo, hi), rel=1e-11, abs=1e-13)
        # position by arc length lands on the ellipse, at the right angle
        s = rng.uniform(0, e.L, 6)
        p = e.position(s)
        u = np.array([np.cos(psi), np.sin(psi)])
        v = np.array([-u[1], u[0]])
        np.testing.assert_allclose(((p - c) @ u / a) ** 2 + ((p - c) @ v / b) ** 2, 1.0, atol=1e-11)
        np.testing.assert_allclose(e.arc_length_at(e.angle_at(s)), s, atol=1e-11 * max(e.L, 1))
        np.testing.assert_allclose(e.position(e.arc_length_at(theta)), e.position_by_angle(theta), atol=1e-11)
        np.testing.assert_allclose(e.position(0.0), c + a * np.cos(phase) * u + b * np.sin(phase) * v, atol=1e-12)


def test_vectorised_shapes():
    for path in PATHS[:14]:
        d = path.dim
        assert path.position(0.0).shape == (d,)
        grid = np.linspace(0, path.L, 12).reshape(3, 4)
        for f in (path.position, path.tangent, path.curvature_vector):
            out = f(grid)
            assert out.shape == (3, 4, d)
            np.testing.assert_allclose(out[1, 2], f(grid[1, 2]), atol=1e-14)
        if not (d == 3 and isinstance(path, Line)):
            assert path.frame(grid).shape == (3, 4, d, d)


def test_line_frame_with_normal():
    line = Line([0, 0, 0], [1, 1, 0], normal=[0, 0, 2])
    R = line.frame([0.1, 0.5])
    np.testing.assert_allclose(R[0], np.array([[1, 0, 1], [1, 0, -1], [0, np.sqrt(2), 0]]) / np.sqrt(2), atol=1e-15)
    np.testing.assert_allclose(line.frame_rate(0.3), 0.0)
    assert isinstance(line, Path)


@pytest.mark.parametrize(
    "build, message",
    [
        (lambda: Line([0, 0], [0, 0]), "distinct end points"),
        (lambda: Line([0, 0], [1, 0, 0]), "end point pf"),
        (lambda: Line([0, 0, 0], [1, 0, 0], normal=[2, 0, 0]), "not parallel"),
        (lambda: Line([0, 0], [1, 0], normal=[0, 1]), "only for a 3-D line"),
        (lambda: Circle([0, 0, 0], 1.0), "axis= and start="),
        (lambda: Circle([0, 0, 0], axis=[0, 0, 0], start=[1, 0, 0]), "non-zero axis"),
        (lambda: Circle([0, 0, 0], axis=[0, 0, 1], start=[1, 0, 0.1]), "in the plane"),
        (lambda: Circle([0, 0, 0], 2.0, axis=[0, 0, 1], start=[1, 0, 0]), "distance radius=2"),
        (lambda: Circle([0, 0], -1.0), "positive radius"),
        (lambda: Circle([0, 0]), "radius="),
        (lambda: Circle([0, 0], 1.0, axis=[0, 0, 1]), "no axis"),
        (lambda: CircularArc([0, 0], 1.0, angle=0.0), "non-zero finite sweep"),
        (lambda: Helix([0, 0, 0], axis=[0, 0, 1], start=[1, 0, 0], pitch=1.0, turns=0), "positive number of turns"),
        (lambda: Ellipse([0, 0], 1.0, 0.0), "positive semi-axis b"),
        (lambda: Ellipse([0, 0, 0], 1.0, 2.0, axes=([1, 0, 0], [1, 1, 0])), "orthogonal ellipse axes"),
        (lambda: Ellipse([0, 0, 0], 1.0, 2.0), "axes=\\(u, v\\)"),
        (lambda: Line([0, 0], [1, 0]).position(1.5), "s in \\[0, L=1\\]"),
        (lambda: Line([0, 0], [1, 0]).position(-0.1), "s in \\[0, L=1\\]"),
        (lambda: Line([0, 0], [1, 0]).tangent(np.nan), "finite path parameters"),
        (lambda: Ellipse([0, 0], 1.0, 2.0).position_by_angle(7.0), "angle theta"),
        (lambda: Line([0, 0, 0], [1, 0, 0]).frame(0.5), "normal= on a 3-D Line"),
    ],
)
def test_errors(build, message):
    with pytest.raises(ValueError, match=message):
        build()


def test_range_slack_is_tiny():
    line = Line([0, 0], [2, 0])
    np.testing.assert_allclose(line.position(2 + 1e-12), [2, 0])  # roundoff is clipped
    with pytest.raises(ValueError):
        line.position(2 + 1e-6)
