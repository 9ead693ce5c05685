"""Shape fitting on known shapes: circles through edge points, minimum-area rectangles, top heights."""

from __future__ import annotations

import math

import numpy as np
import pytest

from tmp_idan_cli.perception.shape_fit import fit_circle, min_area_rectangle, top_height


def test_circle_through_points_on_an_arc_is_recovered() -> None:
    # Only a third of the circle is visible, as when a nearer object hides the rest of a top face.
    angles = np.linspace(0.2, 0.2 + 2 * math.pi / 3, 40)
    xy = np.c_[0.61 + 0.019 * np.cos(angles), -0.12 + 0.019 * np.sin(angles)]
    circle = fit_circle(xy)
    assert circle.center == pytest.approx((0.61, -0.12), abs=1e-9)
    assert circle.radius == pytest.approx(0.019, abs=1e-9)


def test_circle_fit_averages_out_edge_noise() -> None:
    rng = np.random.default_rng(4)
    angles = rng.uniform(0, 2 * math.pi, 200)
    radius = 0.02 + rng.normal(0, 0.0005, 200)
    xy = np.c_[0.7 + radius * np.cos(angles), 0.05 + radius * np.sin(angles)]
    circle = fit_circle(xy)
    assert math.dist(circle.center, (0.7, 0.05)) < 2e-4
    assert abs(circle.radius - 0.02) < 2e-4


def test_circle_needs_three_points() -> None:
    with pytest.raises(ValueError):
        fit_circle(np.array([[0.0, 0.0], [1.0, 0.0]]))


@pytest.mark.parametrize("yaw", [0.0, 0.3, -0.6, 1.2])
def test_min_area_rectangle_of_a_rotated_box_top(yaw: float) -> None:
    # A filled grid of points over a 40 × 25 mm top face, turned by yaw.
    u, v = np.meshgrid(np.linspace(-0.02, 0.02, 41), np.linspace(-0.0125, 0.0125, 26))
    c, s = math.cos(yaw), math.sin(yaw)
    xy = np.c_[0.6 + c * u.ravel() - s * v.ravel(), 0.1 + s * u.ravel() + c * v.ravel()]
    rect = min_area_rectangle(xy)
    assert rect.center == pytest.approx((0.6, 0.1), abs=1e-5)
    assert sorted(rect.size) == pytest.approx([0.025, 0.04], abs=5e-5)
    # The yaw is reported within a quarter turn of zero; the long side tells which extent is which.
    long_axis = rect.yaw if rect.size[0] > rect.size[1] else rect.yaw + math.pi / 2
    assert math.cos(2 * (long_axis - yaw)) == pytest.approx(1.0, abs=1e-5)
    assert -math.pi / 4 <= rect.yaw <= math.pi / 4


def test_top_height_ignores_the_side_wall_and_noise() -> None:
    rng = np.random.default_rng(0)
    wall = rng.uniform(-0.1, 0.015, 600)  # the side wall seen below the top (z from table to top)
    top = 0.02 + rng.normal(0, 0.001, 300)
    z = np.concatenate([wall, top, [0.09]])  # and one stray pixel far above
    assert top_height(z, tolerance=0.003) == pytest.approx(0.02, abs=5e-4)
