"""Rotations written out element by element: the independent route the rotation and
angular-rate tests compare grader.robotics against."""

import math

from helpers import Rx, Ry, Rz  # the one written-out copy of the elementary rotations

PROPER = ("ZYZ", "ZXZ", "XYX", "XZX", "YXY", "YZY")
TAIT_BRYAN = ("XYZ", "XZY", "YXZ", "YZX", "ZXY", "ZYX")
ALL = PROPER + TAIT_BRYAN + ("RPY",)
PI = math.pi


ELEM = {"X": Rx, "Y": Ry, "Z": Rz}


def explicit(seq, angles):
    if seq == "RPY":
        roll, pitch, yaw = angles
        return Rz(yaw) @ Ry(pitch) @ Rx(roll)
    return ELEM[seq[0]](angles[0]) @ ELEM[seq[1]](angles[1]) @ ELEM[seq[2]](angles[2])
