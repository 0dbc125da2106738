"""The controller step (10)-(16) in plain NumPy, from a snarc.Controller's ``params`` dict: the
reference for the Python benchmarks (bench/python_bench.py, bench/numpy_closed_loop.py).
Not a library: no input checks, no rejected-sample handling (snarc's safety checks)."""
import numpy as np

EPS = np.finfo(float).eps


def saturation(sats):
    """s(x) per joint for one kind shared by every joint (identity, tanh, linear_tanh (29))."""
    kinds = {s["kind"] for s in sats}
    if len(kinds) != 1:
        raise ValueError(f"saturation kinds differ between joints: {sorted(kinds)}")
    kind = kinds.pop()
    m = np.array([s["M"] for s in sats])
    if kind == "identity":
        return lambda x: x
    if kind == "tanh":
        return lambda x: m * np.tanh(x / m)
    l_ = np.array([s["L"] for s in sats])
    w = m - l_
    return lambda x: np.where(x > l_, l_ + w * np.tanh((x - l_) / w), np.where(x < -l_, -l_ + w * np.tanh((x + l_) / w), x))


class NumpyStep:
    """Controller step (10)-(16) in NumPy with the C++ core's order of operations (so that the
    results agree to rounding): observer, saturations, network with the run-time sigma cap,
    robust term, clamp, adaptation with projection (row_ball or box set)."""

    def __init__(self, p, observer_start="integral_zero"):
        self.p = p
        self.sat_e, self.sat_c = saturation(p["error_sat"]), saturation(p["control_sat"])
        net = p["network"]
        self.C, self.gain, self.off = net["centres"], net["gain"], net["offset"]
        self.inv_w2 = 1.0 / net["width"] ** 2
        self.K1, self.Lam, self.kd, self.GW = p["K1"], p["Lambda"], p["kd"], p["Gamma_W"]
        count = float(len(self.C))
        # effective_sigma_sup(), effective_sigma_sup1() of controller_params.hpp
        self.cap2 = min(p["sigma_sup"], np.sqrt(count)) if p["sigma_sup"] > 0 else np.sqrt(count)
        if p["sigma_sup1"] > 0:
            self.cap1 = min(p["sigma_sup1"], count)
        else:
            self.cap1 = min(np.sqrt(count) * p["sigma_sup"], count) if p["sigma_sup"] > 0 else count
        self.set_kind, self.wbar = p["weight_set"]["kind"], p["weight_set"]["bound"]
        if self.set_kind not in ("row_ball", "box"):
            raise ValueError(f"weight_set.kind {self.set_kind}: only row_ball and box are transcribed")
        if observer_start not in ("integral_zero", "estimate_at_rest"):
            raise ValueError(f"observer_start {observer_start}: expected integral_zero or estimate_at_rest")
        self.at_rest = observer_start == "estimate_at_rest"
        g = p["gamma_d"]
        self.gamma_d = (lambda t: g["gamma0"]) if g["tau"] <= 0 else \
            (lambda t: g["gamma_inf"] + (g["gamma0"] - g["gamma_inf"]) * np.exp(-max(t, 0.0) / g["tau"]))

    def reset(self, q0, qd_d0=None):
        self.q_hat = np.array(q0, dtype=float)
        self.integral = np.zeros_like(self.q_hat)
        if self.at_rest and qd_d0 is not None:
            self.integral = -np.asarray(qd_d0) / (self.kd * self.Lam)
        self.W = np.zeros((len(self.q_hat), len(self.C)))
        self.alpha = self.p["alpha0"]

    def step(self, t, ts, q, q_d, qd_d, qdd_d):
        p = self.p
        z = q - self.q_hat
        s_z = self.sat_e(z)
        qhd = qd_d + self.kd * self.Lam * self.integral + self.Lam * s_z + self.kd * z      # (15)-(16)
        s_e = self.sat_e(q - q_d)
        r_hat = qhd - qd_d + self.Lam * s_e + self.Lam * s_z                               # (13)
        v = qhd - self.Lam * s_z - qd_d + self.Lam * s_e
        u_fb = -self.sat_c(self.K1 @ v)
        xs = (np.concatenate([q_d, qd_d, qdd_d]) - self.off) * self.gain
        sigma = np.exp(-((xs - self.C) ** 2).sum(axis=1) * self.inv_w2)                    # (3)
        sn, s1 = np.sqrt(sigma @ sigma), sigma.sum()
        if sn > self.cap2 or s1 > self.cap1:
            c = min(self.cap2 / sn if sn > self.cap2 else 1.0, self.cap1 / s1 if s1 > self.cap1 else 1.0)
            sigma = sigma * (c * (1 - 4 * EPS))
        u_nn = -self.W @ sigma
        u_rb = -self.alpha * np.tanh(p["nu"] * self.alpha * r_hat / self.gamma_d(t))
        u = np.clip(u_fb + u_nn + u_rb, -p["output_limit"], p["output_limit"])              # (10)
        self.W += (ts * self.GW * r_hat)[:, None] * sigma[None, :]                         # (11)
        if self.set_kind == "box":
            np.clip(self.W, -self.wbar[:, None], self.wbar[:, None], out=self.W)
        else:
            norms = np.sqrt((self.W ** 2).sum(axis=1))
            over = norms > self.wbar
            self.W[over] *= (self.wbar[over] / norms[over] * (1 - 4 * EPS))[:, None]
        self.alpha = min(max(self.alpha + ts * p["gamma_alpha"] * np.sqrt(r_hat @ r_hat), 0.0), p["alpha_bar"])  # (12)
        self.q_hat = self.q_hat + ts * qhd
        self.integral = self.integral + ts * s_z
        return u
