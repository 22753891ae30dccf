"""Data of `frame-explorer`: order and frame, three angles, R1 R2 R3 and E, a 3D view."""
from hooks.markup import sequence_choices

NAME = "frame-explorer"
STRINGS = {"zh": {}, "en": {}}


def context(params: dict, data: dict, spec: dict, t: dict) -> dict:
    return sequence_choices(t)
