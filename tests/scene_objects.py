"""Test scenes: objects and regions as the scene model takes them, written as briefly as a fixture needs.

A cylinder is 2 cm in radius and 12 cm high unless a test says otherwise (the scenarios' usual size).
"""

from __future__ import annotations

from typing import Any

from tmp_idan_cli.schema.scenario import Box, Cylinder, Region


def cylinder(object_id: str, position: tuple[float, float], *, radius: float = 0.02, height: float = 0.12,
             **settings: Any) -> Cylinder:
    return Cylinder(id=object_id, shape="cylinder", position=position, radius=radius, height=height, **settings)


def box(object_id: str, position: tuple[float, float], *, size: tuple[float, float, float], **settings: Any) -> Box:
    return Box(id=object_id, shape="box", position=position, size=size, **settings)


def region(center: tuple[float, float], size: tuple[float, float], height: float) -> Region:
    return Region(center=center, size=size, height=height)
