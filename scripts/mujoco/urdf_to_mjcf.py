#!/usr/bin/python3
"""Turns robot_model/eros.urdf into a MuJoCo (MJCF) scene matching eros's Bullet model.

A measuring stick for the physics cost, outside the build (scripts/mujoco/README.md):

    /usr/bin/python3 scripts/mujoco/urdf_to_mjcf.py -o /tmp/eros_mj.xml

What the scene holds, and how it follows robot_model/robot.cpp and docs/robot.md:
- the torso is the root body, with a free joint; the other links are nested bodies in
  the order the eros model numbers its joints (a depth-first walk from the torso, the
  children of a link in the order of their names, as urdfdom's map gives them);
- every link's inertial (mass, centre of mass, full inertia) exactly as in the URDF
  (compiler inertiafromgeom="false": geoms carry no mass);
- every link's collision shapes (boxes and spheres, same sizes and places), except the
  feet: as in Bullet, a sole touches the ground only through one small sphere at each of
  its four bottom corners (radius kSoleContactRadius_m of robot.cpp, 2 mm, centred one
  radius above the corner, so its bottom is the box's bottom); the foot box is kept as
  a visual geom that collides with nothing;
- robot geoms collide with the ground only (no self-collision, as in Bullet), condim 3
  (normal + two-direction sliding friction, as Bullet's contact rows), friction 1.0 on
  robot and ground (MuJoCo takes the larger of the two; Bullet multiplies 1.0 × 1.0);
- the joints have no hard stops (limited="false", as Bullet's model: targets are clamped
  to the joint range instead, here by the actuators' ctrlrange);
- one position actuator per joint: torque = kp·(ctrl − angle), clamped to ±effort of the
  URDF (MX-64 6 N·m in the legs, MX-28 2.5 N·m in the arms); the servo damping kd is the
  joint's damping (implicit in MuJoCo's Euler integrator, so stable on the light feet);
  with --integrator implicit it goes into the actuator instead (then torque-limited too);
- timestep 2 ms, gravity 9.81 m/s², Euler integrator, MuJoCo's default solver (Newton);
  --solver / --iterations change it (e.g. PGS with 10 iterations, as Bullet's solver).

Standard library only.
"""

import argparse
import math
import os
import re
import sys
import xml.etree.ElementTree as ET

HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.path.normpath(os.path.join(HERE, "..", ".."))
DEFAULT_URDF = os.path.join(ROOT, "robot_model", "eros.urdf")
ROBOT_CPP = os.path.join(ROOT, "robot_model", "robot.cpp")
DEFAULT_SOLE_LINKS = ("left_foot", "right_foot")  # robot_model.cpp's paper_sole_sensors()


def floats(text, n):
    values = [float(v) for v in (text or "").split()]
    if len(values) != n:
        raise ValueError(f"expected {n} numbers, got {text!r}")
    return values


def origin_of(element):
    """(xyz, rpy) of an <origin> child, zeros when absent."""
    o = element.find("origin") if element is not None else None
    if o is None:
        return [0.0] * 3, [0.0] * 3
    return floats(o.get("xyz", "0 0 0"), 3), floats(o.get("rpy", "0 0 0"), 3)


def quat_of_rpy(rpy):
    """URDF rpy (fixed axes x, y, z: R = Rz·Ry·Rx) as a MuJoCo quaternion (w x y z)."""
    r, p, y = (a / 2 for a in rpy)
    cr, sr, cp, sp, cy, sy = math.cos(r), math.sin(r), math.cos(p), math.sin(p), math.cos(y), math.sin(y)
    return [cr * cp * cy + sr * sp * sy, sr * cp * cy - cr * sp * sy, cr * sp * cy + sr * cp * sy,
            cr * cp * sy - sr * sp * cy]


def fmt(values):
    return " ".join(f"{v:.9g}" for v in values)


def pose_attrs(xyz, rpy):
    attrs = {"pos": fmt(xyz)}
    if any(abs(a) > 0 for a in rpy):
        attrs["quat"] = fmt(quat_of_rpy(rpy))
    return attrs


def sole_contact_radius():
    """kSoleContactRadius_m of robot_model/robot.cpp, so the spheres follow the Bullet model."""
    try:
        with open(ROBOT_CPP, encoding="utf-8") as f:
            match = re.search(r"kSoleContactRadius_m\s*=\s*([0-9.eE+-]+)", f.read())
        if match:
            return float(match.group(1))
    except OSError:
        pass
    print("urdf_to_mjcf: kSoleContactRadius_m not found in robot_model/robot.cpp, using 0.002 m", file=sys.stderr)
    return 0.002


def geometry_attrs(geometry):
    box, sphere, cylinder = geometry.find("box"), geometry.find("sphere"), geometry.find("cylinder")
    if box is not None:
        return {"type": "box", "size": fmt(v / 2 for v in floats(box.get("size"), 3))}
    if sphere is not None:
        return {"type": "sphere", "size": fmt([float(sphere.get("radius"))])}
    if cylinder is not None:  # not in eros.urdf; MuJoCo's cylinder is along z, as URDF's
        return {"type": "cylinder", "size": fmt([float(cylinder.get("radius")), float(cylinder.get("length")) / 2])}
    raise ValueError("unsupported collision geometry (box, sphere and cylinder only)")


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--urdf", default=DEFAULT_URDF, help="robot description (default: robot_model/eros.urdf)")
    ap.add_argument("-o", "--output", default="-", help="MJCF file to write (default: stdout)")
    ap.add_argument("--kp", type=float, default=30.0,
                    help="actuator stiffness, N·m/rad (default 30: the Bullet servo run's servo_kp_nm_per_rad)")
    ap.add_argument("--kd", type=float, default=0.3,
                    help="servo damping, N·m·s/rad (default 0.3: the Bullet servo run's servo_kd_nms_per_rad)")
    ap.add_argument("--timestep", type=float, default=0.002, help="physics step, s (default 0.002, eros's step)")
    ap.add_argument("--friction", type=float, default=1.0, help="sliding friction of ground and robot (default 1.0)")
    ap.add_argument("--integrator", choices=("Euler", "implicit", "RK4"), default="Euler")
    ap.add_argument("--solver", choices=("Newton", "CG", "PGS"), default="Newton")
    ap.add_argument("--iterations", type=int, default=100, help="solver iterations (MuJoCo's default 100)")
    ap.add_argument("--sole-links", default=",".join(DEFAULT_SOLE_LINKS),
                    help="links whose one box collision is replaced by four corner spheres")
    args = ap.parse_args()

    urdf = ET.parse(args.urdf).getroot()
    links = {l.get("name"): l for l in urdf.findall("link")}
    joints = [j for j in urdf.findall("joint")]
    for j in joints:
        if j.get("type") not in ("revolute", "continuous"):
            raise SystemExit(f"urdf_to_mjcf: joint {j.get('name')}: only revolute joints are handled")
    child_joints = {}
    for j in joints:
        child_joints.setdefault(j.find("parent").get("link"), []).append(j)
    children = {j.find("child").get("link") for j in joints}
    roots = [name for name in links if name not in children]
    if len(roots) != 1:
        raise SystemExit(f"urdf_to_mjcf: expected one root link, got {roots}")
    sole_links = set(filter(None, args.sole_links.split(",")))
    radius = sole_contact_radius()

    mj = ET.Element("mujoco", model=urdf.get("name", "robot"))
    ET.SubElement(mj, "compiler", angle="radian", inertiafromgeom="false")
    ET.SubElement(mj, "option", timestep=f"{args.timestep:g}", gravity="0 0 -9.81", integrator=args.integrator,
                  solver=args.solver, iterations=str(args.iterations), cone="pyramidal")
    ET.SubElement(mj, "size", njmax="500", nconmax="100")  # 2.2.2's fixed arena: ample for ≤ 16 contacts
    default = ET.SubElement(mj, "default")
    # Robot geoms: contype 1, conaffinity 0 (they never pair among themselves); the ground:
    # contype 0, conaffinity 1 (pairs with every robot geom).
    ET.SubElement(default, "geom", contype="1", conaffinity="0", condim="3",
                  friction=f"{args.friction:g} 0.005 0.0001", rgba="0.7 0.7 0.8 1")
    joint_damping = args.kd if args.integrator != "implicit" else 0.0
    ET.SubElement(default, "joint", limited="false", damping=f"{joint_damping:g}", armature="0")
    visual_default = ET.SubElement(default, "default", {"class": "visual"})
    ET.SubElement(visual_default, "geom", contype="0", conaffinity="0", group="1", rgba="0.5 0.5 0.6 0.5")

    world = ET.SubElement(mj, "worldbody")
    ET.SubElement(world, "light", pos="0 0 3", dir="0 0 -1", directional="true")
    ET.SubElement(world, "geom", name="ground", type="plane", size="5 5 0.1", contype="0", conaffinity="1",
                  condim="3", friction=f"{args.friction:g} 0.005 0.0001", rgba="0.3 0.4 0.3 1")

    actuated = []

    def add_link(parent_element, link_name, joint):
        link = links[link_name]
        if joint is None:
            body = ET.SubElement(parent_element, "body", name=link_name, pos="0 0 0.4")
            ET.SubElement(body, "freejoint", name="root")
        else:
            xyz, rpy = origin_of(joint)
            body = ET.SubElement(parent_element, "body", name=link_name, **pose_attrs(xyz, rpy))
            axis = joint.find("axis")
            limit = joint.find("limit")
            attrs = {"name": joint.get("name"), "type": "hinge",
                     "axis": fmt(floats(axis.get("xyz"), 3) if axis is not None else [1, 0, 0])}
            if limit is not None and joint.get("type") == "revolute":
                attrs["range"] = fmt([float(limit.get("lower", 0)), float(limit.get("upper", 0))])  # informative only
            ET.SubElement(body, "joint", attrs)
            actuated.append(joint)
        inertial = link.find("inertial")
        if inertial is not None:
            xyz, rpy = origin_of(inertial)
            i = inertial.find("inertia")
            full = [float(i.get(k, 0)) for k in ("ixx", "iyy", "izz", "ixy", "ixz", "iyz")]
            ET.SubElement(body, "inertial", mass=inertial.find("mass").get("value"), fullinertia=fmt(full),
                          **pose_attrs(xyz, rpy))
        collisions = link.findall("collision")
        if link_name in sole_links:
            if len(collisions) != 1 or collisions[0].find("geometry").find("box") is None:
                raise SystemExit(f"urdf_to_mjcf: sole link {link_name} must have exactly one box collision")
            xyz, rpy = origin_of(collisions[0])
            if any(abs(a) > 0 for a in rpy):
                raise SystemExit(f"urdf_to_mjcf: sole box of {link_name} must be unrotated")
            half = [v / 2 for v in floats(collisions[0].find("geometry").find("box").get("size"), 3)]
            ET.SubElement(body, "geom", {"class": "visual", "name": f"{link_name}_sole_box", "type": "box",
                                         "size": fmt(half), "pos": fmt(xyz)})
            # Front-left, front-right, rear-right, rear-left (the sensors' order, Sp_1..4 / Sp_5..8).
            for tag, sx, sy in (("fl", 1, 1), ("fr", 1, -1), ("rr", -1, -1), ("rl", -1, 1)):
                centre = [xyz[0] + sx * half[0], xyz[1] + sy * half[1], xyz[2] - half[2] + radius]
                ET.SubElement(body, "geom", name=f"{link_name}_corner_{tag}", type="sphere", size=f"{radius:g}",
                              pos=fmt(centre), rgba="0.9 0.3 0.3 1")
        else:
            for k, collision in enumerate(collisions):
                xyz, rpy = origin_of(collision)
                ET.SubElement(body, "geom", name=f"{link_name}_{k}", **geometry_attrs(collision.find("geometry")),
                              **pose_attrs(xyz, rpy))
        for j in sorted(child_joints.get(link_name, []), key=lambda j: j.find("child").get("link")):
            add_link(body, j.find("child").get("link"), j)

    add_link(world, roots[0], None)

    actuators = ET.SubElement(mj, "actuator")
    for j in actuated:
        limit = j.find("limit")
        effort = float(limit.get("effort"))
        lower, upper = float(limit.get("lower")), float(limit.get("upper"))
        attrs = {"name": j.get("name"), "joint": j.get("name"), "ctrllimited": "true",
                 "ctrlrange": fmt([lower, upper]), "forcelimited": "true", "forcerange": fmt([-effort, effort])}
        if args.integrator == "implicit":
            # torque = kp·ctrl − kp·q − kd·q̇: gain and affine bias of a general actuator.
            attrs.update(gaintype="fixed", gainprm=f"{args.kp:g}", biastype="affine",
                         biasprm=fmt([0, -args.kp, -args.kd]))
            ET.SubElement(actuators, "general", attrs)
        else:
            attrs["kp"] = f"{args.kp:g}"
            ET.SubElement(actuators, "position", attrs)

    ET.indent(mj, space="  ")
    comment = ("Generated by scripts/mujoco/urdf_to_mjcf.py from " + os.path.relpath(args.urdf, ROOT) +
               f" (kp {args.kp:g} N·m/rad, kd {args.kd:g} N·m·s/rad, sole spheres r {radius:g} m): do not edit.")
    text = f"<!-- {comment} -->\n" + ET.tostring(mj, encoding="unicode") + "\n"
    if args.output == "-":
        sys.stdout.write(text)
    else:
        with open(args.output, "w", encoding="utf-8") as f:
            f.write(text)


if __name__ == "__main__":
    main()
