"""Obstacles, motions and the signed link distances (docs/design.md sections 1 and 3)."""

import numpy as np
import pytest

import pyfuzzy as pf


def test_obstacle_classes():
    d = pf.Disk((1.0, 2.0), 0.5)
    b = pf.Box((0.0, 0.0), (0.25, 0.08), angle=0.3)
    p = pf.Polygon([[0, 0], [1, 0], [0, 1]], center=(2.0, 2.0))
    assert isinstance(d, pf.Obstacle) and d.kind == "disk" and d.radius == 0.5
    assert b.kind == "box" and b.angle == 0.3 and np.allclose(b.half_extents, [0.25, 0.08])
    assert p.kind == "polygon" and p.vertices.shape == (3, 2)
    assert d.motion.kind == "static"
    assert d.bounding_radius == 0.5


def test_motions():
    m = pf.Motion.constant_velocity((0.0, 0.3))
    o = pf.Disk((-0.5, -2.6), 0.12, motion=m)
    np.testing.assert_allclose(o.position_at(2.0), [-0.5, -2.0])
    np.testing.assert_allclose(o.position_at(np.array([0.0, 1.0])), [[-0.5, -2.6], [-0.5, -2.3]])
    np.testing.assert_allclose(o.velocity_at(5.0), [0.0, 0.3])
    w = pf.Motion.waypoints([0.0, 1.0, 3.0], [[0, 0], [1, 0], [1, 2]])
    ow = pf.Disk((9, 9), 0.1, motion=w)
    np.testing.assert_allclose(ow.position_at(2.0), [1.0, 1.0])
    np.testing.assert_allclose(ow.position_at(10.0), [1.0, 2.0])
    c = pf.Motion.circular((0.0, 0.0), 1.0, np.pi / 2)
    oc = pf.Disk((5, 5), 0.1).with_motion(c)
    assert isinstance(oc, pf.Disk)
    np.testing.assert_allclose(oc.position_at(1.0), [0.0, 1.0], atol=1e-12)
    assert pf.Motion.static().kind == "static" and c.params["radius"] == 1.0


def test_separations():
    d = pf.Disk((0.0, 0.0), 0.5)
    s = d.point_separation((2.0, 0.0))
    assert s.distance == pytest.approx(1.5) and s.penetration == 0.0
    np.testing.assert_allclose(s.normal, [-1.0, 0.0])
    inside = d.capsule_separation((-1, 0), (1, 0), 0.05)
    assert inside.overlapping and inside.signed_distance < 0


def test_sides_follow_the_spec(arm):
    # arm hanging down (q = 0): a positive torque at joint 1 moves the links to +x
    # (counter-clockwise about the base), so an obstacle at +x is on the LEFT (d < 0).
    left = [pf.Disk((0.6, -1.0), 0.1)]
    right = [pf.Disk((-0.6, -1.0), 0.1)]
    ld = arm.link_distances((0.0, 0.0), left, approach=0.15)
    rd = arm.link_distances((0.0, 0.0), right, approach=0.15)
    assert list(ld.side) == [-1.0, -1.0] and np.all(ld.d < 0)
    assert list(rd.side) == [1.0, 1.0] and np.all(rd.d > 0)
    j1 = ld.joints[0]
    assert isinstance(j1, pf.JointDistance)
    assert ld.d[0] == pytest.approx(-(j1.clearance - 0.15))
    np.testing.assert_allclose(ld.clearance, [j.clearance for j in ld.joints])


def test_inside_approach_distance_is_signed_zero(arm):
    near = [pf.Disk((0.2, -1.0), 0.1)]
    ld = arm.link_distances((0.0, 0.0), near, approach=0.5)
    assert ld.d[0] == 0.0 and np.signbit(ld.d[0])  # -0.0: left
    assert ld.joints[0].signed_clipped(0.5) == 0.0 and np.signbit(ld.joints[0].signed_clipped(0.5))


def test_joint2_sees_link2_only(arm):
    # obstacle next to link 1 only: joint 2 may see it through link 2's nearest, but
    # joint 1 reports link 0 as the nearest link
    obs = [pf.Disk((0.3, -0.4), 0.05)]
    ld = arm.link_distances((0.0, 0.0), obs)
    assert ld.joints[0].link == 0
    assert ld.joints[1].link == 1
    assert ld.joints[1].clearance >= ld.joints[0].clearance


def test_nothing_sensed(arm):
    ld = arm.link_distances((0.0, 0.0), [pf.Disk((1.5, 1.5), 0.1)], sensing_range=0.1)
    assert ld.joints == [None, None] and np.all(np.isinf(ld.d))
    assert arm.sense((0.0, 0.0), []) == [None, None]
    assert np.all(np.isinf(arm.link_clearances((0.0, 0.0), [])))
    assert arm.tip_clearance((0.0, 0.0), []) == np.inf


def test_link_clearances_and_tip(arm):
    obs = [pf.Disk((0.0, -2.5), 0.2)]
    tip = arm.tip((0.0, 0.0))
    assert arm.tip_clearance((0.0, 0.0), obs) == pytest.approx(abs(-2.5 - tip[1]) - 0.2)
    c = arm.link_clearances((0.0, 0.0), obs)
    assert c[1] == pytest.approx(abs(-2.5 - tip[1]) - 0.2 - arm.radius)
    prox = arm.sense((0.0, 0.0), obs)
    assert prox[1].obstacle == 0 and prox[1].separation.distance == pytest.approx(c[1])
