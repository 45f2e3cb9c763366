"""Link-capsule vs obstacle separation in plain numpy: disks and (oriented) boxes.

Same quantities as arm_dyn's ``link_capsules.rs`` closed forms: for a capsule with axis
a-b and radius r, ``signed = delta - r`` where delta is the axis' distance to the
obstacle; the closest point on the axis ``p``, on the obstacle ``o`` and the unit
normal ``n`` from link to obstacle.

* Disk: point-segment distance.
* Box, disjoint: in the box frame, the closest pair is among the two endpoint-to-box
  and the four corner-to-segment pairs.
* Box, axis inside the box (a deep collision, never reached by a collision-free run):
  the SAT minimum overlap over the box axes gives the depth and normal; the points are
  approximations (the segment's midpoint and the box face point), unlike arm_dyn's.
"""

import numpy as np

CORNER_SIGNS = np.array([[1.0, 1.0], [-1.0, 1.0], [-1.0, -1.0], [1.0, -1.0]])


def closest_on_segment(a, b, q):
    d = b - a
    dd = d @ d
    lam = 0.0 if dd == 0.0 else min(max(((q - a) @ d) / dd, 0.0), 1.0)
    return a + lam * d


def capsule_disk(a, b, radius, center, disk_radius):
    """(signed distance, p, o, n) of the capsule a-b (radius) and the disk."""
    p = closest_on_segment(a, b, center)
    v = center - p
    length = np.hypot(v[0], v[1])
    if length > 0.0:
        n = v / length
    else:
        d = b - a
        n = np.array([-d[1], d[0]]) / np.hypot(d[0], d[1])
    return length - disk_radius - radius, p, center - disk_radius * n, n


def capsule_box(a, b, radius, center, half, cos, sin):
    """(signed distance, p, o, n) of the capsule a-b (radius) and the box centred at
    ``center`` with half extents ``half`` rotated by the angle (cos, sin)."""
    rot = np.array([[cos, -sin], [sin, cos]])
    al = rot.T @ (a - center)
    bl = rot.T @ (b - center)
    d = bl - al
    dd = d @ d
    # Segment-box intersection test (Liang-Barsky clipping of the segment to the box).
    t0, t1 = 0.0, 1.0
    inside = True
    for k in range(2):
        if d[k] == 0.0:
            if abs(al[k]) > half[k]:
                inside = False
                break
        else:
            ta = (-half[k] - al[k]) / d[k]
            tb = (half[k] - al[k]) / d[k]
            if ta > tb:
                ta, tb = tb, ta
            t0, t1 = max(t0, ta), min(t1, tb)
            if t0 > t1:
                inside = False
                break
    if not inside:
        qa = np.clip(al, -half, half)
        qb = np.clip(bl, -half, half)
        cands_p = [al, bl]
        cands_o = [qa, qb]
        for k in CORNER_SIGNS * half:
            lam = 0.0 if dd == 0.0 else min(max(((k - al) @ d) / dd, 0.0), 1.0)
            cands_p.append(al + lam * d)
            cands_o.append(k)
        ps = np.array(cands_p)
        os_ = np.array(cands_o)
        dist2 = ((os_ - ps) ** 2).sum(axis=1)
        i = int(np.argmin(dist2))
        delta = float(np.sqrt(dist2[i]))
        p, o = ps[i], os_[i]
        n = (o - p) / delta if delta > 0.0 else -np.sign(p) * (np.abs(p) >= half)
        return delta - radius, center + rot @ p, center + rot @ o, rot @ n
    # The axis crosses the box: SAT depth over the box axes (approximate points).
    mid = 0.5 * (al + bl)
    lo = np.minimum(al, bl)
    hi = np.maximum(al, bl)
    escapes = np.array([half[0] - lo[0], hi[0] + half[0], half[1] - lo[1], hi[1] + half[1]])
    j = int(np.argmin(escapes))
    axis = j // 2
    s = 1.0 if j % 2 == 0 else -1.0
    n = np.zeros(2)
    n[axis] = -s
    o = mid.copy()
    o[axis] = s * half[axis]
    return -float(escapes[j]) - radius, center + rot @ mid, center + rot @ o, rot @ n
