"""The scene primitives added for authoring, each on a textbook problem.

Every test rebuilds the problem as a scene and compares the engine with a hand derivation (in
the docstring) or with ``sympy.physics.mechanics`` built here from the textbook's own geometry
(not from the engine's poses): springs in series through a massless joint, a torsion spring, a
screw and a rack with a pitch, a rotation coordinate on a body that is neither on a fixed axle
nor on a sliding hub (a cylinder unwinding from a thread; a joint moving on a circle).
"""

from __future__ import annotations

import math

import pytest
import sympy as sp
import sympy.physics.mechanics as me
from pydantic import ValidationError

from dynagrade.scene.lagrange import equations_of_motion
from dynagrade.scene.model import Model, Scene
from dynagrade.scene.statics import DrawnModel, StaticScene, solve_equilibrium
from dynagrade.scene.vibration import small_vibrations

G = 9.81


def model(data: dict) -> Model:
    """Return the engine's model of a scene written as a dict (as a variant file has it)."""
    return Model(Scene.model_validate({"title": "test", **data}))


def sym(m: Model, *names: str) -> list[sp.Symbol]:
    return [m.symbols[n] for n in names]


# --------------------------------------------------------------------------- springs in series


def series_scene() -> dict:
    """A load m hangs from spring c2, which hangs from a massless joint J on spring c1::

    ceiling ─┬─ c1 ─○ J ─ c2 ─■ m      y: the load's travel DOWN; u_J the joint's
    """
    return {
        "parameters": {"m": "kg", "c1": "N/m", "c2": "N/m"},
        "coordinates": ["y"],
        "bodies": [{"name": "load", "mass": "m"}, {"name": "J", "mass": 0}],
        "connections": [
            {"kind": "slides", "body": "load", "x": 0, "y": -1, "angle": 270, "coordinate": "y"},
            {"kind": "joint", "body": "J", "x": 0, "y": -0.5, "angle": 270},
        ],
        "forces": [
            {"kind": "spring", "name": "1", "body": "J", "c": "c1", "angle": 270},
            {"kind": "spring", "name": "2", "body": "load", "to": "J", "c": "c2", "angle": 270},
        ],
    }


def test_springs_in_series_hand() -> None:
    """Hand: the joint carries the same force in both springs, c1 u = c2 (y − u), so
    u = c2 y/(c1 + c2); each spring carries the weight at rest, f_i = m g / c_i; the stiffness
    is c1 c2/(c1 + c2) and k² = c1 c2 / ((c1 + c2) m)."""
    m = model(series_scene())
    mass, c1, c2 = sym(m, "m", "c1", "c2")
    (y,) = m.q
    (u,) = m.joints
    assert sp.simplify(m.joint_laws[u] - c2 * y / (c1 + c2)) == 0
    fs = m.static_extensions
    assert sp.simplify(fs["1"] - mass * m.symbols["g"] / c1) == 0
    assert sp.simplify(fs["2"] - mass * m.symbols["g"] / c2) == 0
    stiffness = sp.diff(m.potential, y, 2)
    assert sp.simplify(stiffness - c1 * c2 / (c1 + c2)) == 0
    values = {"m": 2.0, "c1": 300.0, "c2": 600.0, "g": G}
    vib = small_vibrations(m, values)
    assert vib.k2 == pytest.approx(300 * 600 / 900 / 2.0, rel=1e-12)


def test_joint_must_be_massless() -> None:
    data = series_scene()
    data["bodies"][1]["mass"] = "m"
    with pytest.raises(ValidationError, match="massless"):
        Scene.model_validate({"title": "test", **data})


# --------------------------------------------------------------------------- torsion spring


def pendulum_with_torsion(drawn_at: int) -> dict:
    """A homogeneous rod (m, l) hinged at its end O on a fixed axle, a spiral spring c at O;
    the rod drawn at ``drawn_at`` degrees (270: hanging down; 0: horizontal, held by the spring)."""
    return {
        "parameters": {"m": "kg", "l": "m", "c": "N*m"},
        "coordinates": ["phi"],
        "bodies": [
            {"name": "hub", "mass": 0},
            {"name": "rod", "mass": "m", "shape": "rod", "length": "l"},
        ],
        "connections": [
            {"kind": "fixed", "body": "hub", "coordinate": "phi"},
            {
                "kind": "carried",
                "body": "rod",
                "carrier": "hub",
                "radius": "l/2",
                "angle": drawn_at,
                "rigid": True,
            },
        ],
        "forces": [{"kind": "torsion_spring", "name": "O", "body": "hub", "c": "c"}],
    }


def mechanics_pendulum(drawn_at: float, pretwist: sp.Expr) -> tuple[sp.Expr, sp.Expr]:
    """Return (M, forcing) of the rod with a torsion spring by sympy.physics.mechanics."""
    mass, length, c, g = sp.symbols("m l c g", positive=True)
    phi = me.dynamicsymbols("phi")
    frame_n = me.ReferenceFrame("N")
    rod_frame = frame_n.orientnew("R", "Axis", (phi, frame_n.z))
    o = me.Point("O")
    o.set_vel(frame_n, 0)
    a = sp.rad(drawn_at)
    centre = o.locatenew("C", length / 2 * (sp.cos(a) * rod_frame.x + sp.sin(a) * rod_frame.y))
    centre.v2pt_theory(o, frame_n, rod_frame)
    rod = me.RigidBody("rod", centre, rod_frame, mass,
                       (me.inertia(rod_frame, 0, 0, mass * length**2 / 12), centre))  # fmt: skip
    rod.potential_energy = (
        mass * g * centre.pos_from(o).dot(frame_n.y) + c * ((pretwist + phi) ** 2 - pretwist**2) / 2
    )
    lagrangian = me.Lagrangian(frame_n, rod)
    method = me.LagrangesMethod(lagrangian, [phi])
    method.form_lagranges_equations()
    plain = sp.Symbol("phi", real=True)
    back = {phi.diff(): sp.Symbol("phi_dot", real=True), phi: plain}
    return method.mass_matrix[0, 0].subs(back), method.forcing[0].subs(back)


@pytest.mark.parametrize("drawn_at", [270, 0])
def test_torsion_spring_against_mechanics(drawn_at: int) -> None:
    """Hanging (270°): no pre-twist, k² = (c + m g l/2)/(m l²/3).  Horizontal (0°): the weight
    turns the rod clockwise, the spring holds it with the counter-clockwise moment −c f =
    m g l/2, so f = −m g l/(2c), and k² = c/(m l²/3).  The Lagrange equations equal mechanics'."""
    m = model(pendulum_with_torsion(drawn_at))
    mass, length, c = sym(m, "m", "l", "c")
    g = m.symbols["g"]
    twist = m.static_extensions["O"]
    expected = 0 if drawn_at == 270 else -mass * g * length / (2 * c)
    assert sp.simplify(twist - expected) == 0
    eom = equations_of_motion(m)
    ref_mass, ref_forcing = mechanics_pendulum(drawn_at, expected)
    ren = {s: m.symbols[s.name] for s in (ref_mass.free_symbols | ref_forcing.free_symbols)
           if s.name in m.symbols}  # fmt: skip
    ren[sp.Symbol("phi", real=True)] = m.q[0]
    ren[sp.Symbol("phi_dot", real=True)] = m.qd[0]
    assert sp.simplify(eom.mass[0, 0] - ref_mass.xreplace(ren)) == 0
    assert sp.simplify(sp.expand_trig(eom.rhs[0] - ref_forcing.xreplace(ren))) == 0
    vib = small_vibrations(m, {"m": 3.0, "l": 0.8, "c": 12.0, "g": G})
    inertia = 3.0 * 0.8**2 / 3
    stiff = 12.0 + (3.0 * G * 0.4 if drawn_at == 270 else 0.0)
    assert vib.k2 == pytest.approx(stiff / inertia, rel=1e-12)


# --------------------------------------------------------------------------- screw and rack


def screw_drive() -> dict:
    """A load M hangs from a nut on a vertical screw of pitch p; the screw carries a flywheel
    (disk m_w, R) on a fixed axle.  s: the load's drop."""
    return {
        "parameters": {"M": "kg", "mw": "kg", "R": "m", "p": "m"},
        "coordinates": ["s"],
        "bodies": [
            {"name": "screw", "mass": "mw", "shape": "disk", "radius": "R"},
            {"name": "nut", "mass": "M"},
        ],
        "connections": [
            {"kind": "fixed", "body": "screw", "x": 0, "y": 0},
            {"kind": "slides", "body": "nut", "x": 0, "y": -0.5, "angle": 270, "coordinate": "s"},
            {"kind": "screw", "body": "nut", "turns": "screw", "pitch": "p", "angle": 270},
        ],
    }


def test_screw_drive_hand() -> None:
    """Hand: θ = 2π s/p, T = (M + J (2π/p)²) s'²/2 with J = m_w R²/2, Π = −M g s, so
    s'' = M g / (M + m_w R² 2π²/p²)."""
    m = model(screw_drive())
    big, mw, radius, p = sym(m, "M", "mw", "R", "p")
    (s,) = m.q
    assert sp.simplify(m.poses["screw"][2] - 2 * sp.pi * s / p) == 0
    eom = equations_of_motion(m)
    assert sp.simplify(eom.mass[0, 0] - (big + mw * radius**2 / 2 * (2 * sp.pi / p) ** 2)) == 0
    assert sp.simplify(eom.rhs[0] - big * m.symbols["g"]) == 0


def test_screw_jack_either_coordinate() -> None:
    """A screw jack: a force P at the end of a handle of length r turns a screw of pitch p and
    lifts a load Q: P 2π r = Q p whichever coordinate (the screw's turn or the load's rise)."""
    for coordinate in ("turn", "rise"):
        handle = {"kind": "fixed", "body": "screw", "x": 0, "y": 0}
        load = {"kind": "slides", "body": "load", "x": 0, "y": 0.3, "angle": 90}
        (handle if coordinate == "turn" else load)["coordinate"] = "q"
        scene = StaticScene.model_validate({
            "title": "screw jack",
            "parameters": {"Q": "N", "P": "N", "p": "m", "r": "m"},
            "coordinates": ["q"],
            "vertical": True,
            "bodies": [{"name": "screw", "mass": 0}, {"name": "load", "mass": "Q/g"}],
            "connections": [handle, load,
                            {"kind": "screw", "body": "load", "turns": "screw", "pitch": "p",
                             "angle": 90}],
            "forces": [{"kind": "force", "body": "screw", "magnitude": "P", "angle": 90,
                        "radius": "r", "at": 0}],
        })  # fmt: skip
        values = {"Q": 2.0e4, "p": 0.006, "r": 0.4, "g": G}
        drawn = DrawnModel(scene, (("p", 0.006), ("r", 0.4)))
        eq = solve_equilibrium(drawn, "P", values)
        assert eq.value == pytest.approx(2.0e4 * 0.006 / (2 * math.pi * 0.4), rel=1e-12)


@pytest.mark.parametrize("how", [{"radius": "r"}, {"pitch": "2*pi*r"}])
def test_rack_and_pinion(how: dict) -> None:
    """A pinion (disk m, r) on a fixed axle drives a rack M below it (the right side of +x):
    the pinion's lowest point, and the rack, move +r θ as it turns counter-clockwise; a couple
    M0 on the pinion: (J + M r²) θ'' = M0."""
    m = model({
        "parameters": {"m": "kg", "M": "kg", "r": "m", "M0": "N*m"},
        "coordinates": ["th"],
        "vertical": False,
        "bodies": [{"name": "pinion", "mass": "m", "shape": "disk", "radius": "r"},
                   {"name": "rack", "mass": "M"}],
        "connections": [{"kind": "fixed", "body": "pinion", "coordinate": "th"},
                        {"kind": "slides", "body": "rack", "x": 0, "y": -1, "angle": 0},
                        {"kind": "rack", "body": "rack", "pinion": "pinion", "angle": 0,
                         "side": "right", **how}],
        "forces": [{"kind": "couple", "body": "pinion", "moment": "M0"}],
    })  # fmt: skip
    mass, big, r, m0 = sym(m, "m", "M", "r", "M0")
    (th,) = m.q
    assert sp.simplify(m.poses["rack"][0] - r * th) == 0
    eom = equations_of_motion(m)
    assert sp.simplify(eom.mass[0, 0] - (mass * r**2 / 2 + big * r**2)) == 0
    assert sp.simplify(eom.rhs[0] - m0) == 0


def test_rack_needs_radius_or_pitch() -> None:
    from dynagrade.scene.connections import Rack

    with pytest.raises(ValidationError, match="exactly one of radius, pitch"):
        Rack(body="a", pinion="b", angle=0, side="left")


# --------------------------------------------------------------------------- rotation coordinates


def test_cylinder_unwinding_rotation_coordinate() -> None:
    """Maxwell's wheel: a homogeneous cylinder (m, R) unwinds from a vertical thread fixed
    above it; its rotation φ is the coordinate (the cylinder is on no axle).  Hand: the drop is
    R φ, T = (m R² + m R²/2) φ'²/2, Π = −m g R φ, so φ'' = 2 g/(3 R) (the centre falls at 2g/3)."""
    m = model({
        "parameters": {"m": "kg", "R": "m"},
        "coordinates": ["phi"],
        "bodies": [{"name": "cyl", "mass": "m", "shape": "disk", "radius": "R"}],
        "connections": [
            {"kind": "slides", "body": "cyl", "x": 0, "y": -1, "angle": 270, "rotates": True},
            {"kind": "turn", "body": "cyl", "coordinate": "phi"},
            {"kind": "thread", "name": "t",
             "segments": [{"a": {}, "b": {"body": "cyl", "radius": "R", "side": "left"},
                           "angle": 270}]},
        ],
    })  # fmt: skip
    (radius,) = sym(m, "R")
    eom = equations_of_motion(m)
    acc = sp.simplify(eom.rhs[0] / eom.mass[0, 0])
    assert sp.simplify(acc - 2 * m.symbols["g"] / (3 * radius)) == 0
    assert sp.simplify(m.poses["cyl"][1] - (-1 - radius * m.q[0])) == 0


def test_point_on_a_circle_against_mechanics() -> None:
    """A simple pendulum: a bob m on a circle of radius l about O, drawn hanging (270°), its
    polar angle φ the coordinate.  mechanics: m l² φ'' = −m g l sin φ."""
    m = model({
        "parameters": {"m": "kg", "l": "m"},
        "coordinates": ["phi"],
        "bodies": [{"name": "bob", "mass": "m"}],
        "connections": [{"kind": "circle", "body": "bob", "radius": "l", "angle": 270,
                         "coordinate": "phi", "rotates": False}],
    })  # fmt: skip
    mass, length = sym(m, "m", "l")
    g = m.symbols["g"]
    phi = me.dynamicsymbols("phi")
    frame_n = me.ReferenceFrame("N")
    o = me.Point("O")
    o.set_vel(frame_n, 0)
    bob = o.locatenew("B", length * (sp.sin(phi) * frame_n.x - sp.cos(phi) * frame_n.y))
    bob.set_vel(frame_n, bob.pos_from(o).dt(frame_n))
    particle = me.Particle("bob", bob, mass)
    particle.potential_energy = mass * g * bob.pos_from(o).dot(frame_n.y)
    method = me.LagrangesMethod(me.Lagrangian(frame_n, particle), [phi])
    method.form_lagranges_equations()
    back = {phi.diff(): m.qd[0], phi: m.q[0]}
    eom = equations_of_motion(m)
    assert sp.simplify(eom.mass[0, 0] - method.mass_matrix[0, 0].subs(back)) == 0
    assert sp.simplify(eom.rhs[0] - method.forcing[0].subs(back)) == 0
    vib = small_vibrations(m, {"m": 1.0, "l": 0.5, "g": G})
    assert vib.k2 == pytest.approx(G / 0.5, rel=1e-12)


# --------------------------------------------------------------------------- readable poses


def test_poses_are_simplified() -> None:
    """A slide at 35°: the solver's x = s cos a/(sin² a + cos² a) is printed as s cos a."""
    m = model({
        "parameters": {"m": "kg"},
        "coordinates": ["s"],
        "bodies": [{"name": "1", "mass": "m"}],
        "connections": [{"kind": "slides", "body": "1", "angle": 35, "coordinate": "s"}],
    })  # fmt: skip
    (s,) = m.q
    x, y, _ = m.poses["1"]
    assert x == s * sp.cos(7 * sp.pi / 36)
    assert y == s * sp.sin(7 * sp.pi / 36)
