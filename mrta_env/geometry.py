"""Distances of the transport world that paper 1's individual utility is charged on."""

from __future__ import annotations

__all__ = ["driven_distance"]


def driven_distance(
    depot_distance: float,
    depot_radius: float,
    object_half_size: float,
    robot_radius: float,
    reach: float,
) -> float:
    """The distance a robot drives between loading and unloading, paper 1 eq. 2's ``d``.

    A robot loads once its edge is within ``reach`` of the object's square and unloads once it
    is within ``reach`` of the depot circle, so on the straight line between the two centres
    (``depot_distance`` apart) it drives
    ``depot_distance - (depot_radius + r + reach) - (object_half_size + r + reach)``
    (never below 0)."""
    stop_depot = depot_radius + robot_radius + reach
    stop_object = object_half_size + robot_radius + reach
    return max(depot_distance - stop_depot - stop_object, 0.0)
