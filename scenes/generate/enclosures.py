#!/usr/bin/env python3
"""Writes the robot scenes that are infeasible by construction, and their feasible twins:
the robot's hand sphere at the goal is enclosed in a closed box whose only opening, in the wall
the wrist passes through, is narrower than the hand sphere. Run from anywhere; writes scenes/.

Per robot, in the tool frame at the goal (s = distance along the tool's z axis), the hand sphere
(radius r_h) is centred at s_h and the last sphere before it, the wrist (radius r_w), at s_w.
The wall with the opening spans s in [a, a + 0.015] with a + 0.015 = s_h - r_h - 0.007: between
the two spheres, 7 mm clear of the hand. Its opening is a square of half-width h; the cavity
is 2 (r_h + 0.03) wide and ends 0.018 beyond the hand. Five more walls close it.

Infeasible: h = r_h - 0.005 < r_h. Where the hand sphere's centre crosses the wall's mid-plane
its section there has radius r_h > h, so it meets the opening's rim; the hand can therefore
neither enter nor leave the cavity, and start (hand outside) and goal (hand inside) are in
different components of the free space, whatever the other joints do.
Feasible twin: h = r_h + 0.025: the hand enters along the tool axis with 2.5 cm to spare.
Every scene is checked by the tests: start and goal free (so the wrist passes the opening at
the goal and nothing else touches the walls), twins solved by RRTConnect.
"""
import math
import os
import sys


def matmul(a, b):
    return [[sum(a[i][k] * b[k][j] for k in range(4)) for j in range(4)] for i in range(4)]


def rot(axis, q):
    c, s = math.cos(q), math.sin(q)
    if axis == "z":
        return [[c, -s, 0, 0], [s, c, 0, 0], [0, 0, 1, 0], [0, 0, 0, 1]]
    if axis == "y":
        return [[c, 0, s, 0], [0, 1, 0, 0], [-s, 0, c, 0], [0, 0, 0, 1]]
    return [[1, 0, 0, 0], [0, c, -s, 0], [0, s, c, 0], [0, 0, 0, 1]]


def trans(x, y, z):
    return [[1, 0, 0, x], [0, 1, 0, y], [0, 0, 1, z], [0, 0, 0, 1]]


def identity():
    return trans(0, 0, 0)


def ur5_tool(q):
    # Standard DH, UR5 (CB3): T_i = Rz(q_i) Tz(d_i) Tx(a_i) Rx(alpha_i).
    d = [0.089159, 0, 0, 0.10915, 0.09465, 0.0823]
    a = [0, -0.425, -0.39225, 0, 0, 0]
    alpha = [math.pi / 2, 0, 0, math.pi / 2, -math.pi / 2, 0]
    t = identity()
    for i in range(6):
        t = matmul(matmul(matmul(t, rot("z", q[i])), trans(a[i], 0, d[i])), rot("x", alpha[i]))
    return t


def z_chain_tool(offsets, axes, tool):
    def fk(q):
        t = identity()
        for dz, axis, value in zip(offsets, axes, q):
            t = matmul(matmul(t, trans(0, 0, dz)), rot(axis, value))
        return matmul(t, trans(0, 0, tool))
    return fk


lwa4d_tool = z_chain_tool([0.140, 0.240, 0, 0.328, 0, 0.323, 0], "zyzyzyz", 0.0824)
packbot_tool = z_chain_tool([0.05, 0.20, 0.45, 0.40, 0.10], "zyyyz", 0.06)

UR5_JOINTS = ["shoulder_pan_joint", "shoulder_lift_joint", "elbow_joint", "wrist_1_joint", "wrist_2_joint",
              "wrist_3_joint"]
LWA4D_JOINTS = ["arm_%d_joint" % i for i in range(1, 8)]
PACKBOT_JOINTS = ["turret_joint", "shoulder_joint", "elbow_joint", "wrist_pitch_joint", "wrist_roll_joint"]


def rotation_to_quaternion(r):
    tr = r[0][0] + r[1][1] + r[2][2]
    if tr > 0:
        s = math.sqrt(tr + 1.0) * 2
        return [(r[2][1] - r[1][2]) / s, (r[0][2] - r[2][0]) / s, (r[1][0] - r[0][1]) / s, 0.25 * s]
    i = max(range(3), key=lambda k: r[k][k])
    j, k = (i + 1) % 3, (i + 2) % 3
    s = math.sqrt(1.0 + r[i][i] - r[j][j] - r[k][k]) * 2
    q = [0.0] * 4
    q[i] = 0.25 * s
    q[j] = (r[j][i] + r[i][j]) / s
    q[k] = (r[k][i] + r[i][k]) / s
    q[3] = (r[k][j] - r[j][k]) / s
    return q


def enclosure(hand_centre, hand_radius, half_opening, shelf_boards=0.0, room=(0.03, 0.007, 0.018), spread=0.0):
    """Boxes (name, centre, size) in the tool frame. room: the cavity's clearance around the hand
    sideways, before it (to the opening wall) and beyond it (to the far wall). spread: how far the
    held spheres' centres reach from the tool axis along the tool's x (0: one sphere on the axis),
    which widens the cavity along x only. half_opening: the opening's half-width, or its half-widths
    along x and y."""
    side_room, near_room, far_room = room
    hx, hy = half_opening if isinstance(half_opening, tuple) else (half_opening, half_opening)
    wall = 0.015
    inner_x, inner_y = hand_radius + spread + side_room, hand_radius + side_room
    outer_x, outer_y = inner_x + wall, inner_y + wall
    a = hand_centre - hand_radius - near_room - wall   # the opening wall's outer face
    far = hand_centre + hand_radius + far_room         # the far wall's inner face
    mid_wall = a + wall / 2
    strip_x, strip_y = outer_x - hx, outer_y - hy
    cx, cy = hx + strip_x / 2, hy + strip_y / 2
    boxes = [("opening_left", [-cx, 0, mid_wall], [strip_x, 2 * outer_y, wall]),
             ("opening_right", [cx, 0, mid_wall], [strip_x, 2 * outer_y, wall]),
             ("opening_top", [0, cy, mid_wall], [2 * hx, strip_y, wall]),
             ("opening_bottom", [0, -cy, mid_wall], [2 * hx, strip_y, wall]),
             ("far_wall", [0, 0, far + wall / 2], [2 * outer_x, 2 * outer_y, wall])]
    length = far + wall - a
    mid = a + length / 2
    side_width = 2 * outer_y + 2 * shelf_boards   # shelf boards: the +-x walls run on sideways
    boxes += [("side_px", [inner_x + wall / 2, 0, mid], [wall, side_width, length]),
              ("side_nx", [-inner_x - wall / 2, 0, mid], [wall, side_width, length]),
              ("side_py", [0, inner_y + wall / 2, mid], [2 * outer_x, wall, length]),
              ("side_ny", [0, -inner_y - wall / 2, mid], [2 * outer_x, wall, length])]
    return boxes


def fmt(v):
    return "[" + ", ".join(f"{x:.9f}" for x in v) + "]"


def write(path, name, description, expect, twin, robot, boxes, extra):
    tool = robot["tool"](robot["goal_full"])
    r = [row[:3] for row in tool[:3]]
    quat = rotation_to_quaternion(r)
    lines = ["# Generated by scenes/generate/enclosures.py; edit that script, not this file.", f"name: {name}",
             "description: >"]
    lines += ["  " + line for line in description.split("\n")]
    lines += [f"expect: {expect}"] + ([f"twin: {twin}"] if twin else [])
    lines += ["robot:", f"  urdf: {robot['urdf']}", f"  spheres: {robot['spheres']}",
              f"  active_joints: [{', '.join(robot['active'])}]"]
    if robot.get("held"):
        link, spheres = robot["held"]
        listed = ", ".join(f"{{center: [{x:g}, {y:g}, {z:g}], radius: {r:g}}}" for (x, y, z), r in spheres)
        lines += [f"  attached: {{{link}: [{listed}]}}"]
    if robot["fixed"]:
        lines += ["  fixed_joints: {" + ", ".join(f"{j}: {v}" for j, v in robot["fixed"].items()) + "}"]
    if robot.get("limits"):
        lines += ["  limits: {" + ", ".join(f"{j}: [{lo}, {hi}]" for j, (lo, hi) in robot["limits"].items()) + "}"]
    lines += ["obstacles:"]
    for box_name, centre, size in boxes:
        world = [sum(r[i][k] * centre[k] for k in range(3)) + tool[i][3] for i in range(3)]
        lines.append(f"  - {{name: {box_name}, type: box, size: {fmt(size)}, "
                     f"pose: {{xyz: {fmt(world)}, quat: {fmt(quat)}}}}}")
    for line in extra:
        lines.append("  - " + line)
    lines += [f"start: {fmt(robot['start'])}", f"goal: {fmt(robot['goal'])}"]
    with open(path, "w") as f:
        f.write("\n".join(lines) + "\n")


def pair(scenes, base, robot, story, shelf_boards=0.0, extra=()):
    r_h, s_h = robot["hand"]
    closed = (f"{story}\nIts hand sphere (r {r_h}) is enclosed at the goal in a closed box whose only opening, in\n"
              f"the wall the wrist passes through, is a square of half-width {r_h - 0.005:.3f}: narrower than the\n"
              "hand. Where the hand's centre crosses that wall its section meets the opening's rim, and\n"
              "the other walls close the box: the hand can neither enter nor leave it, so the problem is\n"
              "infeasible by construction (scenes/generate/enclosures.py gives the geometry).")
    opened = (f"Feasible twin of {base}: the same scene with the opening widened to half-width\n"
              f"{r_h + 0.025:.3f}, wider than the hand (r {r_h}), so the hand enters along the tool axis.")
    write(os.path.join(scenes, base + ".yaml"), base, closed, "infeasible", base + "_open.yaml", robot,
          enclosure(s_h, r_h, r_h - 0.005, shelf_boards), extra)
    write(os.path.join(scenes, base + "_open.yaml"), base + "_open", opened, "feasible", None, robot,
          enclosure(s_h, r_h, r_h + 0.025, shelf_boards), extra)


def held_pair(scenes, base, robot, story, tool_link, ball=(0.10, 0.13), shelf_boards=0.0, extra=()):
    """The robot holds a ball (radius r_b, centred s_b along the tool axis) that must go into a box
    whose opening is narrower than the ball but far wider than the wrist: a goal pocket some
    centimetres thick, where the hand-in-cup scenes leave the wrist 5 mm (docs/planner.md)."""
    r_b, s_b = ball
    room = (0.04, 0.01, 0.03)
    held = dict(robot, held=(tool_link, [((0, 0, s_b), r_b)]))
    closed = (f"{story}\nIt holds a ball (r {r_b}, on {tool_link}) that is enclosed at the goal in a closed box whose\n"
              f"only opening, in the wall the wrist passes through, is a square of half-width {r_b - 0.005:.3f}:\n"
              "narrower than the ball, wide for the wrist. The ball can neither enter nor leave the box, so\n"
              "the problem is infeasible by construction (scenes/generate/enclosures.py gives the geometry).")
    opened = (f"Feasible twin of {base}: the same scene with the opening widened to half-width\n"
              f"{r_b + 0.025:.3f}, wider than the ball (r {r_b}), so the ball enters along the tool axis.")
    write(os.path.join(scenes, base + ".yaml"), base, closed, "infeasible", base + "_open.yaml", held,
          enclosure(s_b, r_b, r_b - 0.005, shelf_boards, room), extra)
    write(os.path.join(scenes, base + "_open.yaml"), base + "_open", opened, "feasible", None, held,
          enclosure(s_b, r_b, r_b + 0.025, shelf_boards, room), extra)


def held_key_pair(scenes, base, robot, story, tool_link, ball=(0.10, 0.13), spread=0.12, shelf_boards=0.0,
                  extra=()):
    """The robot holds a key: two balls (radius r_b, centres s_b along the tool axis and +-spread
    along the tool's x) in a cavity that is wider along x than along y, so that the last joint
    (the roll about the tool axis) can turn the key only asin(0.04 / 0.12) = 0.34 rad either way: the goal's
    pocket is bounded in every joint, where with one ball on the axis it spans the roll's whole
    range. Infeasible as held_pair: neither ball passes the square opening (half-width r_b -
    0.005). Twin: the opening widened to the cavity's own cross-section, so the key enters
    straight along the tool axis."""
    r_b, s_b = ball
    room = (0.04, 0.01, 0.03)
    held = dict(robot, held=(tool_link, [((spread, 0, s_b), r_b), ((-spread, 0, s_b), r_b)]))
    closed = (f"{story}\nIt holds a key of two balls (r {r_b}, {spread} either side of the tool axis, on {tool_link})\n"
              "that is enclosed at the goal in a closed box whose only opening, in the wall the wrist passes\n"
              f"through, is a square of half-width {r_b - 0.005:.3f}: narrower than either ball, wide for the wrist.\n"
              "The key can neither enter nor leave the box, so the problem is infeasible by construction\n"
              "(scenes/generate/enclosures.py gives the geometry); the box's narrow side bounds the roll.")
    opened = (f"Feasible twin of {base}: the same scene with the opening widened to the box's inner\n"
              "cross-section, so the key enters straight along the tool axis.")
    wide = (r_b + spread + room[0], r_b + room[0])
    write(os.path.join(scenes, base + ".yaml"), base, closed, "infeasible", base + "_open.yaml", held,
          enclosure(s_b, r_b, r_b - 0.005, shelf_boards, room, spread), extra)
    write(os.path.join(scenes, base + "_open.yaml"), base + "_open", opened, "feasible", None, held,
          enclosure(s_b, r_b, wide, shelf_boards, room, spread), extra)


def main():
    scenes = sys.argv[1] if len(sys.argv) > 1 else os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
    ur5_goal = [0.3, -1.0, 1.6, -2.2, -1.5708, 0.0]
    ur5_start = [-1.3, -1.7, 1.2, -1.2, -1.5708, 0.0]
    for dof in (5, 6):
        active = UR5_JOINTS[:dof]
        robot = {"urdf": "robots/ur5/ur5.urdf", "spheres": "robots/ur5/spheres.yaml", "tool": ur5_tool,
                 "hand": (0.05, 0.05), "goal_full": ur5_goal, "active": active,
                 "fixed": {"wrist_3_joint": 0.0} if dof == 5 else {},
                 "limits": {j: (-3.1416, 3.1416) for j in active},
                 "start": ur5_start[:dof], "goal": ur5_goal[:dof]}
        pair(scenes, f"ur5_{dof}dof_cup", robot, f"A UR5 ({dof}-DoF{', wrist 3 fixed' if dof == 5 else ''}) must put its hand into a cup.")
        held_pair(scenes, f"ur5_{dof}dof_ball", robot,
                  f"A UR5 ({dof}-DoF{', wrist 3 fixed' if dof == 5 else ''}) must put a ball into a box.", "tool0")
    held_key_pair(scenes, "ur5_6dof_key", robot, "A UR5 (6-DoF) must put a key into a box.", "tool0")
    # LWA4D, third joint fixed (the paper's 6-DoF Schunk): reaching into a shelf compartment.
    # Pitch joints sum to pi/2, so the tool points along +x and the compartment is level; its
    # top and bottom walls run on sideways as shelf boards.
    lwa_goal_full = [0.0, 0.6, 0.0, 0.9, 0.0, math.pi / 2 - 1.5, 0.0]
    lwa_start_full = [1.8, -0.4, 0.0, 0.6, 0.0, 0.8, 0.0]
    robot = {"urdf": "robots/lwa4d/lwa4d.urdf", "spheres": "robots/lwa4d/spheres.yaml", "tool": lwa4d_tool,
             "hand": (0.05, 0.05), "goal_full": lwa_goal_full,
             "active": [j for j in LWA4D_JOINTS if j != "arm_3_joint"], "fixed": {"arm_3_joint": 0.0},
             "start": [v for i, v in enumerate(lwa_start_full) if i != 2],
             "goal": [v for i, v in enumerate(lwa_goal_full) if i != 2]}
    pair(scenes, "lwa4d_6dof_shelf", robot,
         "A Schunk LWA4D (third joint fixed) must reach from outside a shelf into one of its compartments.",
         shelf_boards=0.35)
    held_pair(scenes, "lwa4d_6dof_ball", robot,
              "A Schunk LWA4D (third joint fixed) must put a ball into a shelf compartment.", "arm_flange_link",
              shelf_boards=0.35)
    # The key's goal bends joint 6 by 0.60 rad. At the shelf scenes' goal it is 0.07 rad, next to the
    # wrist singularity where joints 5 and 7 share an axis: turning 5 one way and 7 the other then
    # leaves the key where it is, and the goal's pocket spans most of that diagonal (+-1.5 rad
    # measured), as an unbounded roll would (docs/scenes.md).
    key_goal_full = [0.0, 0.3, 0.0, 0.67, 0.0, math.pi / 2 - 0.97, 0.0]
    robot = dict(robot, goal_full=key_goal_full, goal=[v for i, v in enumerate(key_goal_full) if i != 2])
    held_key_pair(scenes, "lwa4d_6dof_key", robot,
                  "A Schunk LWA4D (third joint fixed) must put a key into a shelf compartment.", "arm_flange_link",
                  shelf_boards=0.35)
    # PackBot-style arm on its chassis, reaching into a crate in front of the robot.
    pack_goal = [0.0, 1.0, 0.9, -0.3, 0.0]
    pack_start = [1.2, -0.3, 0.8, 0.6, 0.0]
    robot = {"urdf": "robots/packbot/packbot.urdf", "spheres": "robots/packbot/spheres.yaml",
             "tool": packbot_tool, "hand": (0.05, 0.05), "goal_full": pack_goal, "active": PACKBOT_JOINTS,
             "fixed": {}, "start": pack_start, "goal": pack_goal}
    chassis = "{name: chassis, type: box, size: [0.70, 0.52, 0.18], pose: {xyz: [0, 0, -0.09]}}"
    pair(scenes, "packbot_5dof_crate", robot, "A PackBot-style 5-DoF arm on its chassis must reach into a crate.",
         extra=[chassis])
    held_pair(scenes, "packbot_5dof_ball", robot, "A PackBot-style 5-DoF arm on its chassis must put a ball into a crate.",
              "tool_link", extra=[chassis])
    held_key_pair(scenes, "packbot_5dof_key", robot, "A PackBot-style 5-DoF arm on its chassis must put a key into a crate.",
                  "tool_link", extra=[chassis])


if __name__ == "__main__":
    main()
