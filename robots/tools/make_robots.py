#!/usr/bin/env python3
"""Writes the shipped robot models: robots/{adult_humanoid,small_humanoid,arm7}/NAME.urdf and
their robot.json files.

Python 3, standard library only. Run from anywhere:

    python3 robots/tools/make_robots.py          # rewrite the files
    python3 robots/tools/make_robots.py --check  # exit 1 if a committed file differs

Each link is one simple solid (box, cylinder or sphere) of the link's mass: its inertia is that
solid's, about its centre, and the same solid is drawn as the visual and used as the collision
shape. The right side of a humanoid is built as the mirror image of the left (y -> -y; a joint
axis mirrors as a pseudovector, so the same angle gives the mirrored motion). The half-sitting
posture's base height is computed here by forward kinematics so that both soles lie on z = 0.
"""

import json
import math
import os
import sys

HERE = os.path.dirname(os.path.abspath(__file__))
ROBOTS = os.path.dirname(HERE)


def deg(d):
    return math.radians(d)


# --- small linear algebra (3x3 rotations as row tuples) -------------------------------------


def mat_mul(a, b):
    return tuple(tuple(sum(a[i][k] * b[k][j] for k in range(3)) for j in range(3)) for i in range(3))


def mat_vec(a, v):
    return tuple(sum(a[i][k] * v[k] for k in range(3)) for i in range(3))


def add(a, b):
    return tuple(x + y for x, y in zip(a, b))


IDENTITY = ((1.0, 0.0, 0.0), (0.0, 1.0, 0.0), (0.0, 0.0, 1.0))


def axis_rotation(axis, angle):
    """Rodrigues' formula, axis normalised."""
    n = math.sqrt(sum(c * c for c in axis))
    x, y, z = (c / n for c in axis)
    c, s = math.cos(angle), math.sin(angle)
    t = 1.0 - c
    return (
        (t * x * x + c, t * x * y - s * z, t * x * z + s * y),
        (t * x * y + s * z, t * y * y + c, t * y * z - s * x),
        (t * x * z - s * y, t * y * z + s * x, t * z * z + c),
    )


# --- model description -----------------------------------------------------------------------


class Solid:
    """A box (size x, y, z), a cylinder (radius, length, along 'x', 'y' or 'z') or a sphere."""

    def __init__(self, kind, dims, along="z"):
        self.kind = kind
        self.dims = dims
        self.along = along

    def inertia(self, m):
        if self.kind == "box":
            a, b, c = self.dims
            return (m * (b * b + c * c) / 12, m * (a * a + c * c) / 12, m * (a * a + b * b) / 12)
        if self.kind == "cylinder":
            r, h = self.dims
            axial = m * r * r / 2
            radial = m * (3 * r * r + h * h) / 12
            return tuple(axial if a == self.along else radial for a in "xyz")
        r = self.dims[0]
        i = 2 * m * r * r / 5
        return (i, i, i)

    def geometry_xml(self):
        if self.kind == "box":
            return '<box size="%s"/>' % vec(self.dims)
        if self.kind == "cylinder":
            return '<cylinder radius="%s" length="%s"/>' % (num(self.dims[0]), num(self.dims[1]))
        return '<sphere radius="%s"/>' % num(self.dims[0])

    def rpy(self):
        """URDF cylinders lie along z: turn them onto their axis."""
        if self.kind == "cylinder" and self.along == "x":
            return (0.0, math.pi / 2, 0.0)
        if self.kind == "cylinder" and self.along == "y":
            return (math.pi / 2, 0.0, 0.0)
        return (0.0, 0.0, 0.0)


class Link:
    def __init__(self, name, mass=0.0, solid=None, at=(0.0, 0.0, 0.0), colour="grey"):
        self.name = name
        self.mass = mass
        self.solid = solid
        self.at = at  # centre of the solid, which is the centre of mass
        self.colour = colour


class Joint:
    def __init__(self, name, parent, child, xyz, axis=None, limits=None, velocity=0.0, effort=0.0):
        self.name = name
        self.parent = parent
        self.child = child
        self.xyz = xyz
        self.axis = axis  # None: fixed
        self.limits = limits  # (lower, upper) in rad
        self.velocity = velocity
        self.effort = effort


class Model:
    def __init__(self, name, root):
        self.name = name
        self.root = root
        self.links = []
        self.joints = []

    def link(self, *args, **kwargs):
        self.links.append(Link(*args, **kwargs))

    def joint(self, *args, **kwargs):
        self.joints.append(Joint(*args, **kwargs))

    def fixed(self, name, parent, child, xyz):
        self.links.append(Link(child))
        self.joints.append(Joint(name, parent, child, xyz))

    def side(self, build):
        """Calls build(add_link, add_joint, prefix) for the left side, then for the
        right: the right gets y -> -y for every placement and centre of mass, and each axis
        mirrored as a pseudovector (-x, y, -z). An axis along x or z then points backwards; it
        is written forwards with negated, swapped limits, which is the same joint."""
        build(self.link, self.joint, "l_")

        def mirrored_link(name, mass=0.0, solid=None, at=(0.0, 0.0, 0.0), colour="grey"):
            self.link(name, mass, solid, (at[0], -at[1], at[2]), colour)

        def mirrored_joint(name, parent, child, xyz, axis=None, limits=None, velocity=0.0, effort=0.0):
            xyz = (xyz[0], -xyz[1], xyz[2])
            if axis is not None:
                axis, limits = mirror_axis(axis, limits)
            self.joint(name, parent, child, xyz, axis, limits, velocity, effort)

        build(mirrored_link, mirrored_joint, "r_")

    def children(self, link):
        return sorted((j for j in self.joints if j.parent == link), key=lambda j: j.name.encode())

    def q_order(self):
        """Movable joints in the loader's order: depth-first from the root, children by joint
        name in byte order."""
        out = []

        def visit(link):
            for j in self.children(link):
                if j.axis is not None:
                    out.append(j)
                visit(j.child)

        visit(self.root)
        return out

    def total_mass(self):
        return sum(l.mass for l in self.links)

    def poses(self, q):
        """World pose (R, p) of every link for joint angles q (name -> angle), base at identity."""
        poses = {self.root: (IDENTITY, (0.0, 0.0, 0.0))}

        def visit(link):
            r, p = poses[link]
            for j in self.children(link):
                jr, jp = r, add(p, mat_vec(r, j.xyz))
                if j.axis is not None:
                    jr = mat_mul(r, axis_rotation(j.axis, q.get(j.name, 0.0)))
                poses[j.child] = (jr, jp)
                visit(j.child)

        visit(self.root)
        return poses

    def com(self, q):
        poses = self.poses(q)
        total = (0.0, 0.0, 0.0)
        for l in self.links:
            r, p = poses[l.name]
            c = add(p, mat_vec(r, l.at))
            total = add(total, tuple(l.mass * x for x in c))
        return tuple(x / self.total_mass() for x in total)


def mirror_axis(axis, limits):
    m = (-axis[0], axis[1], -axis[2])
    for i in range(3):
        unit = tuple(1.0 if k == i else 0.0 for k in range(3))
        if m == tuple(-u for u in unit):
            return unit, (-limits[1], -limits[0])
    return m, limits


def mirrored_value(model, name, value):
    """The right joint's angle that mirrors the left joint's `value`."""
    left = next(j for j in model.joints if j.name == "l_" + name[2:])
    right = next(j for j in model.joints if j.name == name)
    mirror = (-left.axis[0], left.axis[1], -left.axis[2])
    return value if right.axis == mirror else -value


# --- URDF text ---------------------------------------------------------------------------------


def num(v):
    if v == 0:
        return "0"
    text = "%.9g" % v
    return text


def vec(v):
    return " ".join(num(x) for x in v)


COLOURS = {
    "dark": "0.25 0.27 0.30 1",
    "grey": "0.62 0.64 0.67 1",
    "light": "0.86 0.87 0.89 1",
    "blue": "0.20 0.42 0.75 1",
    "orange": "0.93 0.55 0.18 1",
}


def urdf(model, comment):
    out = ['<?xml version="1.0"?>', "<!-- %s -->" % comment, '<robot name="%s">' % model.name]
    used = sorted({l.colour for l in model.links if l.solid})
    for c in used:
        out.append('  <material name="%s"><color rgba="%s"/></material>' % (c, COLOURS[c]))
    for l in model.links:
        if l.solid is None:
            out.append('  <link name="%s"/>' % l.name)
            continue
        ixx, iyy, izz = l.solid.inertia(l.mass)
        origin = '<origin xyz="%s" rpy="%s"/>' % (vec(l.at), vec(l.solid.rpy()))
        out += [
            '  <link name="%s">' % l.name,
            "    <inertial>",
            '      <origin xyz="%s" rpy="0 0 0"/>' % vec(l.at),
            '      <mass value="%s"/>' % num(l.mass),
            '      <inertia ixx="%s" ixy="0" ixz="0" iyy="%s" iyz="0" izz="%s"/>'
            % (num(ixx), num(iyy), num(izz)),
            "    </inertial>",
            "    <visual>",
            "      " + origin,
            "      <geometry>%s</geometry>" % l.solid.geometry_xml(),
            '      <material name="%s"/>' % l.colour,
            "    </visual>",
            "    <collision>",
            "      " + origin,
            "      <geometry>%s</geometry>" % l.solid.geometry_xml(),
            "    </collision>",
            "  </link>",
        ]
    for j in model.joints:
        kind = "fixed" if j.axis is None else "revolute"
        out.append('  <joint name="%s" type="%s">' % (j.name, kind))
        out.append('    <parent link="%s"/>' % j.parent)
        out.append('    <child link="%s"/>' % j.child)
        out.append('    <origin xyz="%s" rpy="0 0 0"/>' % vec(j.xyz))
        if j.axis is not None:
            out.append('    <axis xyz="%s"/>' % vec(j.axis))
            out.append(
                '    <limit lower="%s" upper="%s" velocity="%s" effort="%s"/>'
                % (num(j.limits[0]), num(j.limits[1]), num(j.velocity), num(j.effort))
            )
        out.append("  </joint>")
    out.append("</robot>")
    return "\n".join(out) + "\n"


# --- the adult humanoid (HRP-2 class) --------------------------------------------------------

X, Y, Z = (1.0, 0.0, 0.0), (0.0, 1.0, 0.0), (0.0, 0.0, 1.0)
ADULT_FOOT = (0.24, 0.13)  # sole rectangle, x by y
SMALL_FOOT = (0.16, 0.09)


def adult_humanoid():
    m = Model("adult_humanoid", "waist")
    m.link("waist", 9.0, Solid("box", (0.20, 0.27, 0.20)), (0.0, 0.0, -0.02), "dark")
    m.joint("chest_yaw", "waist", "torso", (0.0, 0.0, 0.10), Z, (deg(-45), deg(45)), 3.0, 150.0)
    m.link("torso", 2.5, Solid("cylinder", (0.09, 0.08)), (0.0, 0.0, 0.02), "grey")
    m.joint("chest_pitch", "torso", "chest", (0.0, 0.0, 0.05), Y, (deg(-5), deg(60)), 3.0, 250.0)
    m.link("chest", 15.4, Solid("box", (0.26, 0.38, 0.32)), (-0.03, 0.0, 0.17), "light")
    m.joint("head_yaw", "chest", "neck", (0.0, 0.0, 0.33), Z, (deg(-45), deg(45)), 4.0, 15.0)
    m.link("neck", 0.4, Solid("cylinder", (0.04, 0.05)), (0.0, 0.0, 0.025), "dark")
    m.joint("head_pitch", "neck", "head", (0.0, 0.0, 0.05), Y, (deg(-30), deg(45)), 4.0, 15.0)
    m.link("head", 1.5, Solid("box", (0.18, 0.16, 0.17)), (0.01, 0.0, 0.075), "light")
    m.fixed("gaze_joint", "head", "gaze", (0.10, 0.0, 0.08))

    def arm(link, joint, p):
        joint(p + "shoulder_pitch", "chest", p + "shoulder", (0.0, 0.265, 0.26), Y,
              (deg(-180), deg(60)), 4.0, 120.0)
        link(p + "shoulder", 0.8, Solid("cylinder", (0.055, 0.09), "y"), (0.0, 0.0, 0.0), "dark")
        joint(p + "shoulder_roll", p + "shoulder", p + "shoulder_roll_link", (0.0, 0.0, 0.0), X,
              (deg(-10), deg(95)), 4.0, 120.0)
        link(p + "shoulder_roll_link", 0.6, Solid("box", (0.09, 0.09, 0.10)), (0.0, 0.0, -0.05), "grey")
        joint(p + "shoulder_yaw", p + "shoulder_roll_link", p + "upper_arm", (0.0, 0.0, -0.10), Z,
              (deg(-100), deg(100)), 5.0, 60.0)
        link(p + "upper_arm", 1.4, Solid("cylinder", (0.045, 0.15)), (0.0, 0.0, -0.075), "light")
        joint(p + "elbow", p + "upper_arm", p + "forearm", (0.0, 0.0, -0.15), Y,
              (deg(-135), deg(2)), 5.0, 80.0)
        link(p + "forearm", 1.0, Solid("cylinder", (0.04, 0.13)), (0.0, 0.0, -0.065), "grey")
        joint(p + "wrist_yaw", p + "forearm", p + "wrist_yaw_link", (0.0, 0.0, -0.13), Z,
              (deg(-100), deg(100)), 6.0, 30.0)
        link(p + "wrist_yaw_link", 0.4, Solid("cylinder", (0.035, 0.12)), (0.0, 0.0, -0.06), "light")
        joint(p + "wrist_pitch", p + "wrist_yaw_link", p + "wrist", (0.0, 0.0, -0.12), Y,
              (deg(-90), deg(90)), 6.0, 30.0)
        link(p + "wrist", 0.5, Solid("box", (0.05, 0.08, 0.10)), (0.0, 0.0, -0.06), "dark")
        joint(p + "gripper", p + "wrist", p + "gripper_jaw", (0.035, 0.0, -0.06), Y,
              (deg(-60), deg(0)), 3.0, 10.0)
        link(p + "gripper_jaw", 0.1, Solid("box", (0.015, 0.05, 0.08)), (0.0, 0.0, -0.04), "orange")

    def leg(link, joint, p):
        joint(p + "hip_yaw", "waist", p + "hip_yaw_link", (0.0, 0.09, -0.07), Z,
              (deg(-30), deg(45)), 4.0, 120.0)
        link(p + "hip_yaw_link", 1.2, Solid("cylinder", (0.05, 0.07)), (0.0, 0.0, -0.035), "grey")
        joint(p + "hip_roll", p + "hip_yaw_link", p + "hip_roll_link", (0.0, 0.0, -0.07), X,
              (deg(-20), deg(35)), 4.0, 250.0)
        link(p + "hip_roll_link", 1.0, Solid("box", (0.10, 0.09, 0.09)), (0.0, 0.0, 0.0), "dark")
        joint(p + "hip_pitch", p + "hip_roll_link", p + "thigh", (0.0, 0.0, 0.0), Y,
              (deg(-125), deg(42)), 5.0, 300.0)
        link(p + "thigh", 3.6, Solid("box", (0.12, 0.12, 0.24)), (0.0, 0.0, -0.15), "light")
        joint(p + "knee", p + "thigh", p + "shank", (0.0, 0.0, -0.30), Y,
              (deg(-2), deg(150)), 6.0, 350.0)
        link(p + "shank", 2.2, Solid("box", (0.10, 0.10, 0.24)), (0.0, 0.0, -0.15), "grey")
        joint(p + "ankle_pitch", p + "shank", p + "ankle", (0.0, 0.0, -0.30), Y,
              (deg(-75), deg(42)), 5.0, 250.0)
        link(p + "ankle", 0.6, Solid("cylinder", (0.04, 0.10), "x"), (0.0, 0.0, 0.0), "dark")
        joint(p + "ankle_roll", p + "ankle", p + "foot", (0.0, 0.0, 0.0), X,
              (deg(-35), deg(20)), 4.0, 150.0)
        link(p + "foot", 1.2, Solid("box", (ADULT_FOOT[0], ADULT_FOOT[1], 0.05)), (0.015, 0.0, -0.08), "blue")
        link(p + "sole")
        joint(p + "sole_joint", p + "foot", p + "sole", (0.015, 0.0, -0.105))

    m.side(arm)
    m.side(leg)
    half_sitting = {
        "l_shoulder_pitch": deg(-15), "l_shoulder_roll": deg(10), "l_elbow": deg(-30),
        "l_gripper": deg(-10),
        "l_hip_pitch": deg(-26), "l_knee": deg(50), "l_ankle_pitch": deg(-24),
    }
    return m, half_sitting


# --- the small humanoid (Nao class) ----------------------------------------------------------


def small_humanoid():
    m = Model("small_humanoid", "waist")
    m.link("waist", 1.13, Solid("box", (0.10, 0.14, 0.18)), (-0.005, 0.0, 0.03), "light")
    m.fixed("chest_joint", "waist", "chest", (0.0, 0.0, 0.07))
    m.joint("head_yaw", "waist", "neck", (0.0, 0.0, 0.1265), Z, (deg(-119.5), deg(119.5)), 8.0, 1.5)
    m.link("neck", 0.08, Solid("cylinder", (0.015, 0.02)), (0.0, 0.0, 0.01), "dark")
    m.joint("head_pitch", "neck", "head", (0.0, 0.0, 0.0), Y, (deg(-38.5), deg(29.5)), 7.0, 1.5)
    m.link("head", 0.6, Solid("box", (0.11, 0.12, 0.11)), (0.0, 0.0, 0.06), "light")
    m.fixed("gaze_joint", "head", "gaze", (0.055, 0.0, 0.065))

    def arm(link, joint, p):
        joint(p + "shoulder_pitch", "waist", p + "shoulder", (0.0, 0.098, 0.10), Y,
              (deg(-119.5), deg(119.5)), 8.0, 1.3)
        link(p + "shoulder", 0.07, Solid("cylinder", (0.02, 0.03), "y"), (0.0, 0.0, 0.0), "dark")
        joint(p + "shoulder_roll", p + "shoulder", p + "upper_arm", (0.0, 0.0, 0.0), Z,
              (deg(-18), deg(76)), 7.0, 1.3)
        link(p + "upper_arm", 0.16, Solid("box", (0.09, 0.04, 0.04)), (0.05, 0.008, 0.0), "light")
        joint(p + "elbow_yaw", p + "upper_arm", p + "elbow", (0.105, 0.015, 0.0), X,
              (deg(-119.5), deg(119.5)), 8.0, 1.0)
        link(p + "elbow", 0.065, Solid("cylinder", (0.018, 0.02), "x"), (0.0, 0.0, 0.0), "dark")
        joint(p + "elbow_roll", p + "elbow", p + "forearm", (0.0, 0.0, 0.0), Z,
              (deg(-88.5), deg(-2)), 7.0, 1.0)
        link(p + "forearm", 0.08, Solid("box", (0.05, 0.035, 0.035)), (0.028, 0.0, 0.0), "light")
        joint(p + "wrist_yaw", p + "forearm", p + "wrist", (0.05595, 0.0, 0.0), X,
              (deg(-104.5), deg(104.5)), 8.0, 0.4)
        link(p + "wrist", 0.15, Solid("box", (0.06, 0.035, 0.05)), (0.03, 0.0, 0.005), "grey")
        joint(p + "hand", p + "wrist", p + "fingers", (0.0575, 0.0, 0.0), Y, (0.0, 1.0), 8.0, 0.3)
        link(p + "fingers", 0.035, Solid("box", (0.03, 0.03, 0.02)), (0.015, 0.0, 0.0), "orange")

    r = 1.0 / math.sqrt(2.0)

    def leg(link, joint, p):
        joint(p + "hip_yaw_pitch", "waist", p + "pelvis", (0.0, 0.05, -0.085), (0.0, r, -r),
              (deg(-65.62), deg(42.44)), 4.2, 3.0)
        link(p + "pelvis", 0.07, Solid("cylinder", (0.02, 0.03)), (0.0, 0.0, 0.0), "dark")
        joint(p + "hip_roll", p + "pelvis", p + "hip", (0.0, 0.0, 0.0), X,
              (deg(-21.74), deg(45.29)), 4.2, 3.0)
        link(p + "hip", 0.14, Solid("box", (0.05, 0.04, 0.04)), (0.0, 0.0, 0.0), "grey")
        joint(p + "hip_pitch", p + "hip", p + "thigh", (0.0, 0.0, 0.0), Y,
              (deg(-88.0), deg(27.73)), 6.4, 3.0)
        link(p + "thigh", 0.39, Solid("box", (0.06, 0.06, 0.08)), (0.0, 0.0, -0.05), "light")
        joint(p + "knee", p + "thigh", p + "tibia", (0.0, 0.0, -0.10), Y,
              (deg(-5.29), deg(121.04)), 6.4, 3.0)
        link(p + "tibia", 0.29, Solid("box", (0.05, 0.05, 0.08)), (0.0, 0.0, -0.05), "light")
        joint(p + "ankle_pitch", p + "tibia", p + "ankle", (0.0, 0.0, -0.1029), Y,
              (deg(-68.15), deg(52.86)), 6.4, 3.0)
        link(p + "ankle", 0.135, Solid("box", (0.04, 0.04, 0.03)), (0.0, 0.0, 0.0), "dark")
        joint(p + "ankle_roll", p + "ankle", p + "foot", (0.0, 0.0, 0.0), X,
              (deg(-22.79), deg(44.06)), 4.2, 3.0)
        link(p + "foot", 0.16, Solid("box", (SMALL_FOOT[0], SMALL_FOOT[1], 0.02)), (0.02, 0.0, -0.03519), "blue")
        link(p + "sole")
        joint(p + "sole_joint", p + "foot", p + "sole", (0.02, 0.0, -0.04519))

    m.side(arm)
    m.side(leg)
    half_sitting = {
        "l_shoulder_pitch": 1.40, "l_shoulder_roll": 0.25, "l_elbow_yaw": -1.20,
        "l_elbow_roll": -0.50, "l_hand": 0.30,
        "l_hip_pitch": deg(-26), "l_knee": deg(50), "l_ankle_pitch": deg(-24),
    }
    return m, half_sitting


# --- the arm (KUKA LWR class) ----------------------------------------------------------------


def arm7():
    m = Model("arm7", "link_0")
    m.link("link_0", 2.5, Solid("cylinder", (0.08, 0.11)), (0.0, 0.0, 0.055), "dark")
    spec = [
        # joint, offset z, axis, range (deg), velocity (deg/s), effort, link mass, solid, centre
        ("joint_1", 0.11, Z, 170, 110, 176, 2.7, Solid("cylinder", (0.07, 0.18)), 0.10),
        ("joint_2", 0.2005, Y, 120, 110, 176, 2.7, Solid("cylinder", (0.07, 0.18)), 0.10),
        ("joint_3", 0.20, Z, 170, 128, 100, 2.3, Solid("cylinder", (0.065, 0.18)), 0.10),
        ("joint_4", 0.20, Y, 120, 128, 100, 2.3, Solid("cylinder", (0.065, 0.17)), 0.095),
        ("joint_5", 0.19, Z, 170, 204, 100, 1.6, Solid("cylinder", (0.06, 0.18)), 0.10),
        ("joint_6", 0.20, Y, 120, 184, 38, 1.5, Solid("cylinder", (0.06, 0.12), "y"), 0.01),
        ("joint_7", 0.058, Z, 170, 184, 38, 0.4, Solid("cylinder", (0.04, 0.02)), 0.01),
    ]
    colours = ["light", "blue", "light", "blue", "light", "blue", "dark"]
    for i, (name, dz, axis, rng, vel, eff, mass, solid, cz) in enumerate(spec):
        parent, child = "link_%d" % i, "link_%d" % (i + 1)
        m.joint(name, parent, child, (0.0, 0.0, dz), axis, (deg(-rng), deg(rng)), deg(vel), float(eff))
        m.link(child, mass, solid, (0.0, 0.0, cz), colours[i])
    m.fixed("flange_joint", "link_7", "flange", (0.0, 0.0, 0.02))
    posture = {"joint_2": 0.5, "joint_4": 1.4, "joint_6": 1.24}
    return m, posture


# --- robot.json --------------------------------------------------------------------------------


def controller_velocity_limits(model, fraction):
    """The bounds the controller enforces: a fraction of each URDF limit, rounded down."""
    return {j.name: math.floor(j.velocity * fraction * 100.0) / 100.0 for j in model.q_order()}


def posture_vector(model, q, floating, sole=None):
    """The full q (base first for a floating base), right side mirrored from the left."""
    full = dict(q)
    for j in model.q_order():
        if j.name.startswith("r_") and "l_" + j.name[2:] in q:
            full[j.name] = mirrored_value(model, j.name, q["l_" + j.name[2:]])
    joints = [full.get(j.name, 0.0) for j in model.q_order()]
    for j, v in zip(model.q_order(), joints):
        assert j.limits[0] <= v <= j.limits[1], (j.name, v, j.limits)
    if not floating:
        return joints, full
    poses = model.poses(full)
    zl = poses["l_" + sole][1][2]
    zr = poses["r_" + sole][1][2]
    assert abs(zl - zr) < 1e-15, (zl, zr)
    return [0.0, 0.0, -zl, 0.0, 0.0, 0.0] + joints, full


def robot_json(name, doc, model, floating, period, op_points, posture, velocity_limits):
    """robot.json, laid out for reading: one fact per line, arrays of numbers inline."""
    def inline(value):
        return json.dumps(value)

    lines = ["{"]
    lines.append('  "name": %s,' % inline(name))
    lines.append('  "doc": %s,' % inline(doc))
    lines.append('  "model": %s,' % inline(model.name + ".urdf"))
    lines.append('  "floating_base": %s,' % inline(floating))
    lines.append('  "period": %s,' % inline(period))
    lines.append('  "op_points": {')
    items = list(op_points.items())
    for i, (k, v) in enumerate(items):
        lines.append("    %s: %s%s" % (inline(k), inline(v), "," if i + 1 < len(items) else ""))
    lines.append("  },")
    lines.append('  "posture": [%s],' % ", ".join(repr(float(x)) for x in posture))
    lines.append('  "velocity_limits": {')
    items = list(velocity_limits.items())
    for i, (k, v) in enumerate(items):
        lines.append("    %s: %s%s" % (inline(k), repr(v), "," if i + 1 < len(items) else ""))
    lines.append("  },")
    # The robot as the Stack of Tasks has it: the device holds the state, the dynamic model
    # reads it; the device saturates to the URDF's limits.
    lines.append('  "plugins": ["dynamics", "device"],')
    lines.append('  "entities": [')
    lines.append('    {"name": "device", "type": "Device",')
    lines.append('     "params": {"state": "${robot.posture}", "floating_base": "${robot.floating_base}"}},')
    lines.append('    {"name": "dynamic", "type": "Dynamic",')
    lines.append('     "params": {"urdf": "${robot.model}", "floating_base": "${robot.floating_base}",')
    lines.append('                "op_points": "${robot.op_points}"}}')
    lines.append("  ],")
    lines.append('  "plugs": [')
    plugs = [("device.state", "dynamic.position"), ("device.velocity", "dynamic.velocity")]
    plugs += [("dynamic." + s, "device." + s) for s in ("lowerJl", "upperJl", "upperVl")]
    for i, (a, b) in enumerate(plugs):
        lines.append('    {"from": %s, "to": %s}%s' % (inline(a), inline(b), "," if i + 1 < len(plugs) else ""))
    lines.append("  ],")
    lines.append('  "set": {"dynamic.acceleration": [%s]}' % ", ".join(["0.0"] * len(posture)))
    lines.append("}")
    text = "\n".join(lines) + "\n"
    json.loads(text)  # well formed
    return text


HUMANOID_OP_POINTS = {
    "left-wrist": "l_wrist",
    "right-wrist": "r_wrist",
    "left-ankle": "l_sole",
    "right-ankle": "r_sole",
    "gaze": "gaze",
    "waist": "waist",
    "chest": "chest",
}


def files():
    out = {}
    generated = "Generated by robots/tools/make_robots.py; edit the script, not this file."

    m, q = adult_humanoid()
    posture, _ = posture_vector(m, q, True, "sole")
    out["adult_humanoid/adult_humanoid.urdf"] = urdf(m, "An adult-size humanoid of the HRP-2 class. " + generated)
    out["adult_humanoid/robot.json"] = robot_json(
        "adult_humanoid",
        "An adult-size humanoid of the HRP-2 class: 1.54 m, 58 kg, 30 revolute joints, floating "
        "base. The posture is half-sitting, both soles on the ground z = 0. See README.md.",
        m, True, 0.005, HUMANOID_OP_POINTS, posture, controller_velocity_limits(m, 0.9))

    m, q = small_humanoid()
    posture, _ = posture_vector(m, q, True, "sole")
    out["small_humanoid/small_humanoid.urdf"] = urdf(m, "A small humanoid of the Nao class. " + generated)
    out["small_humanoid/robot.json"] = robot_json(
        "small_humanoid",
        "A small humanoid of the Nao class: 0.57 m, 5.3 kg, 26 revolute joints (the shared hip "
        "yaw-pitch motor is two independent joints), floating base. The posture is "
        "half-sitting, both soles on the ground z = 0. See README.md.",
        m, True, 0.01, HUMANOID_OP_POINTS, posture, controller_velocity_limits(m, 0.9))

    m, q = arm7()
    posture, _ = posture_vector(m, q, False)
    out["arm7/arm7.urdf"] = urdf(m, "A 7-DoF torque-controlled arm of the KUKA LWR class. " + generated)
    out["arm7/robot.json"] = robot_json(
        "arm7",
        "A 7-DoF torque-controlled arm of the KUKA LWR class: reach 0.87 m from the shoulder, "
        "16 kg, fixed base. The posture is a bent, non-singular configuration with the flange "
        "pointing down. See README.md.",
        m, False, 0.001,
        {"end-effector": "flange", "wrist": "link_6", "elbow": "link_4"},
        posture, controller_velocity_limits(m, 0.9))
    return out


def report():
    """Facts for the READMEs: q order, masses, base height and CoM at the posture."""
    for make, sole in ((adult_humanoid, "sole"), (small_humanoid, "sole"), (arm7, None)):
        m, q = make()
        posture, full = posture_vector(m, q, sole is not None, sole)
        print("%s: %d joints, mass %.4f kg" % (m.name, len(m.q_order()), m.total_mass()))
        print("  q order: " + ", ".join(j.name for j in m.q_order()))
        if sole:
            com = m.com(full)
            print("  half-sitting base z %.6f, CoM (base frame) %.4f %.4f %.4f, height %.4f"
                  % (posture[2], com[0], com[1], com[2], com[2] + posture[2]))
            # Both soles level and side by side: the support polygon is a rectangle.
            poses = m.poses(full)
            foot = ADULT_FOOT if m.name == "adult_humanoid" else SMALL_FOOT
            x = poses["l_sole"][1][0]
            y = poses["l_sole"][1][1]
            margin = min(com[0] - (x - foot[0] / 2), x + foot[0] / 2 - com[0],
                         y + foot[1] / 2 - abs(com[1]))
            print("  soles at x %.4f, y +-%.4f; CoM margin in the support polygon %.4f m"
                  % (x, y, margin))


def main():
    check = "--check" in sys.argv[1:]
    if "--report" in sys.argv[1:]:
        report()
        return 0
    stale = []
    for rel, text in files().items():
        path = os.path.join(ROBOTS, rel)
        old = open(path).read() if os.path.exists(path) else None
        if old == text:
            continue
        if check:
            stale.append(rel)
        else:
            with open(path, "w") as f:
                f.write(text)
            print("wrote robots/" + rel)
    if stale:
        print("out of date (run robots/tools/make_robots.py): " + ", ".join(stale))
        return 1
    return 0


if __name__ == "__main__":
    sys.exit(main())
