"""Packed layouts shared by the Python binder and the compiled kernel.

The compiled right-hand side reads a vessel's coefficients from one float64 array ``P``; the
indices below name its slots. Protocol steps are packed into an int array (codes) and a float
array (parameters) whose columns are named here too. Integer constants are compile-time
constants for numba.
"""

from __future__ import annotations

# ---- vessel parameter array P (all SI, dimensional unless marked ') -----------------------
P_L = 0  # L_pp [m]
P_D = 1  # draught d [m]
P_RHO = 2  # water density [kg/m^3]
P_M = 3  # mass m = rho * displacement [kg]
P_XG = 4  # x_G [m]
P_IZG = 5  # I_zG = m k_zz^2 [kg m^2]
P_MX = 6  # surge added mass m_x [kg]
P_MY = 7  # sway added mass m_y [kg]
P_JZ = 8  # added yaw moment of inertia J_z [kg m^2]
P_HULL_MODEL = 9  # hull model code (components.hull)
P_HULL = 10  # 17 MMG hull derivatives [-], order of schema.MMG_HULL_NAMES
N_HULL = 17
P_PROP_MODEL = P_HULL + N_HULL  # 27: propeller model code (components.propeller)
P_DP = 28  # propeller diameter [m]
P_XP = 29  # x'_P [-]
P_TP = 30  # thrust deduction t_P [-]
P_WP0 = 31  # wake fraction in straight motion w_P0 [-]
P_K0 = 32  # K_T polynomial k_0 [-]
P_K1 = 33  # k_1 [-]
P_K2 = 34  # k_2 [-]
P_C1 = 35  # wake change C_1 [-] (0 = constant wake)
P_C2P = 36  # C_2 for beta_P > 0 [-]
P_C2N = 37  # C_2 for beta_P < 0 [-]
P_RUD_MODEL = 38  # rudder model code (components.rudder)
P_AR = 39  # rudder area [m^2]
P_HR = 40  # rudder span [m]
P_FA = 41  # lift gradient f_alpha [-]
P_XR = 42  # x_R [m] (dimensional)
P_TR = 43  # t_R [-]
P_AH = 44  # a_H [-]
P_XH = 45  # x_H [m] (dimensional)
P_EPS = 46  # epsilon [-]
P_KAPPA = 47  # kappa [-]
P_LR = 48  # l'_R [-]
P_GRP = 49  # gamma_R for beta_R > 0 [-]
P_GRN = 50  # gamma_R for beta_R < 0 [-]
P_DMAX = 51  # largest rudder angle [rad]
P_DRATE = 52  # largest rudder rate [rad/s]
P_NMAX = 53  # largest propeller rate [1/s] (rate-ordered shafts)
P_NRATE = 54  # largest propeller rate of change [1/s^2]
P_ULIM = 55  # speed beyond which a run is declared diverged [m/s]
P_RLIM = 56  # yaw rate beyond which a run is declared diverged [rad/s]

# ---- equations of motion (filled per hull model by engine.bind) --------------------------
#   M_u du/dt = X + C_VR v r + C_RR r^2
#   A11 dv/dt + A12 dr/dt = Y - C_UR u r
#   A21 dv/dt + A22 dr/dt = N - C_NUR u r
# MMG (added-mass coupling explicit): M_u = m + m_x, C_VR = m + m_y, C_RR = x_G m,
#   A11 = m + m_y, A12 = A21 = x_G m, A22 = I_zG + x_G^2 m + J_z, C_UR = m + m_x, C_NUR = x_G m.
# Taylor expansion (rigid-body terms lumped into the coefficients): M_u = m - X_udot,
#   A11 = m - Y_vdot, A12 = m x_G - Y_rdot, A21 = m x_G - N_vdot, A22 = I_z - N_rdot,
#   C_VR = C_RR = C_NUR = 0, C_UR = the source's explicit centripetal mass (0 if lumped).
P_MU = 57  # [kg]
P_CVR = 58  # [kg]
P_CRR = 59  # [kg m]
P_A11 = 60  # [kg]
P_A12 = 61  # [kg m]
P_A21 = 62  # [kg m]
P_A22 = 63  # [kg m^2]
P_CUR = 64  # [kg]
P_CNUR = 65  # [kg m]

# ---- steering gear ----------------------------------------------------------------------
P_GEAR = 66  # steering-gear code (components.rudder GEAR_*)
P_GEAR_K = 67  # GEAR_LAG: rate gain [1/s] (d delta/dt = K clamp(order - delta, +-E))
P_GEAR_E = 68  # GEAR_LAG: error limit E [rad]

# ---- propulsion: shaft, plant, engine-order state ---------------------------------------
P_SHAFT = 69  # shaft code (components.machinery: RATE, n follows the order; PLANT)
P_KG = 70  # reduction gear ratio k_g = n_E / n [-]
P_ISHAFT = 71  # drive-train inertia at propeller speed I [kg m^2]
P_ETA_SH = 72  # shaft transmission factor 1 - friction fraction [-]
P_GT_NN = 73  # engine speed norm [1/s] (x = n_E / P_GT_NN)
P_GT_WN = 74  # fuel-flow norm [kg/s] (w = W_f / P_GT_WN)
P_GT_QN = 75  # torque norm [N m] (q = Q_E / P_GT_QN)
P_GT_A0 = 76  # A(w) = a0 + a1 w + a2 w^2 [-]
P_GT_A1 = 77
P_GT_A2 = 78
P_GT_B0 = 79  # QE1(w) = b0 + b1 w [-]
P_GT_B1 = 80
P_GT_QLIM = 81  # torque limit [N m]
P_GT_RULE = 82  # components.machinery LIMIT_MIN or LIMIT_ANALOG
P_GT_WTH = 83  # analog rule: fuel threshold [-] (of w)
P_GT_BPS = 84  # analog rule: breakpoint slope [-]
P_WFMAX = 85  # largest fuel flow order [kg/s]
P_WFRATE = 86  # default fuel-flow rate of change [kg/s^2] (orders without their own ramp)

# ---- four-quadrant propeller, tables, Taylor terms (variable-size blocks) ---------------
P_PROP_4Q_N = 87  # number of harmonics + 1 (k = 0..K)
N_HARM = 21
P_AT = 88  # A_T[k], k = 0..20: C_T* = sum A_T cos k b* + B_T sin k b*
P_BT = P_AT + N_HARM
P_AQ = P_BT + N_HARM
P_BQ = P_AQ + N_HARM
P_WAKE_MODE = P_BQ + N_HARM  # WAKE_YY15 or WAKE_TABLE
P_TDED_MODE = P_WAKE_MODE + 1  # TDED_CONST or TDED_TABLE
P_RES_MODE = P_TDED_MODE + 1  # RES_NONE or RES_TABLE (resistance R(u) in the hull's surge)
# A table: [count, x_0..x_{N_TAB-1}, y_..., dy/dx_...] (monotone cubic Hermite, PCHIP slopes)
N_TAB = 48
TAB_SIZE = 1 + 3 * N_TAB
P_TAB_WAKE = P_RES_MODE + 1  # w_P(|u|) [-] against |u| [m/s]
P_TAB_TDED = P_TAB_WAKE + TAB_SIZE  # t_P(|u|) [-]
P_TAB_RES = P_TAB_TDED + TAB_SIZE  # R(|u|) [N]
# Taylor-expansion hull terms: per term [equation (0 X, 1 Y, 2 N), a, b, c, d, coefficient]
# F = 0.5 rho L^k U^2 C u'^a v'^b r'^c delta^d, u' = (u - u_ref)/U, k = 2 (X, Y) or 3 (N)
P_TAY_N = P_TAB_RES + TAB_SIZE  # number of terms
P_TAY_UREF = P_TAY_N + 1  # u_ref [m/s]
N_TERMS = 48
TERM_SIZE = 6
P_TAY = P_TAY_UREF + 1
# ---- harbour hull, reversing shaft, four-quadrant rudder inflow ---------------------------
P_LS = P_TAY + N_TERMS * TERM_SIZE  # 10 low-speed coefficients (schema.LOW_SPEED_NAMES)
N_LS = 10
P_BLEND = P_LS + N_LS  # Fn_min1, Fn_min2, beta_a [rad], beta_b [rad]
P_NAST = P_BLEND + 4  # largest astern propeller rate (magnitude) [1/s]; 0 = none
P_RUD_INFLOW = P_NAST + 1  # rudder-inflow code (components.rudder INFLOW_*)
P_KREV = P_RUD_INFLOW + 1  # kappa_rev [-]
P_CPR = P_KREV + 1  # C_PR [-]
# ---- environment (set by engine.bind from an Environment; zero = calm) ---------------------
P_CUR_V = P_CPR + 1  # current speed [m/s]
P_CUR_DIR = P_CUR_V + 1  # direction the current flows TOWARDS, earth frame [rad]
P_WIND_V = P_CUR_DIR + 1  # true wind speed [m/s]
P_WIND_DIR = P_WIND_V + 1  # direction the wind comes FROM, earth frame [rad]
P_WIND_ON = P_WIND_DIR + 1  # windage code (components.windage)
P_RHO_AIR = P_WIND_ON + 1  # air density [kg/m^3]
P_WGEO = P_RHO_AIR + 1  # Isherwood [L_oa, B, A_L, A_T, A_SS, S, C, M], or Blendermann's 10
# ---- twin screws and twin rudders (shaft 1 starboard at +y, shaft 2 port at -y) ------------
N_WGEO = 10
P_NSHAFT = P_WGEO + N_WGEO  # 1 or 2
P_YP = P_NSHAFT + 1  # lateral offset of the shafts |y_P| [m]
P_NRUD = P_YP + 1  # 1, or 2 (one behind each shaft)
P_YR = P_NRUD + 1  # lateral offset of twin rudders |y_R| [m]
# ---- side thrusters: per thruster [x_S, y_S, angle, T_max, lag, rate, D_S, table, slew] ----
P_NTHR = P_YR + 1
N_THR = 2
THR_SIZE = 9
P_THR = P_NTHR + 1
P_REV_ON = P_THR + N_THR * THR_SIZE  # 1 if the propeller has a reversing side force
P_PITCH = P_REV_ON + 1  # propeller pitch [m]
P_HAND = P_PITCH + 1  # handedness of shaft 1 (+1 right-handed); shaft 2 turns the other way
P_REV = P_HAND + 1  # 19 coefficients (models/propeller_reversing.REVERSING_NAMES)
N_REV = 19
# ---- wind gusts: harmonic superposition U_w(t) = U_w + sum a_k cos(2 pi f_k t + phi_k) ------
P_GUST_N = P_REV + N_REV  # number of components (0: steady wind)
N_GUST = 32
P_GUST = P_GUST_N + 1  # [a_k (m/s), f_k (Hz), phi_k (rad)] x N_GUST
# ---- seed 002 race model: quadratic thrust, race inflow, stall rudder, large-angle hull ----
P_ETA = P_GUST + 3 * N_GUST  # 12: thrust quadratic per quadrant
P_WP_AST = P_ETA + 12  # wake fraction astern [-]
P_KRACE = P_WP_AST + 1  # race contraction factor [-]
P_APFRAC = P_KRACE + 1  # fraction of rudder area in the race [-]
P_RUD_LIFT = P_APFRAC + 1  # rudder-force code (components.rudder LIFT_*)
P_STALL = P_RUD_LIFT + 1  # aspect, C_L_alpha, alpha_stall, C_D0, C_D_90, alpha_blend
P_CPOLY = P_STALL + 6  # 20 circulation terms (2 rows)
P_LA = P_CPOLY + 20  # C_D, beta_1, beta_2, astern_circulation (0/1), C_R, S
# ---- roll (components.roll): the fourth degree of freedom --------------------------------
#   A11 dv/dt + A13 dp/dt + A12 dr/dt = Y - C_UR u r
#   A13 dv/dt + I_XX dp/dt            = K
#   A21 dv/dt            + A22 dr/dt = N - C_NUR u r
P_ROLL_MODEL = P_LA + 6  # roll model code (components.roll; NONE: 3-DOF)
P_IXX = P_ROLL_MODEL + 1  # roll inertia with added inertia I_xx + J_xx [kg m^2]
P_A13 = P_IXX + 1  # sway-roll inertia coupling [kg m]
P_WGM = P_A13 + 1  # restoring moment per radian of heel m g GM [N m]
P_KP = P_WGM + 1  # linear roll damping [N m s]
P_KPP = P_KP + 1  # quadratic roll damping [N m s^2]
P_ZH = P_KPP + 1  # arms below the roll axis [m]: hull lateral force,
P_ZR = P_ZH + 1  # rudder, propeller side force, wind (negative: above), thrusters
P_ZP = P_ZR + 1
P_ZW = P_ZP + 1
P_ZS = P_ZW + 1
P_KUR = P_ZS + 1  # Munk roll term: K = ... + P_KUR u r [kg m]
P_YPHI = P_KUR + 1  # heel-induced hull force Y'_phi [-] (by 0.5 rho L d U^2)
P_NPHI = P_YPHI + 1  # N'_phi [-] (by 0.5 rho L^2 d U^2)
P_SN = P_NPHI + 1  # Son & Nomoto terms (components.roll SN_NAMES order) [-]
N_SN = 37
# Son & Nomoto (1982) propeller wake (tau, c_pv, c_pr) and rudder inflow (gamma, c_Rr, c_Rrrr,
# c_Rrrv), as MSS container.m writes them [-]
P_SNW = P_SN + N_SN
P_SNR = P_SNW + 3
# ---- seed 001/002 elements as variants (components.propeller, components.hull) -----------
P_PROP_INFLOW = P_SNR + 4  # propeller-inflow code (components.propeller INFLOW_*)
P_KOB = P_PROP_INFLOW + 1  # seed 001 eq. 21: c_v, c_r, c_vv, c_vr, c_rr, tau_abs [-]
P_PROP_SIDE = P_KOB + 6  # zero-drift propeller side-force code (components.propeller SIDE_*)
P_SIDE0 = P_PROP_SIDE + 1  # seed 002 Y'_0 (by 0.5 rho L^2 (u_A/2)^2), N'_0 (by 0.5 rho L^3 ..)
N_CF = 19  # longest drift-angle table of the current-form hull
P_CF_N = P_SIDE0 + 2  # number of drift-angle points in use
P_CF = P_CF_N + 1  # beta grid [rad], f_X, f_Y, f_N [-] (N_CF each)
P_CF_ROWS = P_CF + 4 * N_CF  # 2 x 9 current-form coefficients (hull_lowspeed.CURRENT_FORM_NAMES)
P_CF_UB = P_CF_ROWS + 18  # ahead/astern blend half-width u_b [m/s]
# ---- hull normalisation (components.hull speed_reference) ----------------------------------
P_HULL_UREF = P_CF_UB + 1  # design speed U_d [m/s] of a hull set made nondimensional with it
#                          ('design', the K1 code's reading); 0: the instantaneous U (MMG)
# ---- the equations of motion's inverses (engine.bind._invert_masses, after every writer) --
P_IMU = P_HULL_UREF + 1  # 1 / M_u [1/kg]
P_IA11 = P_IMU + 1  # the inverse of [[A11, A12], [A21, A22]] (3-DOF rows) [1/kg]
P_IA12 = P_IA11 + 1  # [1/(kg m)]
P_IA21 = P_IA12 + 1  # [1/(kg m)]
P_IA22 = P_IA21 + 1  # [1/(kg m^2)]

N_P = P_IA22 + 1
TH_X, TH_Y, TH_ANGLE, TH_TMAX, TH_LAG, TH_RATE, TH_D, TH_TABLE, TH_SLEW = range(9)
# TH_SLEW: slew rate of a steerable azimuth thruster [rad/s]; 0 = the angle is fixed at TH_ANGLE
TABLE_NONE = 3.0  # effectiveness 1 at all speeds
TABLE_BOW = 1.0  # thruster.BOW_FORCE / BOW_MOMENT (ESTIMATE, docs/harbour-data.md s.4)
TABLE_STERN = 2.0  # thruster.STERN_FACTOR (ESTIMATE)

# ---- control vector handed to the right-hand side (fixed over one RK4 step) ---------------
C_DDELTA = 0  # rudder ramp rate [rad/s] (rate-limited gear)
C_DENG = 1  # rate of the engine-order state [1/s^2 or kg/s^2]
C_DORD = 2  # rudder order [rad] (lag gear)
C_DENG2 = 3  # ramp rate of the second shaft [1/s^2]
C_THR1 = 4  # order of thruster 1 [N]
C_THR2 = 5  # order of thruster 2 [N]
C_TIME = 6  # time [s] of the stage being evaluated (set by rk4; gusts)
C_DAZ1 = 7  # slew rate of thruster 1's steering angle over the step [rad/s] (ramped exactly)
C_DAZ2 = 8  # slew rate of thruster 2's steering angle [rad/s]
N_CTRL = 9

#: Recorded orders per sample: rudder [rad], engine (rate [1/s] or fuel [kg/s]), second
#: shaft [1/s], thruster 1 and 2 [N].
N_ORD = 5

# Model codes of the component families (hull, propeller, rudder, inflow, lift, gear, shaft,
# windage) are declared with their variants in shipsim.components (one module per family).
# Sub-modes of a variant's fields (never 0: 0 = not bound):
WAKE_YY15 = 1.0
WAKE_TABLE = 2.0
WAKE_SN82 = 3.0  # Son & Nomoto (1982) via MSS container.m: 1 - w = (1 - w_P0) + tau (...)
TDED_CONST = 1.0
TDED_TABLE = 2.0
RES_NONE = 1.0
RES_TABLE = 2.0

# ---- protocol step arrays ---------------------------------------------------------------
# int columns
S_RUDDER_LAW = 0
S_ENGINE_LAW = 1
S_STOP = 2
S_ENGINE2_LAW = 3  # ENG2_SAME: the second shaft takes the main order; or LAW_HOLD/LAW_FIXED
S_THR_LAW = 4  # LAW_HOLD, LAW_FIXED, THR_YAW_KEEP, THR_HEADING_ASSIST or THR_HEADING_KEEP
S_THR_AZ_MASK = 5  # bit j set: thruster j+1 takes the azimuth order S_THR_AZ1 + j (else held)
N_SI = 6
# float columns
S_RUD_P0 = 0  # FIXED: rudder order [rad];  YAW_RATE: order r' = r L_pp / U [-]
S_RUD_P1 = 1  # YAW_RATE: proportional gain [rad per unit r']
S_RUD_P2 = 2  # YAW_RATE: integral gain [rad per unit r' per s]
S_ENG_P0 = 3  # FIXED: propeller-rate order [1/s], or fuel-flow order [kg/s] (plant)
S_STOP_VALUE = 4  # heading change [rad] or speed [m/s] of the stop condition
S_MAX_DURATION = 5  # longest duration of the step [s]; a time stop ends exactly here
S_STOP_SIGN = 6  # +1 or -1: direction of the heading change that stops the step
S_ENG_P1 = 7  # FIXED: rate of change of the engine order state [unit/s]; 0 = vessel default
S_ENG2_P0 = 8  # second shaft: rate order [1/s] (S_ENGINE2_LAW = LAW_FIXED)
S_THR1 = 9  # thruster 1 order [-1..1 of T_max] (THR_FIXED) or the side-force fraction
S_THR2 = 10  # thruster 2 order [-1..1] (THR_FIXED)
S_THR_KP = 11  # THR_YAW_KEEP: order change per rad of heading error [1/rad]
S_THR_KD = 12  # THR_YAW_KEEP: order change per rad/s of yaw rate [s/rad]
S_RUD_P3 = 13  # HEADING_PID: k_d [s];  STATE_FEEDBACK: k_psi [rad/rad];  LOS: k_d
S_RUD_P4 = 14  # STATE_FEEDBACK: k_int [1/s]
S_ENG_KP = 15  # SPEED_PI: proportional gain [(1/s) per (m/s)]
S_ENG_KI = 16  # SPEED_PI: integral gain [(1/s) per m]
S_ENG_FF = 17  # SPEED_PI: feed-forward rate [1/s] (the self-propulsion rate at the order)
S_LOS_N = 18  # LOS: number of waypoints (2..N_WP)
S_LOS_DELTA = 19  # LOS: look-ahead distance [m]
S_LOS_SIGMA = 20  # LOS: integral gain of integral LOS [-] (0: plain LOS)
S_LOS_R = 21  # LOS: acceptance radius for switching to the next leg [m]
N_WP = 8
S_WP = 22  # waypoints x_0, y_0, x_1, y_1, ... [m] (earth frame)
S_THR_AZ1 = S_WP + 2 * N_WP  # azimuth order of thruster 1: thrust direction from the bow [rad]
S_THR_AZ2 = S_THR_AZ1 + 1  # of thruster 2 (steerable azimuth thrusters only)
#: Sampling period [s] of the step's feedback laws (rudder autopilots, the yaw-rate law, yaw
#: keeping by thrusters, speed control): they read the state at t_0, t_0 + T_c, ... and hold
#: their orders in between, as a digital controller does; 0 = the run's step h0. The default
#: (Simulation) is the vessel's default step at the approach speed also when a smaller dt is
#: given, so that a step refinement refines the integration, not the controller.
S_CTRL_PERIOD = S_THR_AZ2 + 1
N_SF = S_CTRL_PERIOD + 1

LAW_HOLD = 0  # keep the order of the previous step
LAW_FIXED = 1  # a fixed order
LAW_YAW_RATE = 2  # PI control of the yaw rate by the rudder (reverse spiral)
ENG2_SAME = 3  # the second shaft follows the main engine order
THR_YAW_KEEP = 4  # thrusters: common side-force order with PD yaw keeping (lateral shift)
LAW_HEADING_PID = 5  # rudder: PID autopilot on the heading error, anti-windup
LAW_STATE_FEEDBACK = 6  # rudder: delta = -(k_v v + k_r r + k_psi e + k_int int e) (LQR)
LAW_LOS = 7  # rudder: (integral) line-of-sight guidance over waypoints + heading PID
LAW_SPEED_PI = 8  # engine: PI on the speed through the water acting on the shaft rate
THR_HEADING_ASSIST = 9  # thrusters: the first thruster helps the heading law (PD on its error)
THR_HEADING_KEEP = 10  # thrusters: the first keeps the initial heading (PD), the second fixed

#: Controller memory kept by the protocol loop: rudder integral, engine integral, LOS leg,
#: LOS integral state.
N_CMEM = 4

STOP_TIME = 0  # after S_MAX_DURATION
STOP_HEADING = 1  # sign * (psi - psi_0) >= value
STOP_ABS_HEADING = 2  # |psi - psi_0| >= value
STOP_SPEED_BELOW = 3  # U <= value
STOP_SPEED_ABOVE = 4  # U >= value
STOP_SURGE_BELOW = 5  # u <= value (a stopping manoeuvre ends when the ship stops)

# ---- run status codes --------------------------------------------------------------------
ST_OK = 0
ST_DIVERGED = 1
ST_BUFFER_FULL = 2
