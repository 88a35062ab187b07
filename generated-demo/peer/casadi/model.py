"""The PUMA 560 of `kingen/robots/puma560-dyn.toml` in CasADi SX: fk, jacobian, mass_matrix, inverse_dynamics.

The model is read from the same robot file kingen reads (standard DH, each link's centre of mass and inertia about
it in the link's own frame, `[Ixx Iyy Izz Ixy Iyz Ixz]`, the drives as the joint sees them: `G^2 Jm` of inertia on
M's diagonal and `G^2 B qd + |G| Tc` of friction, `Tc = [Tc+, Tc-]` by the sign of `qd`, none at rest), and written
the way a CasADi user would write it: DH products for the pose, `[z x (p - o); z]` columns for the Jacobian,
recursive Newton-Euler (link frames, 3-vectors) for the inverse dynamics, and the mass matrix by columns of the
same recursion with zero rates and zero gravity (the lower triangle, mirrored). Functions are built with
`cse: True` (CasADi's common-subexpression elimination).
"""

import math
import tomllib

import casadi as ca


def _angle(cell):
    """An angle cell of a kingen robot file: a number or a string such as "pi/2" or "-pi/2"."""
    if cell is None:
        return 0.0
    if isinstance(cell, (int, float)):
        return float(cell)
    text = cell.replace(" ", "")
    allowed = set("0123456789.+-*/()epi")
    if not set(text) <= allowed:
        raise ValueError(f"unsupported angle {cell!r}")
    return float(eval(text, {"__builtins__": {}}, {"pi": math.pi}))  # digits, pi and + - * / only


def _exact_trig(angle):
    """cos and sin of a fixed DH twist, exact for multiples of pi/2 (as kingen's symbolic path has them)."""
    c, s = math.cos(angle), math.sin(angle)
    snap = lambda v: 0.0 if abs(v) < 1e-12 else (math.copysign(1.0, v) if abs(abs(v) - 1) < 1e-12 else v)
    return snap(c), snap(s)


def load(path):
    """The arm of a kingen robot file (standard DH, revolute joints, no base/tool/chain: what puma560-dyn has)."""
    with open(path, "rb") as f:
        raw = tomllib.load(f)
    if raw.get("convention", "standard") != "standard":
        raise ValueError("only standard DH is modelled here")
    for key in ("base", "tool", "chain", "body"):
        if key in raw:
            raise ValueError(f"`{key}` is not modelled here")
    gravity = [float(g) for g in raw.get("gravity", [0, 0, -9.81])]
    joints = []
    for j in raw["joint"]:
        if j["type"] != "revolute":
            raise ValueError("only revolute joints are modelled here")
        gear = float(j.get("gear_ratio", 1.0))
        coulomb = [float(c) for c in j.get("coulomb_friction", [0, 0])]
        ixx, iyy, izz, ixy, iyz, ixz = [float(v) for v in j.get("inertia", [0] * 6)]
        joints.append(
            dict(
                a=float(j.get("a", 0)),
                d=float(j.get("d", 0)),
                alpha=_angle(j.get("alpha")),
                offset=_angle(j.get("offset")),
                mass=float(j.get("mass", 0)),
                com=[float(c) for c in j.get("com", [0, 0, 0])],
                inertia=[[ixx, ixy, ixz], [ixy, iyy, iyz], [ixz, iyz, izz]],
                armature=gear * gear * float(j.get("motor_inertia", 0)),
                viscous=gear * gear * float(j.get("viscous_friction", 0)),
                coulomb=[abs(gear) * coulomb[0], abs(gear) * coulomb[1]],
            )
        )
    return dict(name=raw.get("name", "robot"), joints=joints, gravity=gravity)


def _link(joint, q):
    """Standard DH `Rz(q + offset) Tz(d) Tx(a) Rx(alpha)`: rotation R (3x3) and translation p (3) of A_i."""
    theta = q + joint["offset"] if joint["offset"] else q
    ct, st = ca.cos(theta), ca.sin(theta)
    ca_, sa = _exact_trig(joint["alpha"])
    a, d = joint["a"], joint["d"]
    rot = ca.SX(3, 3)
    rot[0, 0], rot[0, 1], rot[0, 2] = ct, -st * ca_, st * sa
    rot[1, 0], rot[1, 1], rot[1, 2] = st, ct * ca_, -ct * sa
    rot[2, 0], rot[2, 1], rot[2, 2] = 0, sa, ca_
    pos = ca.vertcat(a * ct, a * st, d)
    return rot, pos, (a, d * sa, d * ca_)


def _frames(robot, q):
    """World rotation and origin of every link frame, and each link's local R, p and p* (O_{i-1} -> O_i in frame i)."""
    rot, pos = ca.SX.eye(3), ca.SX.zeros(3, 1)
    frames, links = [], []
    for i, joint in enumerate(robot["joints"]):
        r, p, pstar = _link(joint, q[i])
        pos = pos + ca.mtimes(rot, p)
        rot = ca.mtimes(rot, r)
        frames.append((rot, pos))
        links.append((r, p, ca.DM(pstar)))
    return frames, links


def fk(robot, q):
    frames, _ = _frames(robot, q)
    rot, pos = frames[-1]
    t = ca.SX.zeros(4, 4)
    t[0:3, 0:3] = rot
    t[0:3, 3] = pos
    t[3, 3] = 1
    return t


def jacobian(robot, q):
    """Geometric Jacobian in the base frame, rows [v; omega], column i = [z_{i-1} x (p - o_{i-1}); z_{i-1}]."""
    frames, _ = _frames(robot, q)
    p_tool = frames[-1][1]
    cols = []
    for i in range(len(robot["joints"])):
        if i == 0:
            z, o = ca.DM([0, 0, 1]), ca.DM.zeros(3, 1)
        else:
            z, o = frames[i - 1][0][:, 2], frames[i - 1][1]
        cols.append(ca.vertcat(ca.cross(z, p_tool - o), z))
    return ca.horzcat(*cols)


def _rnea(robot, links, qd, qdd, gravity):
    """Recursive Newton-Euler, every quantity of link i in frame i; returns the rigid-body joint torques."""
    n = len(robot["joints"])
    z0 = ca.DM([0, 0, 1])
    w = ca.SX.zeros(3, 1)
    wd = ca.SX.zeros(3, 1)
    vd = -ca.DM(gravity)  # the base accelerates upwards instead of gravity pulling down
    forces, moments = [], []
    for i in range(n):
        r, _, pstar = links[i]
        joint = robot["joints"][i]
        rt = r.T
        wd = ca.mtimes(rt, wd + z0 * qdd[i] + ca.cross(w, z0 * qd[i]))
        w = ca.mtimes(rt, w + z0 * qd[i])
        vd = ca.cross(wd, pstar) + ca.cross(w, ca.cross(w, pstar)) + ca.mtimes(rt, vd)
        com = ca.DM(joint["com"])
        inertia = ca.DM(joint["inertia"])
        vcom = ca.cross(wd, com) + ca.cross(w, ca.cross(w, com)) + vd
        forces.append(joint["mass"] * vcom)
        moments.append(ca.mtimes(inertia, wd) + ca.cross(w, ca.mtimes(inertia, w)))
    tau = [None] * n
    f = ca.SX.zeros(3, 1)
    nn = ca.SX.zeros(3, 1)
    for i in reversed(range(n)):
        r, _, pstar = links[i]
        com = ca.DM(robot["joints"][i]["com"])
        if i == n - 1:
            fo, no = f, nn
        else:
            r_next = links[i + 1][0]
            fo, no = ca.mtimes(r_next, f), ca.mtimes(r_next, nn)
        nn = no + ca.cross(pstar, fo) + ca.cross(pstar + com, forces[i]) + moments[i]
        f = fo + forces[i]
        tau[i] = ca.dot(nn, ca.mtimes(r.T, z0))
    return tau


def inverse_dynamics(robot, q, qd, qdd):
    """tau = RNEA(q, qd, qdd) + G^2 Jm qdd + G^2 B qd + |G| Tc(sign qd)."""
    _, links = _frames(robot, q)
    tau = _rnea(robot, links, qd, qdd, robot["gravity"])
    out = []
    for i, joint in enumerate(robot["joints"]):
        coulomb = joint["coulomb"][0] * (qd[i] > 0) + joint["coulomb"][1] * (qd[i] < 0)
        out.append(tau[i] + joint["armature"] * qdd[i] + joint["viscous"] * qd[i] + coulomb)
    return ca.vertcat(*out)


def mass_matrix(robot, q):
    """M(q): column j is the RNEA with qd = 0, no gravity and qdd = e_j, plus G^2 Jm on the diagonal."""
    n = len(robot["joints"])
    _, links = _frames(robot, q)
    zero = [0] * n
    m = ca.SX.zeros(n, n)
    for j in range(n):
        col = _rnea(robot, links, zero, [1 if k == j else 0 for k in range(n)], [0, 0, 0])
        for i in range(j, n):
            value = col[i] + (robot["joints"][j]["armature"] if i == j else 0)
            m[i, j] = value
            m[j, i] = value
    return m


def functions(robot):
    """The four CasADi Functions: fk(q) 4x4, jacobian(q) 6xn, mass_matrix(q) nxn, inverse_dynamics(q, qd, qdd) n."""
    n = len(robot["joints"])
    q, qd, qdd = ca.SX.sym("q", n), ca.SX.sym("qd", n), ca.SX.sym("qdd", n)
    opts = {"cse": True}
    return [
        ca.Function("fk", [q], [ca.densify(fk(robot, q))], opts),
        ca.Function("jacobian", [q], [ca.densify(jacobian(robot, q))], opts),
        ca.Function("mass_matrix", [q], [ca.densify(mass_matrix(robot, q))], opts),
        ca.Function("inverse_dynamics", [q, qd, qdd], [ca.densify(inverse_dynamics(robot, q, qd, qdd))], opts),
    ]
