"""Rudder forces (MMG standard, Yasukawa & Yoshimura 2015, eqs. 13-15 and 23-24).

One component with an inflow model and a lift model: the core provides the MMG inflow
(propeller race with factor kappa, flow straightening gamma_R) and the linear
f_alpha sin(alpha_R) normal force.
"""

from __future__ import annotations

import math

from shipsim.models._jit import jit_inline


@jit_inline
def rudder_inflow_mmg(u_P: float, n: float, K_T: float, D_P: float, H_R: float,
                      epsilon: float, kappa: float) -> float:
    """Longitudinal inflow velocity to the rudder u_R [m/s] (YY15 eq. 23).

    u_R = epsilon u_P sqrt(eta {1 + kappa [sqrt(1 + 8 K_T/(pi J^2)) - 1]}^2 + (1 - eta)),
    eta = D_P/H_R, written without division by J as
    u_R = epsilon sqrt(eta [u_P + kappa (sqrt(u_P^2 + 8 K_T n^2 D_P^2/pi) - u_P)]^2
          + (1 - eta) u_P^2),
    which is identical for u_P > 0 and stays finite at J = 0. u_P = (1 - w_P) u [m/s].
    Where the loading under the square root turns negative (K_T < 0 far beyond the
    self-propulsion point) the race term sqrt(...) is set to zero, which keeps u_R
    continuous there (it then lies below epsilon u_P).
    """
    eta = D_P / H_R
    load = u_P * u_P + K_T * (8.0 / math.pi * n * n * D_P * D_P)  # K_T last: it comes last
    race = math.sqrt(load) if load > 0.0 else 0.0
    inner = u_P + kappa * (race - u_P)
    return epsilon * math.sqrt(eta * inner * inner + (1.0 - eta) * u_P * u_P)


@jit_inline
def rudder_lateral_inflow_mmg(U: float, beta: float, r_prime: float, l_R_prime: float,
                              gamma_R_pos: float, gamma_R_neg: float) -> float:
    """Lateral inflow velocity to the rudder v_R [m/s] with flow straightening (YY15 eq. 24).

    v_R = U gamma_R beta_R, beta_R = beta - l'_R r' [rad]; gamma_R = gamma_R_pos for
    beta_R > 0, gamma_R_neg otherwise.
    """
    beta_R = beta - l_R_prime * r_prime
    gamma = gamma_R_pos if beta_R > 0.0 else gamma_R_neg
    return U * gamma * beta_R


@jit_inline
def rudder_normal_force_linear(u_R: float, v_R: float, delta: float, rho: float, A_R: float,
                               f_alpha: float) -> tuple[float, float]:
    """Rudder normal force F_N [N] and effective inflow angle alpha_R [rad] (YY15 eqs. 13, 14).

    F_N = 0.5 rho A_R U_R^2 f_alpha sin(alpha_R), U_R^2 = u_R^2 + v_R^2,
    alpha_R = delta - atan2(v_R, u_R).
    """
    alpha_R = delta - math.atan2(v_R, u_R)
    return 0.5 * rho * A_R * (u_R * u_R + v_R * v_R) * f_alpha * math.sin(alpha_R), alpha_R


@jit_inline
def rudder_forces_mmg(F_N: float, delta: float, t_R: float, a_H: float, x_R: float,
                      x_H: float) -> tuple[float, float, float]:
    """Rudder and hull-rudder interaction forces X_R, Y_R [N], N_R [N m] (YY15 eq. 15).

    X_R = -(1 - t_R) F_N sin(delta), Y_R = -(1 + a_H) F_N cos(delta),
    N_R = -(x_R + a_H x_H) F_N cos(delta). x_R = x'_R L_pp and x_H = x'_H L_pp are
    DIMENSIONAL lengths [m] (a public implementation used x'_R here, shipmmg issue #31).
    """
    s = math.sin(delta)
    c = math.cos(delta)
    return -(1.0 - t_R) * F_N * s, -(1.0 + a_H) * F_N * c, -(x_R + a_H * x_H) * F_N * c
