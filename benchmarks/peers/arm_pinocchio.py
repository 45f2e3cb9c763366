"""The physical two-link arm as a Pinocchio model, built programmatically.

Two revolute joints about z (``JointModelRZ``) in the vertical x-y plane, gravity
along -y, angles measured from the downward vertical (docs/design.md section 1): in its own
joint frame each link points along -y, so link i's centre of mass is at (0, -lc_i, 0)
and joint 2 sits at (0, -l1, 0) in joint 1's frame. Each link's inertia about its
centre of mass is I_i about z (the x and y moments play no part in planar motion; they
are set to I_i as well). Pinocchio's ``aba`` / ``crba`` / ``computeCoriolisMatrix`` /
``computeGeneralizedGravity`` then give qddot, M, C and G of the same arm as
``pyfuzzy.TwoLinkArm.from_physical`` with these values.
"""

import numpy as np
import pinocchio as pin

# The benchmark's physical arm (kg, m, m, kg m^2).
MASSES = (2.0, 1.5)
LENGTHS = (0.9, 0.8)
COM = (0.45, 0.4)
INERTIAS = (0.12, 0.08)
GRAVITY = 9.81


def build_model(masses=MASSES, lengths=LENGTHS, com=COM, inertias=INERTIAS, gravity=GRAVITY):
    model = pin.Model()
    model.gravity = pin.Motion(np.array([0.0, -gravity, 0.0]), np.zeros(3))
    parent = 0
    placement = pin.SE3.Identity()
    for i in range(2):
        joint = model.addJoint(parent, pin.JointModelRZ(), placement, f"joint{i + 1}")
        inertia = pin.Inertia(masses[i], np.array([0.0, -com[i], 0.0]),
                              np.diag([inertias[i]] * 3))
        model.appendBodyToJoint(joint, inertia, pin.SE3.Identity())
        parent = joint
        placement = pin.SE3(np.eye(3), np.array([0.0, -lengths[i], 0.0]))
    return model


class PinocchioArm:
    """Per-call wrappers (what a Python user of Pinocchio writes) and loop 'batches'.

    The returned arrays may alias ``data``: copy before the next call if kept.
    """

    def __init__(self, model=None):
        self.model = model if model is not None else build_model()
        self.data = self.model.createData()

    def forward_dynamics(self, q, v, tau):
        return pin.aba(self.model, self.data, q, v, tau)

    def mass_matrix(self, q):
        # The C++ crba fills the upper triangle; the Python binding returns it symmetrised
        # (checked by the agreement test against pyfuzzy's full M).
        return pin.crba(self.model, self.data, q)

    def coriolis_matrix(self, q, v):
        return pin.computeCoriolisMatrix(self.model, self.data, q, v)

    def gravity(self, q):
        return pin.computeGeneralizedGravity(self.model, self.data, q)


def batched(fn, *arrays):
    """Pinocchio has no batch API for a single model from Python: loop over the
    leading dimension, copying each result into a preallocated output."""
    n = arrays[0].shape[0]
    first = np.asarray(fn(*(a[0] for a in arrays)))
    out = np.empty((n,) + first.shape)
    out[0] = first
    for k in range(1, n):
        out[k] = fn(*(a[k] for a in arrays))
    return out
