"""A plain, vectorised numpy implementation of the paper FIS (the numpy baseline).

All 30 rules are evaluated (product AND, weighted average), no bilinear shortcut: the
memberships of e (5 x N) and d (6 x N) are computed with clipped linear ramps into
contiguous rows, the rule weights are their outer product and the output is
``sum_ij w_ij t_ij / sum_ij w_ij`` (one (6 x 5) @ (5 x N) product and one row-wise dot).
As in pyfuzzy, the sign bit of d chooses between CL and CR at d = 0 (``np.signbit``),
so this one agrees with pyfuzzy at d = +-0.0 too.
"""

import numpy as np

from paper_fis_spec import DF, DM, E, TABLE


class NumpyPaperFis:
    """``NumpyPaperFis(E, Dm, Df).evaluate(e, d)`` on floats or arrays of equal shape."""

    def __init__(self, e_max=E, d_m=DM, d_f=DF):
        self.e_max = float(e_max)
        self.h = self.e_max / 2.0
        self.d_m = float(d_m)
        self.d_f = float(d_f)
        self.table_t = np.ascontiguousarray(np.asarray(TABLE, dtype=np.float64).T)  # 6 x 5
        self.unsensed_col = 0.5 * (self.table_t[0] + self.table_t[5])  # mean of FL, FR

    def e_memberships(self, e):
        """(5, N) memberships of BN SN Z SP BP for a 1-D e."""
        h, em = self.h, self.e_max
        m = np.empty((5, e.size))
        np.clip((-h - e) / h, 0.0, 1.0, out=m[0])
        np.clip(np.minimum((e + em) / h, -e / h), 0.0, 1.0, out=m[1])
        np.clip(1.0 - np.abs(e) / h, 0.0, 1.0, out=m[2])
        np.clip(np.minimum(e / h, (em - e) / h), 0.0, 1.0, out=m[3])
        np.clip((e - h) / h, 0.0, 1.0, out=m[4])
        return m

    def d_memberships(self, d):
        """(6, N) memberships of FL L CL CR R FR for a 1-D d (sign bit decides at 0)."""
        dm, df = self.d_m, self.d_f
        w = df - dm
        left = np.signbit(d)
        m = np.empty((6, d.size))
        np.clip((-dm - d) / w, 0.0, 1.0, out=m[0])
        np.clip(np.minimum((d + df) / w, -d / dm), 0.0, 1.0, out=m[1])
        m[2] = np.where(left, np.clip(1.0 + d / dm, 0.0, 1.0), 0.0)
        m[3] = np.where(left, 0.0, np.clip(1.0 - d / dm, 0.0, 1.0))
        np.clip(np.minimum(d / dm, (df - d) / w), 0.0, 1.0, out=m[4])
        np.clip((d - dm) / w, 0.0, 1.0, out=m[5])
        return m

    def evaluate(self, e, d):
        """Output for floats (a float) or arrays of one shape (an array of that shape)."""
        e = np.asarray(e, dtype=np.float64)
        d = np.asarray(d, dtype=np.float64)
        shape = np.broadcast_shapes(e.shape, d.shape)
        e1 = np.broadcast_to(e, shape).reshape(-1)
        d1 = np.broadcast_to(d, shape).reshape(-1)
        me = self.e_memberships(e1)
        md = self.d_memberships(d1)
        num = np.einsum("jn,jn->n", self.table_t @ me, md)
        den = me.sum(axis=0) * md.sum(axis=0)
        out = (num / den).reshape(shape)
        return float(out) if out.ndim == 0 else out

    def evaluate_unsensed(self, e):
        """No obstacle sensed: the mean of the FL and FR columns (docs/design.md section 3)."""
        e = np.asarray(e, dtype=np.float64)
        me = self.e_memberships(e.reshape(-1))
        out = ((self.unsensed_col @ me) / me.sum(axis=0)).reshape(e.shape)
        return float(out) if out.ndim == 0 else out
