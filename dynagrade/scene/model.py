"""The façade: a scene (data) becomes a mechanical model T(q, q'), Π(q), Q(q) in sympy.

Frame: x right, y UP; gravity -g along y in a vertical scene.  Parameters stay symbols (numbers
arrive late, as a mapping keyed by the parameter names) so one derivation serves all numbers.
"""

from __future__ import annotations

from collections.abc import Mapping
from dataclasses import dataclass
from functools import cached_property

import sympy as sp
from pydantic import model_validator

from dynagrade import algebra
from dynagrade.algebra import Equation, SolveError
from dynagrade.models import Record
from dynagrade.scene.bodies import Body, central_inertia, pose_symbols
from dynagrade.scene.connections import (
    Attached,
    Carried,
    Connection,
    CrankSlider,
    Gear,
    Joint,
    Rack,
    Rolls,
    Screw,
    Slides,
    Thread,
    relations,
)
from dynagrade.scene.expressions import angle, value
from dynagrade.scene.forces import (
    BrakeShoe,
    Couple,
    Force,
    Friction,
    Push,
    RollingFriction,
    Spring,
    TorsionSpring,
    Viscous,
)

G = sp.Symbol("g", positive=True)


class NotEquilibriumError(ValueError):
    """The drawn configuration is not a position of equilibrium (Π'(0) ≠ 0)."""


class UndeterminedStaticsError(ValueError):
    """Static equilibrium leaves the static extensions of springs open, and they matter."""


class Scene(Record):
    """A planar mechanism: bodies, connections, forces, and its generalized coordinates."""

    title: str
    parameters: dict[str, str]
    coordinates: tuple[str, ...]
    bodies: tuple[Body, ...]
    connections: tuple[Connection, ...]
    forces: tuple[Force, ...] = ()
    vertical: bool = True

    @model_validator(mode="after")
    def _names(self) -> Scene:
        names = [b.name for b in self.bodies]
        if len(set(names)) != len(names):
            raise ValueError("two bodies share a name")
        known = set(names)
        for item in (*self.connections, *self.forces):
            for name in _bodies_named(item):
                if name not in known:
                    raise ValueError(f"{item.kind}: unknown body {name!r}")
        springs = [f.name for f in self.forces if isinstance(f, (Spring, TorsionSpring))]
        if len(set(springs)) != len(springs):
            raise ValueError("two springs share a name")
        joints = {c.body for c in self.connections if isinstance(c, Joint)}
        for b in self.bodies:
            if b.name in joints and str(b.mass).strip() not in ("0", "0.0"):
                raise ValueError(f"joint {b.name}: a joint between springs is massless (mass: 0)")
        for f in self.forces:
            if f.body in joints and not isinstance(f, (Spring, TorsionSpring)):
                raise ValueError(f"joint {f.body}: only springs may act on a massless joint")
        if not 1 <= len(self.coordinates) <= 2:
            raise ValueError("a scene has one or two generalized coordinates")
        return self


def _bodies_named(item: Connection | Force) -> list[str]:
    """Return the body names a connection or force refers to (per type: ``b`` of a viscous
    force is a coefficient, ``a``/``b`` of a gear are bodies, thread ends name theirs)."""
    if isinstance(item, Thread):
        return [e.body for seg in item.segments for e in (seg.a, seg.b) if e.body is not None]
    if isinstance(item, Gear):
        return [item.a, item.b] + ([item.carrier] if item.carrier else [])
    if isinstance(item, Carried):
        return [item.body, item.carrier]
    if isinstance(item, Attached):
        return [item.body, item.to]
    if isinstance(item, CrankSlider):
        return [n for n in (item.crank, item.slider, item.rod) if n is not None]
    if isinstance(item, (Spring, Viscous, TorsionSpring)):
        return [item.body] + ([item.to] if item.to is not None else [])
    if isinstance(item, Screw):
        return [item.body, item.turns]
    if isinstance(item, Rack):
        return [item.body, item.pinion]
    if isinstance(item, (Slides, Rolls)):
        return [item.body] + ([item.carrier] if item.carrier is not None else [])
    return [item.body]


@dataclass(frozen=True)
class Model:
    """The kinematics and energies of a scene, derived once in symbols."""

    scene: Scene

    @cached_property
    def symbols(self) -> dict[str, sp.Symbol]:
        """Return the parameter symbols by name (and g)."""
        out = {name: sp.Symbol(name, positive=True) for name in self.scene.parameters}
        out["g"] = G
        return out

    @cached_property
    def q(self) -> tuple[sp.Symbol, ...]:
        """Return the generalized coordinates."""
        return tuple(sp.Symbol(c, real=True) for c in self.scene.coordinates)

    @cached_property
    def qd(self) -> tuple[sp.Symbol, ...]:
        """Return the generalized velocities (``<q>_dot``)."""
        return tuple(sp.Symbol(f"{c}_dot", real=True) for c in self.scene.coordinates)

    @cached_property
    def joints(self) -> tuple[sp.Symbol, ...]:
        """Return the travels ``u_<body>`` of the massless joints (no coordinates: see
        :attr:`joint_laws`)."""
        return tuple(c.travel() for c in self.scene.connections if isinstance(c, Joint))

    @cached_property
    def poses(self) -> dict[str, tuple[sp.Expr, sp.Expr, sp.Expr]]:
        """Return every body's pose (x, y, theta) as a function of q: derived from the
        connections by the block-triangular solver (massless joints placed by
        :attr:`joint_laws`); a body they leave free is an error."""
        if not self.joints:
            return self.linked_poses
        laws = self.joint_laws
        return {n: tuple(_tidy(c.xreplace(laws)) for c in pose)  # type: ignore[misc]
                for n, pose in self.linked_poses.items()}  # fmt: skip

    @cached_property
    def linked_poses(self) -> dict[str, tuple[sp.Expr, sp.Expr, sp.Expr]]:
        """Return the poses the connections give, in q and the joints' travels."""
        reference: dict[str, tuple[sp.Expr, sp.Expr]] = {}
        eqs: list[Equation] = []
        for k, conn in enumerate(self.scene.connections):
            eqs.extend(relations(conn, self.symbols, reference, k))
        eqs = [Equation(f"K{i}:{e.name}", e.text, e.residual) for i, e in enumerate(eqs)]
        wanted = [s for b in self.scene.bodies for s in pose_symbols(b.name)]
        # Parameters, coordinates and joint travels are known symbols; every pose is to be found.
        given: dict[sp.Symbol, sp.Expr] = {q: q for q in (*self.q, *self.joints)}
        given.update({p: p for p in self.symbols.values()})
        where = f"scene {self.scene.title!r}"
        try:
            plan = algebra.plan(eqs, given, wanted, where=where)
        except SolveError as exc:
            message = str(exc).replace("too few givens: ", "")
            raise SolveError(
                message.replace(
                    "cannot be determined from them", "are left free by the connections"
                )
            ) from exc
        solved: dict[sp.Symbol, sp.Expr] = {}
        for block in plan.blocks:
            residuals = [eq.residual.subs(solved) for eq in block.equations]
            # sin/cos of numbers as opaque symbols: solve would expand cos(7π/36) into radicals.
            trig = {t: sp.Dummy() for r in residuals for t in r.atoms(sp.sin, sp.cos)
                    if not t.free_symbols}  # fmt: skip
            back = {d: t for t, d in trig.items()}
            residuals = [r.xreplace(trig) for r in residuals]
            roots = [{k: v.xreplace(back) for k, v in root.items()}
                     for root in sp.solve(residuals, list(block.unknowns), dict=True)]  # fmt: skip
            if len(roots) != 1:
                raise SolveError(f"{where}: the connections fix {block.unknowns} "
                                 f"{'ambiguously' if roots else 'inconsistently'}")  # fmt: skip
            solved.update({k: _tidy(v) for k, v in roots[0].items()})
        return {b.name: tuple(solved[s] for s in pose_symbols(b.name)) for b in self.scene.bodies}  # type: ignore[misc]

    @cached_property
    def joint_laws(self) -> dict[sp.Symbol, sp.Expr]:
        """Return each massless joint's travel u(q): the springs on it balance at every instant,
        ∂Π/∂u = Σ c_i (f_i + λ_i) ∂λ_i/∂u = 0.  With the joint in equilibrium in the drawing
        (Σ c_i f_i ∂λ_i/∂u = 0, part of :meth:`static_extensions`) and λ linear in u (straight
        springs on a joint moving straight) the pre-loads drop out: Σ c_i λ_i ∂λ_i/∂u = 0."""
        where = f"scene {self.scene.title!r}"
        eqs = []
        for u in self.joints:
            terms = sp.Integer(0)
            for element in self.elastic:
                lam = self.linked_extensions[element.name]
                if sp.diff(lam, u, 2) != 0:
                    raise ValueError(f"{where}: spring {element.name!r} is not straight along "
                                     f"the line of joint {u.name[2:]}")  # fmt: skip
                c = value(element.c, self.symbols, f"spring {element.name!r}: c")
                terms += c * lam * sp.diff(lam, u)
            eqs.append(sp.expand(terms))
        roots = sp.solve(eqs, list(self.joints), dict=True)
        if len(roots) != 1 or set(roots[0]) != set(self.joints):
            raise ValueError(f"{where}: the springs do not hold the joint(s) "
                             f"{', '.join(u.name[2:] for u in self.joints)} in place")  # fmt: skip
        return {u: sp.simplify(e) for u, e in roots[0].items()}

    @cached_property
    def inertia(self) -> dict[str, tuple[sp.Expr, sp.Expr]]:
        """Return (mass, central moment of inertia) of each body."""
        return {b.name: central_inertia(b, self.symbols) for b in self.scene.bodies}

    def jacobian(self, body: str) -> sp.Matrix:
        """Return d(x, y, theta)/dq of a body (3 x n)."""
        return sp.Matrix(self.poses[body]).jacobian(sp.Matrix(self.q))

    @cached_property
    def mass_matrix(self) -> sp.Matrix:
        """Return M(q) with T = q'^T M q' / 2."""
        n = len(self.q)
        out = sp.zeros(n, n)
        for name, (m, j) in self.inertia.items():
            jac = self.jacobian(name)
            out += m * (jac[0:2, :].T * jac[0:2, :]) + j * (jac[2, :].T * jac[2, :])
        return out

    @cached_property
    def potential(self) -> sp.Expr:
        """Return Π(q): gravity (zero in a horizontal scene) and the springs, whose static
        extensions are given or follow from equilibrium (:meth:`static_extensions`)."""
        if not self.elastic:
            return self.gravity_potential
        return self.potential_with(self.static_extensions)

    @cached_property
    def gravity_potential(self) -> sp.Expr:
        """Return Π(q) of gravity alone (zero in a horizontal scene)."""
        return self._gravity(self.poses)

    def _gravity(self, poses: Mapping[str, tuple[sp.Expr, sp.Expr, sp.Expr]]) -> sp.Expr:
        if not self.scene.vertical:
            return sp.Integer(0)
        return sum((m * G * poses[n][1] for n, (m, _) in self.inertia.items()), sp.Integer(0))

    # ----------------------------------------------------------------------- springs

    @cached_property
    def springs(self) -> tuple[Spring, ...]:
        """Return the scene's linear springs."""
        return tuple(f for f in self.scene.forces if isinstance(f, Spring))

    @cached_property
    def elastic(self) -> tuple[Spring | TorsionSpring, ...]:
        """Return the conservative force elements besides gravity: linear and torsion springs."""
        return tuple(f for f in self.scene.forces if isinstance(f, (Spring, TorsionSpring)))

    @cached_property
    def static_symbols(self) -> dict[str, sp.Symbol]:
        """Return the symbol ``f_st_<name>`` of each spring's static extension, by spring name."""
        return {s.name: sp.Symbol(f"f_st_{s.name}", real=True) for s in self.elastic}

    def _point(
        self,
        body: str,
        radius: str | float | None,
        at: str | float,
        where: str,
        poses: Mapping[str, tuple[sp.Expr, sp.Expr, sp.Expr]] | None = None,
    ) -> tuple[sp.Expr, sp.Expr]:
        """Return the position (x, y) of a point of ``body`` (its centre, or a point at
        ``radius`` from it at ``at`` degrees in the drawn configuration, turning with it)."""
        x, y, th = (poses or self.poses)[body]
        if radius is None:
            return x, y
        rho = value(radius, self.symbols, where)
        a = angle(at, self.symbols, where) + th
        return x + rho * sp.cos(a), y + rho * sp.sin(a)

    @cached_property
    def spring_extensions(self) -> dict[str, sp.Expr]:
        """Return λ(q) of each spring: its extension from the drawn configuration, exact along
        its fixed direction e (the spring does not turn): (ΔP_body - ΔP_to)·e; of a torsion
        spring its twist Δθ_body − Δθ_to (rad)."""
        if not self.joints:
            return self.linked_extensions
        laws = self.joint_laws
        return {n: sp.expand(e.xreplace(laws)) for n, e in self.linked_extensions.items()}

    @cached_property
    def linked_extensions(self) -> dict[str, sp.Expr]:
        """Return λ of each spring in q and the joints' travels (:attr:`linked_poses`)."""
        zero = {q: 0 for q in (*self.q, *self.joints)}
        # Without joints these are the poses (a DrawnModel's are its own, first-order ones).
        poses = self.linked_poses if self.joints else self.poses
        out = {}
        for k, spring in enumerate(self.elastic):
            if isinstance(spring, TorsionSpring):
                lam = poses[spring.body][2] - poses[spring.body][2].subs(zero)
                if spring.to is not None:
                    lam -= poses[spring.to][2] - poses[spring.to][2].subs(zero)
                out[spring.name] = sp.expand(lam)
                continue
            where = f"spring {spring.name!r} (spring {k + 1})"
            a = angle(spring.angle, self.symbols, where)
            ex, ey = sp.cos(a), sp.sin(a)
            px, py = self._point(spring.body, spring.radius, spring.at, where, poses)
            lam = (px - px.subs(zero)) * ex + (py - py.subs(zero)) * ey
            if spring.to is not None:
                tx, ty = self._point(spring.to, spring.to_radius, spring.to_angle, where, poses)
                lam -= (tx - tx.subs(zero)) * ex + (ty - ty.subs(zero)) * ey
            out[spring.name] = lam
        return out

    def potential_with(
        self, statics: Mapping[str, sp.Expr | float], *, linked: bool = False
    ) -> sp.Expr:
        """Return Π(q) of gravity and the springs for given static extensions (by spring name):
        Σ c ((f_st + λ)² - f_st²) / 2, so that the springs add nothing at q = 0; ``linked``: in
        q and the joints' travels (before :attr:`joint_laws`)."""
        missing = [s.name for s in self.elastic if s.name not in statics]
        if missing:
            raise ValueError(f"no static extension for spring(s): {', '.join(missing)}")
        unknown = set(statics) - {s.name for s in self.elastic}
        if unknown:
            raise ValueError(f"unknown spring(s): {', '.join(sorted(unknown))}")
        if linked and self.joints:
            out = self._gravity(self.linked_poses)
            extensions = self.linked_extensions
        else:
            out, extensions = self.gravity_potential, self.spring_extensions
        for spring in self.elastic:
            c = value(spring.c, self.symbols, f"spring {spring.name!r}: c")
            f, lam = sp.sympify(statics[spring.name]), extensions[spring.name]
            out += c * ((f + lam) ** 2 - f**2) / 2
        return out

    @cached_property
    def static_extensions(self) -> dict[str, sp.Expr]:
        """Return the static extension f_st of every spring (symbols of the parameters).

        A spring's ``static_extension`` is taken as given.  The others follow from the static
        equilibrium of the drawn configuration, ∂Π/∂q_j = 0 at q = 0: linear equations
        Σ_i c_i f_i ∂λ_i/∂q_j(0) = -(the rest of ∂Π/∂q_j(0)).

        * One spring (or the equations fix them all): the unique solution.
        * No solution: :class:`NotEquilibriumError` (the drawn position cannot be a rest).
        * Several solutions (several springs share the load, or a spring does not work at first
          order, ∂λ/∂q(0) = 0): the split changes Π''(0) only through Σ c_i f_i ∂²λ_i/∂q²(0).
          If that does not depend on the split (every open direction has λ_i'' = 0: straight
          springs on points moving straight at q = 0), the rule is the split of least stored
          energy Σ c_i f_i², i.e. (1-DOF) f_i ∝ ∂λ_i/∂q(0): the springs stretched as if the
          system had sagged to the drawn position from an unstressed state, and f = 0 for a
          spring that does not work at first order.  If it does depend on the split,
          :class:`UndeterminedStaticsError`: give ``static_extension`` for all but one of them.
        """
        given = {
            s.name: value(s.static_extension, self.symbols, f"spring {s.name!r}: static_extension")
            for s in self.elastic
            if s.static_extension is not None
        }
        open_ = [s.name for s in self.elastic if s.static_extension is None]
        if not open_:
            return given
        fs = [self.static_symbols[n] for n in open_]
        trial = {**given, **dict(zip(open_, fs, strict=True))}
        pot = self.potential_with(trial)
        zero = {q: 0 for q in self.q}
        eqs = [sp.expand(sp.diff(pot, q).subs(zero)) for q in self.q]
        if self.joints:
            # A massless joint is in equilibrium too: the springs on it balance in the drawing.
            raw = self.potential_with(trial, linked=True)
            rest = {v: 0 for v in (*self.q, *self.joints)}
            eqs += [sp.expand(sp.diff(raw, u).subs(rest)) for u in self.joints]
        solutions = sp.linsolve(eqs, fs)
        if not solutions:
            raise NotEquilibriumError(
                f"scene {self.scene.title!r}: the drawn position is not an equilibrium: no static "
                f"extension of spring(s) {', '.join(open_)} balances it"
            )
        (general,) = solutions
        roots = dict(zip(fs, general, strict=True))
        free = sorted(set().union(*(sp.sympify(e).free_symbols for e in general)) & set(fs),
                      key=str)  # fmt: skip
        if free:
            hessian = sp.hessian(pot, self.q).subs(zero).subs(roots)
            matters = [f for f in free if any(sp.simplify(sp.diff(h, f)) != 0 for h in hessian)]
            if matters:
                names = [n for n, f in zip(open_, fs, strict=True) if f in matters]
                raise UndeterminedStaticsError(
                    f"scene {self.scene.title!r}: equilibrium does not fix how the static "
                    f"load is shared by spring(s) {', '.join(open_)}, and the stiffness at rest "
                    f"depends on it (springs {', '.join(names)} move on a curve): give "
                    "static_extension for all but one of them"
                )
            cs = {s.name: value(s.c, self.symbols, f"spring {s.name!r}: c") for s in self.elastic}
            energy = sum((cs[n] * roots[f] ** 2 for n, f in zip(open_, fs, strict=True)),
                         sp.Integer(0))  # fmt: skip
            (best,) = sp.solve([sp.diff(energy, f) for f in free], free, dict=True)
            roots = {f: sp.sympify(e).subs(best) for f, e in roots.items()}
        return {**given, **{n: sp.simplify(roots[f]) for n, f in zip(open_, fs, strict=True)}}

    def generalized_forces(
        self,
        direction: tuple[int, ...] | str | None = None,
        only: frozenset[str] | None = None,
    ) -> list[sp.Expr]:
        """Return the non-conservative generalized forces for motion with q' along ``direction``.

        Friction and rolling resistance oppose the velocity they act on; its sign follows from
        ``direction`` (1-DOF: +1 means q increasing), so the result is exact while the sign of
        each body's motion does not change along the way (``Abs`` keeps it right when it does).
        ``direction="state"`` keeps the true law ``sign(v)`` in the generalized velocities
        (2-DOF: the sense of sliding is a property of the state, fixed later from the start).
        ``only`` restricts the sum to the forces on the named bodies (cutting a thread).
        """
        if direction == "state":
            qd = sp.Matrix(self.qd)
        else:
            qd = sp.Matrix(direction or (1,) * len(self.q))
        out = [sp.Integer(0)] * len(self.q)
        for k, force in enumerate(self.scene.forces):
            if only is not None and force.body not in only:
                continue
            if isinstance(force, (Spring, TorsionSpring)):
                continue  # conservative: in the potential
            where = f"force {k + 1} ({force.kind})"
            jac = self.jacobian(force.body)
            m = self.inertia[force.body][0]
            if isinstance(force, Push):
                ex, ey = (
                    sp.cos(angle(force.angle, self.symbols, where)),
                    sp.sin(angle(force.angle, self.symbols, where)),
                )
                if force.radius is not None:
                    point = self._point(force.body, force.radius, force.at, where)
                    jac = sp.Matrix([*point, 0]).jacobian(sp.Matrix(self.q))
                gen = sp.Matrix([[ex, ey, 0]]) * value(force.magnitude, self.symbols, where) * jac
            elif isinstance(force, Couple):
                gen = value(force.moment, self.symbols, where) * jac[2, :]
            elif isinstance(force, Viscous):
                b = value(force.b, self.symbols, where)
                if force.to is not None:
                    jac = jac - self.jacobian(force.to)  # relative velocity; "to" feels −R
                gen = -b * (jac[0:2, :].T * jac[0:2, :] * sp.Matrix(self.qd)).T
            else:
                gen = self._resistance(force, jac, m, qd, where)
            out = [o + g for o, g in zip(out, list(gen), strict=True)]
        return out

    def _resistance(self, force, jac, m, qd, where):  # type: ignore[no-untyped-def]
        """Friction-like forces: magnitude against the sign of the velocity they act on."""
        if isinstance(force, BrakeShoe):
            torque = value(force.f, self.symbols, where) * value(force.press, self.symbols, where) \
                * value(force.radius, self.symbols, where)  # fmt: skip
            rate = jac[2, :]
            return -torque * sp.sign((rate * qd)[0]) * rate
        line = self._line_angle(force.body, where)
        normal = (value(force.normal, self.symbols, where) if force.normal is not None
                  else m * G * sp.Abs(sp.cos(line)))  # fmt: skip
        if isinstance(force, Friction):
            ex, ey = sp.cos(line), sp.sin(line)
            carrier = self._line_carrier(force.body)
            if carrier is not None:
                # Sliding on a moving body: the rate is the relative one, the carrier feels -F.
                if self.poses[carrier][2] != 0:
                    raise ValueError(f"{where}: friction on a turning carrier is not modelled")
                jac = jac - self.jacobian(carrier)
            rate = sp.Matrix([[ex, ey, 0]]) * jac
            return -value(force.f, self.symbols, where) * normal * sp.sign((rate * qd)[0]) * rate
        assert isinstance(force, RollingFriction)
        rate = jac[2, :]
        return -value(force.delta, self.symbols, where) * normal * sp.sign((rate * qd)[0]) * rate

    def _line_carrier(self, body: str) -> str | None:
        """Return the body that carries ``body``'s line (``carrier``), or None for a fixed line."""
        for conn in self.scene.connections:
            if isinstance(conn, (Slides, Rolls)) and conn.body == body:
                return conn.carrier
        return None

    def _line_angle(self, body: str, where: str) -> sp.Expr:
        for conn in self.scene.connections:
            if isinstance(conn, (Slides, Rolls)) and conn.body == body:
                return angle(conn.angle, self.symbols, where)
        raise ValueError(f"{where}: body {body} does not move along a line; give normal explicitly")


def _tidy(expr: sp.Expr) -> sp.Expr:
    """Return a pose as a textbook writes it: the solver's ``x cos a/(sin² a + cos² a)``
    becomes ``x cos a`` (every sin² a + cos² a of one argument replaced by 1, nothing else)."""
    args = {f.args[0] for f in expr.atoms(sp.sin)} & {f.args[0] for f in expr.atoms(sp.cos)}
    for a in args:
        expr = expr.subs(sp.sin(a) ** 2 + sp.cos(a) ** 2, 1)
    return expr


def numeric(expr: sp.Expr, values: Mapping[str, float], model: Model) -> sp.Expr:
    """Substitute parameter values (by name) into an expression; unknown names are errors."""
    unknown = set(values) - set(model.symbols)
    if unknown:
        raise ValueError(f"unknown parameter(s): {', '.join(sorted(unknown))}")
    states = {str(q) for q in (*model.q, *model.qd)}
    missing = {str(s) for s in expr.free_symbols} - set(values) - states
    if missing:
        raise ValueError(f"missing parameter value(s): {', '.join(sorted(missing))}")
    return expr.subs({model.symbols[k]: v for k, v in values.items()})


def thread_misalignments(
    model: Model, values: Mapping[str, float], tol_deg: float = 0.5
) -> list[str]:
    """Say which thread segments do not run in their declared direction in the drawn state.

    The relations use the declared direction; the figure joins the actual tangent points. Both
    must agree, or the student would solve a different mechanism from the one graded.
    """
    import math

    from dynagrade.scene.connections import Thread

    subs = {model.symbols[k]: v for k, v in values.items() if k in model.symbols}
    subs |= {q: 0 for q in model.q}
    problems = []
    for conn in model.scene.connections:
        if not isinstance(conn, Thread):
            continue
        for j, seg in enumerate(conn.segments):
            where = f"thread {conn.name}, segment {j + 1}"
            ang = float(angle(seg.angle, model.symbols, where).subs(subs))
            e = (math.cos(ang), math.sin(ang))
            ends: list[tuple[float, float] | None] = []
            for end in (seg.a, seg.b):
                if end.body is None:
                    ends.append(None)
                    continue
                x, y, _ = (float(c.subs(subs)) for c in model.poses[end.body])
                if end.radius is not None:
                    r = float(value(end.radius, model.symbols, where).subs(subs))
                    n = (-e[1], e[0]) if end.side == "left" else (e[1], -e[0])
                    x, y = x + r * n[0], y + r * n[1]
                ends.append((x, y))
            if None in ends:
                continue
            (xa, ya), (xb, yb) = ends  # type: ignore[misc]
            length = math.hypot(xb - xa, yb - ya)
            if length < 1e-9:
                continue  # ends coincide (a rigid joint drawn as one point)
            along = ((xb - xa) * e[0] + (yb - ya) * e[1]) / length
            off = math.degrees(math.acos(max(-1.0, min(1.0, along))))
            if off > tol_deg:
                problems.append(f"{where} is declared at {math.degrees(ang):.1f}° but runs at "
                                f"{math.degrees(math.atan2(yb - ya, xb - xa)):.1f}° in the drawing")  # fmt: skip
    return problems
