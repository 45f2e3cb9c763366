"""The whole Case 2 loop in plain numpy: the paper arm, the fuzzy controller of docs/design.md
section 3, the obstacles' distances and RK4 at 1 kHz (the numpy baseline of
``simulate``).

Each tick (as arm_dyn's simulator, ARCHITECTURE.md): pose the obstacles at t, find
each link's nearest obstacle (smallest signed capsule distance within the sensing
range), the joints' signed clipped distances (eq. 11; joint 1 sees both links, judged
from the base, joint 2 link 2 from the elbow; side = sign of cross(p - J, n)), the
torque T = G(q) + K .* t(q - q_d, d) - K_D qdot (+ K_pa (q_d - q)), held over one RK4
step of qddot = M^-1 (T - C qdot - G - F_d qdot).

State and points are numpy arrays, M is solved with ``np.linalg.solve``: what a careful
numpy user writes, no C extension and no JIT.
"""

import math
from dataclasses import dataclass, field

import numpy as np

from fis_numpy import NumpyPaperFis
from geometry_numpy import capsule_box, capsule_disk

PAPER_COEFFS = dict(a1=9.77, a2=1.01, a3=1.26, a4=1.12, b1=8.1, b2=1.13)


@dataclass
class Obstacle:
    kind: str                      # "disk" or "box"
    center: np.ndarray             # at t = 0
    radius: float = 0.0            # disk
    half: np.ndarray = None        # box half extents
    angle: float = 0.0             # box
    velocity: np.ndarray = field(default_factory=lambda: np.zeros(2))

    def separation(self, a, b, capsule_radius, t):
        c = self.center + self.velocity * t
        if self.kind == "disk":
            return capsule_disk(a, b, capsule_radius, c, self.radius)
        return capsule_box(a, b, capsule_radius, c, self.half, math.cos(self.angle), math.sin(self.angle))


@dataclass
class NumpyScenario:
    start: np.ndarray
    goal: np.ndarray
    obstacles: list
    dt: float = 1e-3
    duration: float = 20.0
    coeffs: dict = field(default_factory=lambda: dict(PAPER_COEFFS))
    gravity: float = 9.81
    lengths: tuple = (1.01 / 1.13, 0.9)
    capsule_radius: float = 0.05
    friction: tuple = (0.0, 0.0)
    e_range: tuple = (1.5, 3.0)
    torque_gain: tuple = (15.0, 70.0)
    d_mid: tuple = (0.05, 0.20)
    d_far: tuple = (0.15, 0.35)
    approach: tuple = (0.15, 0.15)
    kd: tuple = (8.0, 15.0)
    kp_attract: tuple = (0.0, 0.0)
    sensing_range: float = math.inf
    start_velocity: np.ndarray = field(default_factory=lambda: np.zeros(2))


def spec_case2():
    """Case 2 as docs/design.md section 5 gives it (used when no scenario file is readable)."""
    return NumpyScenario(
        start=np.array([1.0, 0.3]),
        goal=np.array([-1.0, 0.3]),
        obstacles=[
            Obstacle("box", np.array([1.3, 0.5]), half=np.array([0.25, 0.08])),
            Obstacle("disk", np.array([-1.3, 0.25]), radius=0.15),
            Obstacle("disk", np.array([-0.5, -2.6]), radius=0.12, velocity=np.array([0.0, 0.3])),
        ],
    )


class NumpyArm:
    def __init__(self, sc):
        c = sc.coeffs
        self.a1, self.a2, self.a3, self.a4 = c["a1"], c["a2"], c["a3"], c["a4"]
        self.b1, self.b2 = c["b1"], c["b2"]
        self.g = sc.gravity
        self.l1, self.l2 = sc.lengths
        self.friction = np.asarray(sc.friction, dtype=np.float64)

    def gravity(self, q):
        s12 = np.sin(q[0] + q[1])
        return self.g * np.array([self.b1 * np.sin(q[0]) + self.b2 * s12, self.b2 * s12])

    def accel(self, q, v, tau):
        c2, s2 = np.cos(q[1]), np.sin(q[1])
        m12 = self.a3 + self.a2 * c2
        M = np.array([[self.a1 + 2.0 * self.a2 * c2, m12], [m12, self.a4]])
        h = self.a2 * s2
        C = np.array([[-h * v[1], -h * (v[0] + v[1])], [h * v[0], 0.0]])
        return np.linalg.solve(M, tau - C @ v - self.gravity(q) - self.friction * v)

    def segments(self, q):
        elbow = self.l1 * np.array([np.sin(q[0]), -np.cos(q[0])])
        q12 = q[0] + q[1]
        tip = elbow + self.l2 * np.array([np.sin(q12), -np.cos(q12)])
        return (np.zeros(2), elbow), (elbow, tip)


def _side(joint, seg, p, n):
    r = p - joint
    if r[0] == 0.0 and r[1] == 0.0:
        r = seg[1] - seg[0]
    return -1.0 if r[0] * n[1] - r[1] * n[0] > 0.0 else 1.0


class NumpyFuzzyController:
    def __init__(self, sc, arm):
        self.sc = sc
        self.arm = arm
        self.fis = [NumpyPaperFis(sc.e_range[i], sc.d_mid[i], sc.d_far[i]) for i in range(2)]
        self.gain = np.asarray(sc.torque_gain, dtype=np.float64)
        self.kd = np.asarray(sc.kd, dtype=np.float64)
        self.kp = np.asarray(sc.kp_attract, dtype=np.float64)

    def nearest(self, seg, t):
        best = None
        for ob in self.sc.obstacles:
            s, p, o, n = ob.separation(seg[0], seg[1], self.sc.capsule_radius, t)
            if max(s, 0.0) <= self.sc.sensing_range and (best is None or s < best[0]):
                best = (s, p, o, n)
        return best

    def torque(self, q, v, t):
        segs = self.arm.segments(q)
        near = [self.nearest(segs[0], t), self.nearest(segs[1], t)]
        # Joint 1: the nearer of the two links' nearest obstacles (link 1 on ties).
        j1 = None
        if near[0] is not None and near[1] is not None:
            j1 = (1, near[1]) if near[1][0] < near[0][0] else (0, near[0])
        elif near[0] is not None:
            j1 = (0, near[0])
        elif near[1] is not None:
            j1 = (1, near[1])
        joints = [j1, (1, near[1]) if near[1] is not None else None]
        e_f = q - self.sc.goal  # docs/design.md section 1 erratum: Table 2 is fed q - q_d
        tau_f = np.zeros(2)
        d_in = [math.inf, math.inf]
        for i in range(2):
            if joints[i] is None:
                tau_f[i] = self.gain[i] * self.fis[i].evaluate_unsensed(e_f[i])
                continue
            link, (s, p, o, n) = joints[i]
            side = _side(segs[i][0], segs[link], p, n)
            excess = max(s, 0.0) - self.sc.approach[i]
            d = side * (excess if excess > 0.0 else 0.0)  # keeps the sign of zero
            d_in[i] = d
            tau_f[i] = self.gain[i] * self.fis[i].evaluate(e_f[i], d)
        return self.arm.gravity(q) + tau_f - self.kd * v - self.kp * e_f, d_in


def simulate_numpy(sc):
    """Returns dict(t, q, qdot, tau): states at every tick (n + 1), torques (n)."""
    arm = NumpyArm(sc)
    ctrl = NumpyFuzzyController(sc, arm)
    n = int(round(sc.duration / sc.dt))
    h = sc.dt
    q = np.array(sc.start, dtype=np.float64)
    v = np.array(sc.start_velocity, dtype=np.float64)
    qs = np.empty((n + 1, 2))
    vs = np.empty((n + 1, 2))
    taus = np.empty((n, 2))
    qs[0], vs[0] = q, v
    for k in range(n):
        t = k * h
        tau, _ = ctrl.torque(q, v, t)
        k1 = arm.accel(q, v, tau)
        v2 = v + 0.5 * h * k1
        k2 = arm.accel(q + 0.5 * h * v, v2, tau)
        v3 = v + 0.5 * h * k2
        k3 = arm.accel(q + 0.5 * h * v2, v3, tau)
        v4 = v + h * k3
        k4 = arm.accel(q + h * v3, v4, tau)
        q = q + (h / 6.0) * (v + 2.0 * v2 + 2.0 * v3 + v4)
        v = v + (h / 6.0) * (k1 + 2.0 * k2 + 2.0 * k3 + k4)
        qs[k + 1], vs[k + 1], taus[k] = q, v, tau
    return dict(t=np.arange(n + 1) * h, q=qs, qdot=vs, tau=taus)
