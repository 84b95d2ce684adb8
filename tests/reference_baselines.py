"""Independent numpy references of the two baselines (issue 13), written in their
sources' own frames, for the tests.

* :func:`lee_ned`: Lee, Leok, McClamroch (CDC 2010) in their frames: inertial
  ``e3`` down, body ``b3`` down, thrust along ``-b3``, ``R`` body to inertial,
  ``m v' = m g e3 - f R e3``.  The desired rate and angular acceleration come
  from closed-form derivatives of the unit vectors (not CasADi).
* :func:`px4_ned`: the PX4-style cascade in PX4's NED / forward-right-down
  frames, step by step as PX4's ``PositionControl``, ``ControlMath``,
  ``AttitudeControl`` and ``RateControl`` do it, with a quaternion class of its
  own.

The frame map between this project (inertial z up, thrust along +b3, ``R(sigma)``
inertial to body) and theirs is ``F = diag(1, -1, -1)`` on both the inertial and
the body components (:func:`to_ned`); the tests map this project's state in,
run the reference and map the wrench back, so the map itself is tested too.
"""
from __future__ import annotations

import math

import numpy as np
from scipy.spatial.transform import Rotation

F = np.diag([1.0, -1.0, -1.0])
E3 = np.array([0.0, 0.0, 1.0])


def hat(a):
    return np.array([[0, -a[2], a[1]], [a[2], 0, -a[0]], [-a[1], a[0], 0]])


def vee(S):
    return np.array([S[2, 1], S[0, 2], S[1, 0]])


def to_ned(sigma, omega):
    """``(R_L, Omega_L)``: their body-to-inertial matrix and body rate for this
    project's MRP ``sigma`` (``R(sigma)^T`` is body to inertial, SciPy) and rate."""
    C = Rotation.from_mrp(sigma).as_matrix()
    return F @ C @ F, F @ omega


def _unit_derivatives(a, da, dda):
    """``(n, n', n'')`` of ``n = a / |a|`` along ``a(t)`` (closed form)."""
    r = np.linalg.norm(a)
    n = a / r
    rd = n @ da
    nd = (da - n * rd) / r
    rdd = nd @ da + n @ dda
    ndd = (dda - 2 * rd * nd - n * rdd) / r
    return n, nd, ndd


def lee_ned(x, v, R, W, xd, vd, ad, jd, sd, b1d, m, g, J, k_x, k_v, k_R, k_W,
            Delta=np.zeros(3), tau_hat=np.zeros(3)):
    """Lee et al.'s ``(f, M)`` in their frames (all arguments in their coordinates).

    ``Delta``: a force estimate added to the model (``m v' = m g e3 - f R e3 +
    Delta``) and compensated, ``tau_hat`` a torque estimate (the project's
    ``baseline_ndo``).  Returns the thrust, the moment and a dict of the
    intermediate quantities (``R_d, W_d, W_d_dot, e_R, e_W, Psi``).
    """
    e_x, e_v = x - xd, v - vd
    A = -k_x * e_x - k_v * e_v - m * g * E3 + m * ad - Delta
    Re3 = R @ E3
    f = -A @ Re3
    Rd_e3 = R @ hat(W) @ E3
    acc = g * E3 - f / m * Re3 + Delta / m          # the law's predicted acceleration
    A_d = -k_x * e_v - k_v * (acc - ad) + m * jd
    f_d = -(A_d @ Re3 + A @ Rd_e3)
    acc_d = -(f_d * Re3 + f * Rd_e3) / m
    A_dd = -k_x * (acc - ad) - k_v * (acc_d - jd) + m * sd
    b3, b3_d, b3_dd = _unit_derivatives(-A, -A_d, -A_dd)
    c = np.cross(b3, b1d)
    b2, b2_d, b2_dd = _unit_derivatives(c, np.cross(b3_d, b1d), np.cross(b3_dd, b1d))
    b1 = np.cross(b2, b3)
    b1_d = np.cross(b2_d, b3) + np.cross(b2, b3_d)
    b1_dd = np.cross(b2_dd, b3) + 2 * np.cross(b2_d, b3_d) + np.cross(b2, b3_dd)
    Rd = np.column_stack([b1, b2, b3])
    Rd_d = np.column_stack([b1_d, b2_d, b3_d])
    Rd_dd = np.column_stack([b1_dd, b2_dd, b3_dd])
    Wd = vee(Rd.T @ Rd_d)
    Wd_d = vee(Rd.T @ Rd_dd - hat(Wd) @ hat(Wd))
    e_R = 0.5 * vee(Rd.T @ R - R.T @ Rd)
    e_W = W - R.T @ Rd @ Wd
    M = (-k_R * e_R - k_W * e_W + np.cross(W, J @ W)
         - J @ (hat(W) @ R.T @ Rd @ Wd - R.T @ Rd @ Wd_d) - tau_hat)
    Psi = 0.5 * np.trace(np.eye(3) - Rd.T @ R)
    return f, M, {"R_d": Rd, "W_d": Wd, "W_d_dot": Wd_d, "e_R": e_R, "e_W": e_W, "Psi": Psi}


# ---------------------------------------------------------------- PX4 in NED
class Quat:
    """A unit quaternion, scalar first, Hamilton product, body (FRD) to world (NED)."""

    def __init__(self, q):
        self.q = np.asarray(q, float)

    def __mul__(self, o):
        a0, a = self.q[0], self.q[1:]
        b0, b = o.q[0], o.q[1:]
        return Quat(np.concatenate([[a0 * b0 - a @ b], a0 * b + b0 * a + np.cross(a, b)]))

    def inv(self):
        return Quat(np.concatenate([[self.q[0]], -self.q[1:]]))

    def canonical(self):
        return Quat(-self.q) if self.q[0] < 0 else self

    def dcm(self):
        return Rotation.from_quat(np.r_[self.q[1:], self.q[0]]).as_matrix()

    @staticmethod
    def from_dcm(C):
        x, y, z, w = Rotation.from_matrix(C).as_quat()
        return Quat([w, x, y, z]).canonical()

    @staticmethod
    def between(src, dst):
        """PX4's ``Quaternion(src, dst)``: the shortest rotation from src to dst."""
        cr = np.cross(src, dst)
        dt = src @ dst
        if np.linalg.norm(cr) < 1e-9 * np.linalg.norm(src) * np.linalg.norm(dst) and dt < 0:
            a = np.abs(src)
            e = np.eye(3)[0 if a[0] <= min(a[1], a[2]) else (1 if a[1] <= a[2] else 2)]
            q = np.r_[0.0, np.cross(src, e)]
        else:
            q = np.r_[dt + math.sqrt((src @ src) * (dst @ dst)), cr]
        return Quat(q / np.linalg.norm(q))


def quat_to_ned(sigma):
    """PX4's attitude quaternion (FRD to NED) for this project's MRP."""
    x, y, z, w = Rotation.from_mrp(sigma).as_quat()
    return Quat([w, x, -y, -z]).canonical()


def _constrain_xy(v0, v1, vmax):
    if np.linalg.norm(v0 + v1) <= vmax:
        return v0 + v1
    if np.linalg.norm(v0) >= vmax:
        return v0 / np.linalg.norm(v0) * vmax
    if np.linalg.norm(v0) < 1e-3:
        return v1 / np.linalg.norm(v1) * vmax
    u1 = v1 / np.linalg.norm(v1)
    mm = u1 @ v0
    c = v0 @ v0 - vmax ** 2
    return v0 + u1 * (-mm + math.sqrt(mm * mm - c))


def _limit_tilt(b, world, t_max):
    d = float(np.clip(b @ world, -1, 1))
    ang = min(math.acos(d), t_max)
    rej = b - d * world
    if rej @ rej < 1e-12:
        rej = np.array([1.0, 0, 0])
    return math.cos(ang) * world + math.sin(ang) * rej / np.linalg.norm(rej)


def px4_ned(pos, vel, q, W, pos_sp, vel_ff, acc_ff, yaw_sp, st, p, Delta=np.zeros(3),
            tau_hat=np.zeros(3)):
    """One sample of the PX4-style cascade in NED.  ``st``: dict of its states in
    NED/FRD (``vel_int, rate_int, omega_lp, v_lp``), ``p``: the parameter values
    by name.  Returns thrust (N), torque (N m, FRD), and the intermediate values."""
    g, hover = p["g"], 1.0 / p["r"]
    # position P
    Kp = np.array([p["px4_pos_p_xy"]] * 2 + [p["px4_pos_p_z"]])
    vel_sp_pos = (pos_sp - pos) * Kp
    vsp = np.empty(3)
    vsp[:2] = _constrain_xy(vel_sp_pos[:2], vel_ff[:2], p["px4_vel_max_xy"])
    vsp[2] = np.clip(vel_sp_pos[2] + vel_ff[2], -p["px4_vel_max_up"], p["px4_vel_max_down"])
    # velocity PID (D on the measured acceleration)
    Kv = np.array([p["px4_vel_p_xy"]] * 2 + [p["px4_vel_p_z"]])
    Kd = np.array([p["px4_vel_d_xy"]] * 2 + [p["px4_vel_d_z"]])
    vel_dot = 2 * math.pi * p["px4_veld_cutoff"] * (vel - st["v_lp"])
    vel_err = vsp - vel
    acc_sp = acc_ff + vel_err * Kv + st["vel_int"] - vel_dot * Kd - Delta / p["m"]
    # acceleration control (NED: body z points down; thrust is along -body z)
    body_z = np.array([-acc_sp[0], -acc_sp[1], g])
    body_z = _limit_tilt(body_z / np.linalg.norm(body_z), E3, math.radians(p["px4_tilt_max"]))
    collective = acc_sp[2] * (hover / g) - hover
    collective /= E3 @ body_z
    thr = body_z * collective
    # vertical anti-windup, saturation
    if (thr[2] >= -p["px4_thr_min"] and vel_err[2] >= 0) or \
            (thr[2] <= -p["px4_thr_max"] and vel_err[2] <= 0):
        vel_err[2] = 0.0
    thr[2] = np.clip(thr[2], -p["px4_thr_max"], -p["px4_thr_min"])
    xy_max = math.sqrt(max(p["px4_thr_max"] ** 2 - thr[2] ** 2, 0.0))
    if np.linalg.norm(thr[:2]) > xy_max:
        thr[:2] = thr[:2] / np.linalg.norm(thr[:2]) * xy_max
    produced = thr[:2] * (g / hover)
    acc_lim = produced if acc_sp[:2] @ acc_sp[:2] > produced @ produced else acc_sp[:2]
    vel_err[:2] = vel_err[:2] - 2 / p["px4_vel_p_xy"] * (acc_sp[:2] - acc_lim)
    Ki = np.array([p["px4_vel_i_xy"]] * 2 + [p["px4_vel_i_z"]])
    vel_int_increment = vel_err * Ki          # times dt
    # bodyzToAttitude(-thr, yaw)
    bz = -thr / np.linalg.norm(thr)
    y_c = np.array([-math.sin(yaw_sp), math.cos(yaw_sp), 0.0])
    bx = np.cross(y_c, bz)
    if bz[2] < 0:
        bx = -bx
    if abs(bz[2]) < 1e-6:
        bx = np.array([0, 0, 1.0])
    bx /= np.linalg.norm(bx)
    R_sp = np.column_stack([bx, np.cross(bz, bx), bz])
    f = np.linalg.norm(thr) * p["r"] * p["m"] * g
    # AttitudeControl::update
    qd = Quat.from_dcm(R_sp)
    e_z, e_z_d = q.dcm()[:, 2], qd.dcm()[:, 2]
    qd_red = Quat.between(e_z, e_z_d)
    if abs(qd_red.q[1]) > 1 - 1e-5 or abs(qd_red.q[2]) > 1 - 1e-5:
        qd_red = qd
    else:
        qd_red = qd_red * q
    q_mix = (qd_red.inv() * qd).canonical()
    c0, c3 = np.clip(q_mix.q[0], -1, 1), np.clip(q_mix.q[3], -1, 1)
    w = p["px4_yaw_weight"]
    qd_w = qd_red * Quat([math.cos(w * math.acos(c0)), 0, 0, math.sin(w * math.asin(c3))])
    qe = (q.inv() * qd_w).canonical()
    eq = 2 * qe.q[1:]
    K = np.array([p["px4_att_p_rp"], p["px4_att_p_rp"], p["px4_att_p_yaw"] / w])
    lim = np.radians([p["px4_rate_max_rp"]] * 2 + [p["px4_rate_max_yaw"]])
    rate_sp = np.clip(eq * K, -lim, lim)
    # RateControl::update
    KP = np.array([p["px4_rate_p_rp"]] * 2 + [p["px4_rate_p_yaw"]])
    KI = np.array([p["px4_rate_i_rp"]] * 2 + [p["px4_rate_i_yaw"]])
    KD = np.array([p["px4_rate_d_rp"]] * 2 + [p["px4_rate_d_yaw"]])
    KFF = np.array([p["px4_rate_ff_rp"]] * 2 + [p["px4_rate_ff_yaw"]])
    ang_acc = 2 * math.pi * p["px4_dgyro_cutoff"] * (W - st["omega_lp"])
    rate_err = rate_sp - W
    u = KP * rate_err + st["rate_int"] - KD * ang_acc + KFF * rate_sp
    F_max = p["r"] * p["m"] * g / 4
    tau_max = np.array([2 * p["d"] * F_max] * 2 + [2 * p["c"] * F_max])
    M = tau_max * u - tau_hat
    return f, M, {"thr": thr, "R_sp": R_sp, "rate_sp": rate_sp, "rate_err": rate_err,
                  "vel_int_increment": vel_int_increment, "KI": KI, "qd_w": qd_w}


def px4_rate_integral(rate_int, rate_err, KI, lim, sat_pos, sat_neg, dt):
    """PX4's ``RateControl::updateIntegral``."""
    out = rate_int.copy()
    for i in range(3):
        e = rate_err[i]
        if sat_pos[i]:
            e = min(e, 0.0)
        if sat_neg[i]:
            e = max(e, 0.0)
        i_factor = max(0.0, 1 - (e / math.radians(400)) ** 2)
        out[i] = np.clip(rate_int[i] + i_factor * KI[i] * e * dt, -lim[i], lim[i])
    return out
