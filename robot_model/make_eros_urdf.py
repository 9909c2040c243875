#!/usr/bin/python3
"""Writes eros.urdf, the EROS kid-size humanoid (18 revolute joints, 3.000 kg, 0.60 m).

Every link's inertia is computed here from its collision shapes and mass, so the
URDF stays consistent with its geometry; rerun after changing a dimension:
    /usr/bin/python3 robot_model/make_eros_urdf.py > robot_model/eros.urdf
Frames: x forward, y left, z up; every link frame sits on its parent joint's axis.
Segment lengths follow Winter's anthropometric fractions of body height (see
docs/robot.md); masses follow a kid-size servo robot.
"""
import math

HEIGHT = 0.60
HIP_Z = 0.315            # hip joint height above the sole when standing straight
THIGH = 0.14             # hip -> knee
SHIN = 0.14              # knee -> ankle
ANKLE_Z = HIP_Z - THIGH - SHIN   # 0.035
HIP_Y = 0.035            # lateral offset of each hip joint from the midline
SHOULDER_Z = 0.490
SHOULDER_Y = 0.085
UPPER_ARM = 0.10
FOREARM = 0.10

# Servo limits (Robotis Dynamixel datasheets at 12 V): legs MX-64, arms MX-28.
MX64 = (6.0, 63 * 2 * math.pi / 60)   # stall torque N*m, no-load speed rad/s
MX28 = (2.5, 55 * 2 * math.pi / 60)

HALF_PI = math.pi / 2
THIRD_PI = math.pi / 3
PITCH_AXIS = (0, -1, 0)   # positive = flexion forward (hip, arm), knee flexes negative
ROLL_AXIS = (1, 0, 0)     # positive tilts the limb towards the robot's left
YAW_AXIS = (0, 0, 1)


def box_inertia(m, sx, sy, sz):
    return (m * (sy * sy + sz * sz) / 12, m * (sx * sx + sz * sz) / 12, m * (sx * sx + sy * sy) / 12)


def sphere_inertia(m, r):
    i = 0.4 * m * r * r
    return (i, i, i)


def fmt(v):
    return " ".join(f"{x:.6g}" for x in v)


class Link:
    def __init__(self, name, parts):
        """parts: list of (kind, mass, centre xyz, size); kind 'box' (size = sx, sy, sz) or 'sphere' (size = r)."""
        self.name = name
        self.parts = parts

    def mass(self):
        return sum(p[1] for p in self.parts)

    def com(self):
        m = self.mass()
        return tuple(sum(p[1] * p[2][k] for p in self.parts) / m for k in range(3))

    def inertia(self):
        """Diagonal inertia about the link's centre of mass (parallel-axis theorem for compound links)."""
        c = self.com()
        total = [0.0, 0.0, 0.0]
        for kind, m, centre, size in self.parts:
            own = box_inertia(m, *size) if kind == "box" else sphere_inertia(m, size)
            d = [centre[k] - c[k] for k in range(3)]
            shift = (m * (d[1] ** 2 + d[2] ** 2), m * (d[0] ** 2 + d[2] ** 2), m * (d[0] ** 2 + d[1] ** 2))
            for k in range(3):
                total[k] += own[k] + shift[k]
        return total

    def xml(self):
        ixx, iyy, izz = self.inertia()
        out = [f'  <link name="{self.name}">',
               '    <inertial>',
               f'      <origin xyz="{fmt(self.com())}" rpy="0 0 0"/>',
               f'      <mass value="{self.mass():.6g}"/>',
               f'      <inertia ixx="{ixx:.6g}" ixy="0" ixz="0" iyy="{iyy:.6g}" iyz="0" izz="{izz:.6g}"/>',
               '    </inertial>']
        for tag in ("visual", "collision"):
            for kind, _, centre, size in self.parts:
                geom = f'<box size="{fmt(size)}"/>' if kind == "box" else f'<sphere radius="{size:.6g}"/>'
                out += [f'    <{tag}>',
                        f'      <origin xyz="{fmt(centre)}" rpy="0 0 0"/>',
                        f'      <geometry>{geom}</geometry>',
                        f'    </{tag}>']
        out.append('  </link>')
        return "\n".join(out)


def joint_xml(name, parent, child, xyz, axis, lower, upper, servo):
    effort, velocity = servo
    return "\n".join([
        f'  <joint name="{name}" type="revolute">',
        f'    <parent link="{parent}"/>',
        f'    <child link="{child}"/>',
        f'    <origin xyz="{fmt(xyz)}" rpy="0 0 0"/>',
        f'    <axis xyz="{fmt(axis)}"/>',
        f'    <limit lower="{lower:.6f}" upper="{upper:.6f}" effort="{effort:.4g}" velocity="{velocity:.4f}"/>',
        '  </joint>'])


def servo_block(name, mass, radius=0.015):
    return Link(name, [("sphere", mass, (0, 0, 0), radius)])


def main():
    links, joints = [], []
    # Torso frame on the hip line at the midline. Trunk (servos, battery, computer) and head.
    trunk_bottom, trunk_top = 0.325 - HIP_Z, 0.510 - HIP_Z
    head_bottom, head_top = 0.520 - HIP_Z, HEIGHT - HIP_Z
    links.append(Link("torso", [
        ("box", 1.00, (0, 0, (trunk_bottom + trunk_top) / 2), (0.08, 0.13, trunk_top - trunk_bottom)),
        ("box", 0.14, (0, 0, (head_bottom + head_top) / 2), (0.07, 0.07, head_top - head_bottom)),
    ]))
    for side, sign in (("left", 1), ("right", -1)):
        p = side + "_"
        links += [
            servo_block(p + "hip_yaw_link", 0.05),
            servo_block(p + "hip_roll_link", 0.07),
            Link(p + "thigh", [("box", 0.22, (0, 0, -THIGH / 2), (0.05, 0.05, THIGH - 0.02))]),
            Link(p + "shin", [("box", 0.16, (0, 0, -SHIN / 2), (0.045, 0.045, SHIN - 0.02))]),
            servo_block(p + "ankle_pitch_link", 0.05, 0.012),
            Link(p + "foot", [("box", 0.12, (0.01, 0, 0.01 - ANKLE_Z), (0.10, 0.06, 0.02))]),
        ]
        joints += [
            joint_xml(p + "hip_yaw", "torso", p + "hip_yaw_link", (0, sign * HIP_Y, 0), YAW_AXIS, -HALF_PI, HALF_PI, MX64),
            joint_xml(p + "hip_roll", p + "hip_yaw_link", p + "hip_roll_link", (0, 0, 0), ROLL_AXIS, -THIRD_PI, THIRD_PI, MX64),
            joint_xml(p + "hip_pitch", p + "hip_roll_link", p + "thigh", (0, 0, 0), PITCH_AXIS, -HALF_PI, HALF_PI, MX64),
            joint_xml(p + "knee", p + "thigh", p + "shin", (0, 0, -THIGH), PITCH_AXIS, -HALF_PI, 0.0, MX64),
            joint_xml(p + "ankle_pitch", p + "shin", p + "ankle_pitch_link", (0, 0, -SHIN), PITCH_AXIS, -HALF_PI, HALF_PI, MX64),
            joint_xml(p + "ankle_roll", p + "ankle_pitch_link", p + "foot", (0, 0, 0), ROLL_AXIS, -THIRD_PI, THIRD_PI, MX64),
        ]
    for side, sign in (("left", 1), ("right", -1)):
        p = side + "_"
        links += [
            servo_block(p + "shoulder_pitch_link", 0.04),
            Link(p + "upper_arm", [("box", 0.12, (0, 0, -UPPER_ARM / 2), (0.035, 0.035, UPPER_ARM - 0.01))]),
            Link(p + "forearm", [("box", 0.10, (0, 0, -FOREARM / 2), (0.03, 0.03, FOREARM - 0.01))]),
        ]
        joints += [
            joint_xml(p + "shoulder_pitch", "torso", p + "shoulder_pitch_link", (0, sign * SHOULDER_Y, SHOULDER_Z - HIP_Z),
                      PITCH_AXIS, -HALF_PI, HALF_PI, MX28),
            joint_xml(p + "shoulder_roll", p + "shoulder_pitch_link", p + "upper_arm", (0, 0, 0), ROLL_AXIS, -HALF_PI, HALF_PI, MX28),
            joint_xml(p + "elbow", p + "upper_arm", p + "forearm", (0, 0, -UPPER_ARM), PITCH_AXIS, 0.0, HALF_PI, MX28),
        ]
    total = sum(l.mass() for l in links)
    assert abs(total - 3.0) < 1e-9, total
    print('<?xml version="1.0"?>')
    print('<!-- Generated by robot_model/make_eros_urdf.py: edit that script, not this file. -->')
    print('<robot name="eros">')
    for l in links:
        print(l.xml())
    for j in joints:
        print(j)
    print('</robot>')


if __name__ == "__main__":
    main()
