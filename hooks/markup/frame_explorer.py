"""Data of `frame-explorer`: order and frame, three angles, R1 R2 R3 and E, a 3D view."""
from hooks.markup import sequence_choices

NAME = "frame-explorer"
STRINGS = {"zh": {"title": "坐标系探索器：按任意顺序的三次旋转"}, "en": {"title": "Frame explorer: three rotations in any order"}}


def context(params: dict, data: dict, spec: dict, t: dict) -> dict:
    return sequence_choices(t)
