"""Rotations written out element by element: the independent route the rotation and
angular-rate tests compare grader.robotics against."""

import math

import numpy as np

PROPER = ("ZYZ", "ZXZ", "XYX", "XZX", "YXY", "YZY")
TAIT_BRYAN = ("XYZ", "XZY", "YXZ", "YZX", "ZXY", "ZYX")
ALL = PROPER + TAIT_BRYAN + ("RPY",)
PI = math.pi


def Rx(a):
    c, s = math.cos(a), math.sin(a)
    return np.array([[1, 0, 0], [0, c, -s], [0, s, c]])


def Ry(a):
    c, s = math.cos(a), math.sin(a)
    return np.array([[c, 0, s], [0, 1, 0], [-s, 0, c]])


def Rz(a):
    c, s = math.cos(a), math.sin(a)
    return np.array([[c, -s, 0], [s, c, 0], [0, 0, 1]])


ELEM = {"X": Rx, "Y": Ry, "Z": Rz}


def explicit(seq, angles):
    if seq == "RPY":
        roll, pitch, yaw = angles
        return Rz(yaw) @ Ry(pitch) @ Rx(roll)
    return ELEM[seq[0]](angles[0]) @ ELEM[seq[1]](angles[1]) @ ELEM[seq[2]](angles[2])
