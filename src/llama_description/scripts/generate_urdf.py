#!/usr/bin/env python3
"""Generate urdf/llama.urdf, the LLAMA quadruped as plain URDF.

xacro is not packaged on Debian 12, so the robot is described here once, in
SI units, and written out as plain URDF. The committed urdf/llama.urdf must be
exactly what this script prints; a unit test checks that they agree.

Usage: generate_urdf.py [OUT] [--set NAME=VALUE ...]   (stdout when OUT is omitted)

--set overrides a numeric parameter below (e.g. --set HIP_X=0.25 --set BATTERY_MASS=0)
to build the model variants of docs/gait_calibration.md; the committed file uses none.

Model (see docs/robot_model.md for the reasons):
  * trunk (base_link): a box, 0.70 x 0.30 x 0.16 m, carrying the battery, the electronics and
    the 12 motor stators (the real LLAMA mounts all motors at the hips); the variant
    BATTERY_MASS > 0 slings part of its mass under it as a second box of the same link;
  * per leg the serial equivalent of the asymmetric 5-bar linkage:
    hip ab/adduction (about x), hip pitch (about y), knee (about y);
  * a spherical foot fixed to the shank end: fl_foot, fr_foot, rl_foot, rr_foot.
"""
import math
import sys

# --- parameters [SI] -------------------------------------------------------
TRUNK = dict(mass=52.0, size=(0.70, 0.30, 0.16))  # mass: whole base_link, battery included
# Variant parameters (0 in the committed model; docs/gait_calibration.md measures them):
BATTERY_MASS = 0.0    # a battery pack slung under the trunk box, part of TRUNK["mass"] [kg]
BATTERY_SIZE = (0.40, 0.20, 0.07)  # [m]; it hangs below the trunk box, centred in x and y
ROTOR_INERTIA = 0.0   # motor rotor inertia reflected through the gearbox, GR^2 J_rotor [kg m^2],
                      # lumped into the link each joint drives, about that joint's axis
HIP_X = 0.30          # hip ab/ad axis, forward of the trunk centre [m]
HIP_Y = 0.10          # hip ab/ad axis, lateral offset from the centre line [m]
ABAD_OFFSET = 0.08    # lateral offset from the ab/ad axis to the hip pitch joint [m]
THIGH_LEN = 0.24      # hip pitch joint to knee [m]
SHANK_LEN = 0.24      # knee to foot centre [m]
FOOT_RADIUS = 0.025   # [m]
HIP_MASS = 1.6        # hip module: ab/ad housing and rotor side of the leg motors [kg]
THIGH_MASS = 0.8
SHANK_MASS = 0.45
FOOT_MASS = 0.15
LINK_RADIUS = 0.02    # visual/inertia radius of the thigh and shank tubes [m]

# Motors of Table I seen at the joint through the gear ratio.
STALL_TORQUE = 26.667      # [N m], motor side
NO_LOAD_RPM = 997.5
GEAR_RATIO = 5.25
JOINT_EFFORT = STALL_TORQUE * GEAR_RATIO                       # [N m]
JOINT_VELOCITY = NO_LOAD_RPM * 2.0 * math.pi / 60.0 / GEAR_RATIO  # [rad/s]

LIMITS = {  # [rad]
    "hip_abad": (-0.6, 0.6),
    "hip_pitch": (-2.0, 2.0),
    "knee": (-2.7, -0.05),
}
LEGS = [  # name, x sign, y sign
    ("fl", +1, +1), ("fr", +1, -1), ("rl", -1, +1), ("rr", -1, -1)
]


def f(v):
    """Format a number reproducibly (no trailing noise, no -0)."""
    s = "%.6g" % v
    return "0" if s in ("-0", "0") else s


def vec(*v):
    return " ".join(f(x) for x in v)


def box_inertia(m, sx, sy, sz):
    return (m * (sy * sy + sz * sz) / 12.0, m * (sx * sx + sz * sz) / 12.0,
            m * (sx * sx + sy * sy) / 12.0)


def cyl_z_inertia(m, r, length):
    ixx = m * (3.0 * r * r + length * length) / 12.0
    return (ixx, ixx, m * r * r / 2.0)


def sphere_inertia(m, r):
    i = 2.0 * m * r * r / 5.0
    return (i, i, i)


def with_rotor(diag, axis):
    """diag with ROTOR_INERTIA added about axis 0 (x, ab/ad) or 1 (y, pitch and knee)."""
    out = list(diag)
    out[axis] += ROTOR_INERTIA
    return tuple(out)


def inertial(m, xyz, diag):
    return ('    <inertial>\n      <origin xyz="%s" rpy="0 0 0"/>\n      <mass value="%s"/>\n'
            '      <inertia ixx="%s" ixy="0" ixz="0" iyy="%s" iyz="0" izz="%s"/>\n'
            '    </inertial>\n') % (vec(*xyz), f(m), f(diag[0]), f(diag[1]), f(diag[2]))


def geometry_block(tag, geom, xyz, material=None):
    mat = '      <material name="%s"/>\n' % material if material else ""
    return ('    <%s>\n      <origin xyz="%s" rpy="0 0 0"/>\n      <geometry>%s</geometry>\n%s'
            '    </%s>\n') % (tag, vec(*xyz), geom, mat if tag == "visual" else "", tag)


def link(name, m, com, diag, geom=None, geom_xyz=(0, 0, 0), material=None, collide=True):
    out = '  <link name="%s">\n' % name
    out += inertial(m, com, diag)
    if geom:
        out += geometry_block("visual", geom, geom_xyz, material)
        if collide:
            out += geometry_block("collision", geom, geom_xyz)
    return out + "  </link>\n"


def joint(name, kind, parent, child, xyz, axis=None, limit=None):
    out = '  <joint name="%s" type="%s">\n    <parent link="%s"/>\n    <child link="%s"/>\n' % (
        name, kind, parent, child)
    out += '    <origin xyz="%s" rpy="0 0 0"/>\n' % vec(*xyz)
    if axis:
        out += '    <axis xyz="%s"/>\n' % vec(*axis)
    if limit:
        out += ('    <limit lower="%s" upper="%s" effort="%s" velocity="%s"/>\n'
                '    <dynamics damping="0" friction="0"/>\n') % (
            f(limit[0]), f(limit[1]), f(JOINT_EFFORT), f(JOINT_VELOCITY))
    return out + "  </joint>\n"


def trunk_link():
    """base_link: the trunk box and the battery box, one rigid body."""
    sx, sy, sz = TRUNK["size"]
    bx, by, bz = BATTERY_SIZE
    m_bat = BATTERY_MASS
    m_box = TRUNK["mass"] - m_bat
    bat_z = -(sz + bz) / 2.0
    com_z = m_bat * bat_z / TRUNK["mass"]
    i_box = box_inertia(m_box, sx, sy, sz)
    i_bat = box_inertia(m_bat, bx, by, bz) if m_bat > 0 else (0.0, 0.0, 0.0)
    # Parallel axes: both boxes are centred on the z axis, so only z offsets enter.
    d_box, d_bat = com_z, bat_z - com_z
    inertia = (i_box[0] + m_box * d_box ** 2 + i_bat[0] + m_bat * d_bat ** 2,
               i_box[1] + m_box * d_box ** 2 + i_bat[1] + m_bat * d_bat ** 2,
               i_box[2] + i_bat[2])
    out = '  <link name="base_link">\n' + inertial(TRUNK["mass"], (0, 0, com_z), inertia)
    trunk_geom = '<box size="%s"/>' % vec(sx, sy, sz)
    out += geometry_block("visual", trunk_geom, (0, 0, 0), "trunk_grey")
    # The trunk box is the first collision element: robot_description reads its size.
    out += geometry_block("collision", trunk_geom, (0, 0, 0))
    if m_bat > 0:
        bat_geom = '<box size="%s"/>' % vec(bx, by, bz)
        out += geometry_block("visual", bat_geom, (0, 0, bat_z), "trunk_grey")
        out += geometry_block("collision", bat_geom, (0, 0, bat_z))
    return out + "  </link>\n"


def generate():
    out = ['<?xml version="1.0"?>\n',
           '<!-- Generated by llama_description/scripts/generate_urdf.py; do not edit. -->\n',
           '<robot name="llama">\n',
           '  <material name="trunk_grey"><color rgba="0.35 0.37 0.40 1"/></material>\n',
           '  <material name="leg_orange"><color rgba="0.95 0.55 0.15 1"/></material>\n',
           '  <material name="foot_black"><color rgba="0.1 0.1 0.1 1"/></material>\n']
    out.append(trunk_link())
    hip_box = (0.10, 0.06, 0.08)
    for name, xs, ys in LEGS:
        hip, thigh, shank, foot = (name + "_hip", name + "_thigh", name + "_shank", name + "_foot")
        out.append(joint(name + "_hip_abad", "revolute", "base_link", hip,
                         (xs * HIP_X, ys * HIP_Y, 0), (1, 0, 0), LIMITS["hip_abad"]))
        out.append(link(hip, HIP_MASS, (0, ys * ABAD_OFFSET / 2, 0), with_rotor(box_inertia(HIP_MASS, *hip_box), 0),
                        '<box size="%s"/>' % vec(*hip_box), (0, ys * ABAD_OFFSET / 2, 0),
                        "leg_orange", collide=False))
        out.append(joint(name + "_hip_pitch", "revolute", hip, thigh,
                         (0, ys * ABAD_OFFSET, 0), (0, 1, 0), LIMITS["hip_pitch"]))
        out.append(link(thigh, THIGH_MASS, (0, 0, -THIGH_LEN / 2),
                        with_rotor(cyl_z_inertia(THIGH_MASS, LINK_RADIUS, THIGH_LEN), 1),
                        '<cylinder radius="%s" length="%s"/>' % (f(LINK_RADIUS), f(THIGH_LEN)),
                        (0, 0, -THIGH_LEN / 2), "leg_orange"))
        out.append(joint(name + "_knee", "revolute", thigh, shank, (0, 0, -THIGH_LEN), (0, 1, 0),
                         LIMITS["knee"]))
        out.append(link(shank, SHANK_MASS, (0, 0, -SHANK_LEN / 2),
                        with_rotor(cyl_z_inertia(SHANK_MASS, LINK_RADIUS * 0.75, SHANK_LEN), 1),
                        '<cylinder radius="%s" length="%s"/>' % (f(LINK_RADIUS * 0.75), f(SHANK_LEN)),
                        (0, 0, -SHANK_LEN / 2), "leg_orange"))
        out.append(joint(name + "_foot_fixed", "fixed", shank, foot, (0, 0, -SHANK_LEN)))
        out.append(link(foot, FOOT_MASS, (0, 0, 0), sphere_inertia(FOOT_MASS, FOOT_RADIUS),
                        '<sphere radius="%s"/>' % f(FOOT_RADIUS), material="foot_black"))
    out.append("</robot>\n")
    return "".join(out)


def apply_overrides(pairs):
    """--set NAME=VALUE: numeric module parameters only; anything else is an error."""
    for pair in pairs:
        name, sep, value = pair.partition("=")
        current = globals().get(name)
        if not sep or not name.isupper() or not isinstance(current, float):
            sys.exit("generate_urdf.py: --set %s: not NAME=VALUE of a numeric parameter" % pair)
        try:
            globals()[name] = float(value)
        except ValueError:
            sys.exit("generate_urdf.py: --set %s: value is not a number" % pair)


def main(argv):
    out_file, overrides = None, []
    args = iter(argv)
    for a in args:
        if a == "--set":
            overrides.append(next(args, ""))
        elif a.startswith("--"):
            sys.exit("generate_urdf.py: unknown option %s" % a)
        else:
            out_file = a
    apply_overrides(overrides)
    text = generate()
    if out_file:
        with open(out_file, "w") as fh:
            fh.write(text)
    else:
        sys.stdout.write(text)


if __name__ == "__main__":
    main(sys.argv[1:])
