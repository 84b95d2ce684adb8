"""Rotation matrices and unit quaternions, for the baselines (issue 13).

The project's attitude is an MRP ``sigma`` with ``R(sigma)`` mapping inertial
vectors into the body frame (:mod:`model.mrp`).  The baselines are written in
the conventions of their sources: Lee et al. in rotation matrices that map body
vectors into the inertial frame, PX4 in unit quaternions that do the same.  This
module converts between the three, in one place:

* ``C = R(sigma)^T`` is the body-to-inertial matrix (Lee's ``R``; its columns are
  the body axes in inertial components, ``C e3`` is the thrust axis);
* ``q = [q0, q1, q2, q3]`` (scalar first, Hamilton product) rotates body
  vectors into the inertial frame, ``v_I = q v_B q*``; it is
  ``scipy.spatial.transform.Rotation.from_mrp(sigma)`` (whose ``as_quat`` is
  scalar last), and ``sigma = q_vec / (1 + q0)`` for ``q0 >= 0``.

Every function builds CasADi ``SX`` expressions and never divides by zero: the
branches that a degenerate input needs are chosen by ``if_else``.
"""
from __future__ import annotations

import casadi as ca

from . import mrp

#: Below this norm a vector counts as zero where a function normalises it.
EPS = 1e-9


def vee(S):
    """The vector of a skew-symmetric matrix, ``vee(hat(a)) = a``; of any 3 x 3
    matrix it takes the skew part, ``vee((S - S^T) / 2)``."""
    return 0.5 * ca.vertcat(S[2, 1] - S[1, 2], S[0, 2] - S[2, 0], S[1, 0] - S[0, 1])


def body_to_inertial(sigma):
    """``C = R(sigma)^T``: body components to inertial components (Lee's ``R``)."""
    return mrp.R(sigma).T


def quat_from_mrp(sigma):
    """Unit quaternion (scalar first, body to inertial) of the MRP ``sigma``:
    ``q0 = (1 - |s|^2) / (1 + |s|^2)``, ``q_vec = 2 s / (1 + |s|^2)``."""
    s2 = ca.dot(sigma, sigma)
    return ca.vertcat(1 - s2, 2 * sigma) / (1 + s2)


def mrp_from_quat(q):
    """The MRP of the unit quaternion ``q``, in the set with ``|sigma| <= 1``
    (``q`` and ``-q`` give the same attitude; the one with ``q0 >= 0`` is taken)."""
    qc = canonical(q)
    return qc[1:4] / (1 + qc[0])


def canonical(q):
    """``q`` or ``-q``, whichever has ``q0 >= 0`` (the same rotation; ``q0 = 0``
    keeps ``q``)."""
    return ca.if_else(q[0] < 0, -q, q)


def quat_multiply(a, b):
    """Hamilton product ``a b`` (scalar first): the rotation ``b`` followed by ``a``."""
    a0, av = a[0], a[1:4]
    b0, bv = b[0], b[1:4]
    return ca.vertcat(a0 * b0 - ca.dot(av, bv), a0 * bv + b0 * av + ca.cross(av, bv))


def quat_conjugate(q):
    """``q*``, the inverse of a unit quaternion."""
    return ca.vertcat(q[0], -q[1:4])


def quat_rotate(q, v):
    """``q v q*`` of a 3-vector ``v`` (body to inertial for the attitude quaternion)."""
    return quat_to_matrix(q) @ v


def quat_to_matrix(q):
    """The rotation matrix of the unit quaternion ``q`` (body to inertial)."""
    q0, q1, q2, q3 = q[0], q[1], q[2], q[3]
    return ca.vertcat(
        ca.horzcat(1 - 2 * (q2 ** 2 + q3 ** 2), 2 * (q1 * q2 - q0 * q3), 2 * (q1 * q3 + q0 * q2)),
        ca.horzcat(2 * (q1 * q2 + q0 * q3), 1 - 2 * (q1 ** 2 + q3 ** 2), 2 * (q2 * q3 - q0 * q1)),
        ca.horzcat(2 * (q1 * q3 - q0 * q2), 2 * (q2 * q3 + q0 * q1), 1 - 2 * (q1 ** 2 + q2 ** 2)))


def quat_from_matrix(C):
    """The unit quaternion (``q0 >= 0``) of a rotation matrix ``C`` (Shepperd's method).

    Of ``4 q0^2 = 1 + tr C`` and ``4 q_i^2 = 1 + 2 C_ii - tr C`` the largest is
    taken as the pivot (at least 1), so no division comes near zero for any
    rotation, the half turns included.
    """
    tr = C[0, 0] + C[1, 1] + C[2, 2]
    cands = [1 + tr, 1 + 2 * C[0, 0] - tr, 1 + 2 * C[1, 1] - tr, 1 + 2 * C[2, 2] - tr]
    # the four closed forms, each dividing by its own pivot's root (guarded)
    forms = []
    for k, c in enumerate(cands):
        r = ca.sqrt(ca.fmax(c, EPS))          # = 2 |q_k|
        if k == 0:
            forms.append(ca.vertcat(r / 2, (C[2, 1] - C[1, 2]) / (2 * r),
                                    (C[0, 2] - C[2, 0]) / (2 * r), (C[1, 0] - C[0, 1]) / (2 * r)))
        elif k == 1:
            forms.append(ca.vertcat((C[2, 1] - C[1, 2]) / (2 * r), r / 2,
                                    (C[0, 1] + C[1, 0]) / (2 * r), (C[0, 2] + C[2, 0]) / (2 * r)))
        elif k == 2:
            forms.append(ca.vertcat((C[0, 2] - C[2, 0]) / (2 * r), (C[0, 1] + C[1, 0]) / (2 * r),
                                    r / 2, (C[1, 2] + C[2, 1]) / (2 * r)))
        else:
            forms.append(ca.vertcat((C[1, 0] - C[0, 1]) / (2 * r), (C[0, 2] + C[2, 0]) / (2 * r),
                                    (C[1, 2] + C[2, 1]) / (2 * r), r / 2))
    q, best = forms[0], cands[0]
    for c, f in zip(cands[1:], forms[1:]):
        take = c > best
        q = ca.if_else(take, f, q)
        best = ca.if_else(take, c, best)
    return canonical(q)


def mrp_from_matrix(C):
    """The MRP (``|sigma| <= 1``) of the body-to-inertial matrix ``C``, so that
    ``R(sigma) = C^T``."""
    return mrp_from_quat(quat_from_matrix(C))


def quat_from_two_vectors(u, v):
    """The shortest rotation taking the direction of ``u`` onto that of ``v``.

    ``q = [|u||v| + u.v, u x v]`` normalised.  For opposite directions the axis is
    undefined; then the half turn about the axis ``u x e`` is returned, ``e`` the
    basis vector least aligned with ``u`` (ties to the lower index), as PX4's
    ``Quaternion(src, dst)`` does.
    """
    nu, nv = ca.norm_2(u), ca.norm_2(v)
    cr = ca.cross(u, v)
    dt = ca.dot(u, v)
    q_reg = ca.vertcat(nu * nv + dt, cr)
    au = ca.fabs(u)
    e = ca.if_else(au[0] <= ca.fmin(au[1], au[2]), ca.DM([1, 0, 0]),
                   ca.if_else(au[1] <= au[2], ca.DM([0, 1, 0]), ca.DM([0, 0, 1])))
    q_half = ca.vertcat(0, ca.cross(u, e))
    opposite = ca.logic_and(ca.norm_2(cr) <= EPS * nu * nv, dt < 0)
    q = ca.if_else(opposite, q_half, q_reg)
    return q / ca.fmax(ca.norm_2(q), EPS)
