"""Force elements of a scene, other than gravity (which every body of a vertical scene feels).

Each element yields potential energy (springs: :class:`Spring`) or a generalized force for a known direction of
motion (friction opposes the motion, so its sign needs that direction).  Sign conventions: a
force at ``angle`` degrees from the x axis; a couple counter-clockwise positive.
"""

from __future__ import annotations

from typing import Annotated, Literal

from pydantic import Field

from dynagrade.models import Record

Num = str | float | int


class Push(Record):
    """A constant force of ``magnitude`` in the fixed direction ``angle``, applied at the centre
    of ``body`` or (``radius``, ``at``) at the point of the body at distance ``radius`` from its
    centre, ``at`` degrees in the drawn configuration, turning with the body (a lever's end)."""

    kind: Literal["force"] = "force"
    body: str
    magnitude: Num
    angle: Num
    radius: Num | None = None
    at: Num = 0


class Couple(Record):
    """A constant couple ``moment`` on ``body`` (counter-clockwise positive)."""

    kind: Literal["couple"] = "couple"
    body: str
    moment: Num


class Friction(Record):
    """Sliding friction ``f * N`` against the motion of ``body`` along its line.

    ``normal`` defaults to the body's weight component normal to its line, m g |cos(angle)|,
    which holds when the other forces on it (threads) are parallel to the line.
    """

    kind: Literal["friction"] = "friction"
    body: str
    f: Num
    normal: Num | None = None


class RollingFriction(Record):
    """Rolling resistance: a couple ``delta * N`` against the rotation of a rolling ``body``."""

    kind: Literal["rolling_friction"] = "rolling_friction"
    body: str
    delta: Num
    normal: Num | None = None


class BrakeShoe(Record):
    """A shoe pressed with ``press`` on the rim (radius ``radius``) of ``body``: torque f·press·R."""

    kind: Literal["brake"] = "brake"
    body: str
    press: Num
    radius: Num
    f: Num


class Viscous(Record):
    """Viscous resistance ``-b v`` on the centre of ``body``; with ``to``, ``v`` is the velocity
    of ``body`` relative to the centre of body ``to`` and ``to`` feels the opposite force."""

    kind: Literal["viscous"] = "viscous"
    body: str
    b: Num
    to: str | None = None


class Spring(Record):
    """A linear spring of stiffness ``c`` from an anchor to a point of ``body``, along ``angle``.

    The spring runs from its other end (a fixed anchor, or a point of body ``to``) to the point
    of ``body`` in the fixed direction e at ``angle`` degrees: small vibrations, the spring stays
    along its drawn direction.  A point of a body is its centre, or (``radius`` and ``at``) the
    point at distance ``radius`` from the centre at ``at`` degrees in the drawn configuration,
    turning with the body; ``to_radius``/``to_angle`` do the same on ``to``.  The extension from
    the drawn configuration is exact along e::

        anchor ├─VVVVVV─● P(q)      λ(q) = (P(q) - P(0))·e - (P_to(q) - P_to(0))·e
                ────► e

    and the potential energy is ``c (f_st + λ)² / 2 - c f_st² / 2`` with ``f_st`` the static
    extension in the drawn (rest) configuration.  ``static_extension`` gives it (0: drawn
    unstretched); left out, it follows from the static equilibrium of the drawn configuration
    (see :meth:`dynagrade.scene.model.Model.static_extensions` for the rule with several springs).
    """

    kind: Literal["spring"] = "spring"
    name: str
    body: str
    c: Num
    angle: Num
    radius: Num | None = None
    at: Num = 0
    to: str | None = None
    to_radius: Num | None = None
    to_angle: Num = 0
    static_extension: Num | None = None
    drawn: bool = True
    """``false`` for a spring that models something else (the hanging part of a heavy thread,
    a potential c λ²/2 of negative stiffness): it is not drawn as a spring."""


class TorsionSpring(Record):
    """A torsion (spiral) spring of stiffness ``c`` (N·m/rad) on ``body``: its twist is the
    rotation of ``body`` from the drawing, relative to body ``to`` (the ground without it)::

        λ = Δθ_body − Δθ_to  (rad, counter-clockwise)      Π = c ((f_st + λ)² − f_st²) / 2

    ``static_twist`` (rad, an expression such as ``M0/c``: not degrees) is its twist in the drawn
    configuration; left out, it follows from the static equilibrium there, as a linear spring's
    static extension does (see :meth:`dynagrade.scene.model.Model.static_extensions`).
    """

    kind: Literal["torsion_spring"] = "torsion_spring"
    name: str
    body: str
    c: Num
    to: str | None = None
    static_twist: Num | None = None

    @property
    def static_extension(self) -> Num | None:
        """Return the static twist: the elastic elements share one rule for their pre-load."""
        return self.static_twist


Elastic = Spring | TorsionSpring
"""The conservative force elements besides gravity."""

Force = Annotated[
    Push | Couple | Friction | RollingFriction | BrakeShoe | Viscous | Spring | TorsionSpring,
    Field(discriminator="kind"),
]
