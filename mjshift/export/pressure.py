"""Resting pressures for the inflatable silicone robots: the paper's thin-walled spherical pressure vessel (Eq. 1).

A simulated voxel of rest size b (edge length, m) is built as an air-filled silicone cube whose resting volume is
set by its internal pressure. The paper (Sec. "The robot", Eq. 1) models a voxel as a thin-walled sphere in free
expansion:

    p = 2 E eps t / r

with eps the linear strain of the voxel, E the Young's modulus of the wall, t its thickness and r its radius. The
printed right-hand side, 2 E eps t0 (1 - delta) / (r0 - eps), subtracts a strain from a length; we use the
dimensionally consistent current geometry instead:

    eps = b / L - 1                       (linear strain against the nominal edge L = 1 cm of the simulation)
    r   = r0 (1 + eps)                    (the sphere grows with the voxel; r0 = half the physical voxel edge)
    t   = t0 (1 - delta),  1 - delta = (1 + eps)^(-2 nu / (1 - nu))

The wall thinning delta follows from the Poisson ratio nu: under equal in-plane strains eps the thickness strain
of a thin wall is -2 nu / (1 - nu) eps (plane stress); integrating it over the stretch gives the power law above,
which is volume-conserving for nu = 0.5 (t r^2 constant) and reduces to delta = 2 nu eps / (1 - nu) for small
strains. Together:

    p(eps) = 2 E (t0 / r0) eps (1 + eps)^-(1 + k),   k = 2 nu / (1 - nu)

This pressure peaks at eps* = 1 / k (0.5, i.e. a 1.5 cm voxel, for nu = 0.5) and falls beyond it: a balloon's
limit point. A voxel designed beyond eps* cannot be held at that size by a pressure setting alone (it snaps
through), so such voxels are flagged ``beyond_peak``. Like Eq. 1, the model uses the uniaxial E eps as the wall
stress; the equibiaxial plane-stress value E eps / (1 - nu) would be twice as large for nu = 0.5.

Every voxel gets one of three build actions (ACTIONS; the files' ``action`` column, the printed counts):

    inflate       larger than nominal (eps > 0): on an inlet (air line), held at its resting pressure
    atmospheric   nominal size: on no inlet, punctured (pierced, open to the air), gauge pressure 0; it rests at L
    deflate       smaller than nominal (eps < 0): no pressure holds a voxel below atmospheric, so it is punctured
                  as well (gauge pressure 0, never negative) and rests at L, not at its designed size

"Punctured" is how the paper built every voxel without an inlet: pierced, so that no pressure difference acts on
its wall. Pressures above the membrane's maximum operating pressure (the paper stayed below 20 kPa) are flagged
``over_max``, never clipped.

All pressures are gauge pressures in Pa; files write kPa and cm (conversion at the edge).
"""

from __future__ import annotations

import csv
from dataclasses import asdict, dataclass, replace
import io
import json
import math
from pathlib import Path

import numpy as np

from mjshift.records.atomic import atomic_write, output_directory
from mjshift.robot import Robot
from mjshift.structure import Structure
from mjshift.units import CM

PSI = 6894.757293168
"""One pound-force per square inch in Pa."""

DRAGON_SKIN_10_MODULUS = 22.0 * PSI
"""Young's modulus used for Dragon Skin 10 silicone, Pa (151.7 kPa).

Smooth-On's technical bulletin for Dragon Skin 10 (Fast, Medium, Slow) gives a 100 % modulus of 22 psi (ASTM D412):
the secant stress at 100 % elongation. Used as a linear E it is the secant value over the strains that matter
here (0 < eps < 1, rest sizes 1 to 2 cm); the low-strain tangent modulus of the cured rubber is somewhat higher.
"""

ATMOSPHERIC_TOLERANCE = 1e-9
"""|eps| below this counts as nominal size: no pressure, no air line."""

ACTIONS = ("inflate", "atmospheric", "deflate")
"""The build actions of a voxel, in the order they are counted (module docstring)."""


def action_meanings(voxel_size: float = CM) -> dict[str, str]:
    """{action: what it means for the build}, for a nominal edge voxel_size (m): the legend that ``mjshift export``
    prints and the JSON files carry."""
    nominal = f"{voxel_size / CM:g} cm"
    return {
        "inflate": f"larger than the nominal {nominal}: on an inlet, held at the pressure given",
        "atmospheric": f"the nominal {nominal}: on no inlet, punctured (pierced, open to the air), resting at "
                       f"{nominal}",
        "deflate": f"designed below {nominal}: no pressure holds it there, so it is punctured too and rests at "
                   f"{nominal}",
    }


def action_legend(voxel_size: float = CM) -> str:
    """The three actions and their meanings on one line."""
    return "; ".join(f"{action} = {meaning}" for action, meaning in action_meanings(voxel_size).items())


def counted(n: int, noun: str) -> str:
    """"1 inlet", "2 inlets"."""
    return f"{n} {noun}{'' if n == 1 else 's'}"


@dataclass(frozen=True)
class Membrane:
    """The wall of a physical voxel: material, thickness and size, and the operating limit.

    Attributes:
      name: label written into the exported files.
      youngs_modulus: E of the wall material, Pa.
      poisson_ratio: nu of the wall material, in [0, 0.5].
      wall_thickness: t0, the uninflated wall thickness, m.
      voxel_edge: physical edge length of an uninflated voxel, m; the sphere's radius is r0 = voxel_edge / 2.
      max_pressure: highest gauge pressure the build may use, Pa.
      source: where the numbers come from, and which of them are assumptions.
    """

    name: str
    youngs_modulus: float
    poisson_ratio: float
    wall_thickness: float
    voxel_edge: float
    max_pressure: float = 20e3
    source: str = ""

    def __post_init__(self):
        for label in ("youngs_modulus", "wall_thickness", "voxel_edge", "max_pressure"):
            value = getattr(self, label)
            if not (math.isfinite(value) and value > 0):
                raise ValueError(f"membrane {self.name!r}: {label} must be positive and finite, got {value}")
        if not 0.0 <= self.poisson_ratio <= 0.5:
            raise ValueError(f"membrane {self.name!r}: poisson_ratio must lie in [0, 0.5], got {self.poisson_ratio}")
        if self.wall_thickness >= self.radius:
            raise ValueError(f"membrane {self.name!r}: wall_thickness {self.wall_thickness:g} m must be smaller than "
                             f"the voxel radius {self.radius:g} m")

    @property
    def radius(self) -> float:
        """r0: radius of the uninflated sphere, m."""
        return 0.5 * self.voxel_edge

    @property
    def thinning_exponent(self) -> float:
        """k = 2 nu / (1 - nu): the wall thickness goes as (1 + eps)^-k."""
        return 2.0 * self.poisson_ratio / (1.0 - self.poisson_ratio)

    @property
    def peak_strain(self) -> float:
        """eps* = 1 / k: the strain of the highest resting pressure (inf when nu = 0: no peak)."""
        k = self.thinning_exponent
        return math.inf if k == 0 else 1.0 / k

    @property
    def peak_pressure(self) -> float:
        """The highest resting pressure any voxel can have, p(eps*), Pa (inf when nu = 0)."""
        if math.isinf(self.peak_strain):
            return math.inf
        return float(vessel_pressure(np.array([self.peak_strain]), self)[0])


_BLUE_SOURCE = (
    "E: Smooth-On Dragon Skin 10 technical bulletin, 100 % modulus 22 psi = 151.7 kPa (secant). "
    "nu = 0.5: cured silicone rubber is nearly incompressible. "
    "Wall thickness 1.0 mm per drip-molded layer and voxel edge 2.5 cm are ASSUMPTIONS: the paper gives "
    "neither (it states only one layer for the blue robot, two for the purple one, and pressures below 20 kPa)."
)

BLUE = Membrane(
    name="blue: Dragon Skin 10, one layer",
    youngs_modulus=DRAGON_SKIN_10_MODULUS,
    poisson_ratio=0.5,
    wall_thickness=1.0e-3,
    voxel_edge=2.5 * CM,
    max_pressure=20e3,
    source=_BLUE_SOURCE,
)
"""The paper's blue robot: single-layer Dragon Skin 10 voxels (peak resting pressure 3.6 kPa at eps = 0.5)."""

PURPLE = replace(
    BLUE,
    name="purple: Dragon Skin 10, two layers",
    wall_thickness=2.0e-3,
    source=_BLUE_SOURCE.replace("1.0 mm per drip-molded layer", "2.0 mm (two drip-molded layers of 1.0 mm)"),
)
"""The paper's purple robot: two layers, twice the wall thickness, so twice the pressure at every strain."""

MEMBRANES = {"blue": BLUE, "purple": PURPLE}
"""The two robots of the paper, by the colour the paper names them with."""


def vessel_pressure(strain: np.ndarray, membrane: Membrane) -> np.ndarray:
    """Resting gauge pressure of an inflated voxel, p = 2 E eps t / r with r = r0 (1 + eps), t = t0 (1 + eps)^-k.

    Args:
      strain: (n,) linear strains eps >= 0 of the voxels, dimensionless.
      membrane: the wall.

    Returns:
      (n,) gauge pressures, Pa.

    Raises:
      ValueError: if any strain is negative (a smaller-than-nominal voxel is punctured, not pressurised) or not
        finite.
    """
    strain = np.asarray(strain, dtype=float)
    if not np.all(np.isfinite(strain)):
        raise ValueError("strain must be finite")
    if np.any(strain < 0):
        raise ValueError(f"strain must be >= 0 for an inflated voxel, got {strain.min():g}: a voxel smaller than "
                         "nominal cannot be held below atmospheric pressure; it is punctured (action 'deflate')")
    k = membrane.thinning_exponent
    scale = 2.0 * membrane.youngs_modulus * membrane.wall_thickness / membrane.radius
    return scale * strain * (1.0 + strain) ** -(1.0 + k)


@dataclass(frozen=True, eq=False)
class PressurePlan:
    """How to set every voxel of one robot: its pressure, what to do with it and which air line feeds it.

    Attributes:
      structure: the voxels' cells; per-voxel arrays are (n_voxels,) in its voxel order.
      membrane: the wall the pressures are computed for.
      voxel_size: nominal simulated edge L the strains refer to, m.
      rest_size: (n_voxels,) designed rest sizes b, m.
      strain: (n_voxels,) eps = b / L - 1.
      pressure: (n_voxels,) resting gauge pressure, Pa; 0 for "atmospheric" and "deflate" voxels.
      action: (n_voxels,) "inflate" (eps > 0), "atmospheric" (nominal size) or "deflate" (eps < 0); the last two
        are punctured (module docstring, ACTIONS).
      inlet: (n_voxels,) air line of each voxel, 1..n_inlets; 0 for voxels without a line.
      over_max: (n_voxels,) pressure above membrane.max_pressure.
      beyond_peak: (n_voxels,) strain beyond membrane.peak_strain: the size is not stable under pressure control.
    """

    structure: Structure
    membrane: Membrane
    voxel_size: float
    rest_size: np.ndarray
    strain: np.ndarray
    pressure: np.ndarray
    action: np.ndarray
    inlet: np.ndarray
    over_max: np.ndarray
    beyond_peak: np.ndarray

    @property
    def n_inlets(self) -> int:
        return int(self.inlet.max(initial=0))

    def inlet_pressures(self) -> list[tuple[int, float, int]]:
        """(inlet, pressure Pa, number of voxels) for each air line."""
        return [(k, float(self.pressure[self.inlet == k][0]), int(np.sum(self.inlet == k)))
                for k in range(1, self.n_inlets + 1)]

    def counts(self) -> dict[str, int]:
        """{action: number of voxels} for each of ACTIONS."""
        return {a: int(np.sum(self.action == a)) for a in ACTIONS}

    def summary(self) -> str:
        """One line: the voxels of each action (ACTIONS; action_legend says what they mean) and the flags."""
        counts = self.counts()
        top = float(self.pressure.max(initial=0.0))
        text = (f"{self.membrane.name}: {counts['inflate']} to inflate (max {top / 1e3:.2f} kPa) on "
                f"{counted(self.n_inlets, 'inlet')}, {counts['atmospheric']} atmospheric, "
                f"{counts['deflate']} to deflate")
        if self.over_max.any():
            text += (f"; {int(self.over_max.sum())} above the {self.membrane.max_pressure / 1e3:g} kPa maximum "
                     "operating pressure")
        if self.beyond_peak.any():
            text += (f"; {int(self.beyond_peak.sum())} beyond the pressure peak at eps = "
                     f"{self.membrane.peak_strain:.3g} (not holdable by pressure alone)")
        return text

    def rows(self) -> list[dict]:
        """One dict per voxel, in voxel order, in file units (cm, kPa)."""
        rows = []
        for i, (x, y, z) in enumerate(self.structure.coords):
            rows.append({
                "voxel": i, "x": int(x), "y": int(y), "z": int(z),
                "rest_size_cm": float(self.rest_size[i] / CM),
                "strain": float(self.strain[i]),
                "pressure_kpa": float(self.pressure[i] / 1e3),
                "action": str(self.action[i]),
                "inlet": int(self.inlet[i]),
                "over_max": bool(self.over_max[i]),
                "beyond_peak": bool(self.beyond_peak[i]),
            })
        return rows


def plan_pressures(robot: Robot, membrane: Membrane, inlet: np.ndarray | None = None,
                   voxel_size: float = CM) -> PressurePlan:
    """The resting pressure and build action of every voxel of a robot's shape.

    Args:
      robot: supplies the structure and the rest sizes b, m (its phases are not used).
      membrane: the wall material and geometry.
      inlet: (n_voxels,) int air line per voxel, 0 for none (e.g. from :mod:`mjshift.export.inlets`). Voxels on
        one line must have the same rest size, since a line holds one pressure, and every inflated voxel needs a
        line. Default: every inflated voxel has its own line, numbered in voxel order.
      voxel_size: the nominal edge L of the simulation, m.

    Raises:
      ValueError: if inlet has the wrong shape or negative values, joins voxels of different sizes on one line,
        or leaves an inflated voxel without a line.
    """
    rest = np.asarray(robot.rest_size, dtype=float)
    strain = rest / voxel_size - 1.0
    inflate = strain > ATMOSPHERIC_TOLERANCE
    deflate = strain < -ATMOSPHERIC_TOLERANCE
    action = np.where(inflate, "inflate", np.where(deflate, "deflate", "atmospheric"))
    pressure = np.zeros(len(rest))
    pressure[inflate] = vessel_pressure(strain[inflate], membrane)
    if inlet is None:
        lines = np.zeros(len(rest), dtype=int)
        lines[inflate] = np.arange(1, int(inflate.sum()) + 1)
    else:
        lines = _checked_inlets(inlet, rest, inflate)
    return PressurePlan(
        structure=robot.structure,
        membrane=membrane,
        voxel_size=voxel_size,
        rest_size=rest,
        strain=strain,
        pressure=pressure,
        action=action,
        inlet=lines,
        over_max=pressure > membrane.max_pressure,
        beyond_peak=inflate & (strain > membrane.peak_strain),
    )


def _checked_inlets(inlet, rest: np.ndarray, inflate: np.ndarray) -> np.ndarray:
    lines = np.asarray(inlet)
    if lines.shape != rest.shape:
        raise ValueError(f"inlet must have shape {rest.shape}, one line per voxel, got {lines.shape}")
    if not np.issubdtype(lines.dtype, np.integer) or np.any(lines < 0):
        raise ValueError("inlet must hold integers >= 0 (0: no air line)")
    lines = lines.astype(int)
    orphan = inflate & (lines == 0)
    if orphan.any():
        i = int(np.flatnonzero(orphan)[0])
        raise ValueError(f"voxel {i} is inflated ({rest[i] / CM:.4g} cm) but has no air line (inlet 0)")
    for k in np.unique(lines[lines > 0]):
        sizes = np.unique(rest[lines == k])
        if len(sizes) > 1:
            raise ValueError(f"inlet {k} joins voxels of different rest sizes ({sizes.min() / CM:.4g} to "
                             f"{sizes.max() / CM:.4g} cm): one line holds one pressure")
        if not inflate[lines == k].all():
            raise ValueError(f"inlet {k} feeds voxels of {sizes[0] / CM:.4g} cm, which is not above nominal")
    return lines


def write_csv(plan: PressurePlan, path: str | Path) -> Path:
    """One row per voxel: voxel, x, y, z, rest_size_cm, strain, pressure_kpa, action, inlet, over_max, beyond_peak."""
    path = Path(path)
    output_directory(path.parent)
    rows = plan.rows()
    f = io.StringIO(newline="")
    writer = csv.DictWriter(f, fieldnames=list(rows[0]))
    writer.writeheader()
    for row in rows:
        writer.writerow({**row, "rest_size_cm": f"{row['rest_size_cm']:.12g}", "strain": f"{row['strain']:.12g}",
                         "pressure_kpa": f"{row['pressure_kpa']:.6g}", "over_max": int(row["over_max"]),
                         "beyond_peak": int(row["beyond_peak"])})
    return atomic_write(path, f.getvalue())


def write_json(plan: PressurePlan, path: str | Path) -> Path:
    """The membrane (with its sources), the model, the summary, what each action means (``actions``), the air
    lines and one record per voxel, in cm and kPa."""
    path = Path(path)
    output_directory(path.parent)
    membrane = plan.membrane
    document = {
        "model": "thin-walled sphere: p = 2 E eps t0 (1+eps)^-(1+k) / r0, k = 2 nu/(1-nu), eps = b/L - 1",
        "membrane": {**asdict(membrane), "peak_strain": _finite_or_none(membrane.peak_strain),
                     "peak_pressure_kpa": _finite_or_none(membrane.peak_pressure / 1e3)},
        "nominal_voxel_size_cm": plan.voxel_size / CM,
        "summary": plan.summary(),
        "actions": action_meanings(plan.voxel_size),
        "inlets": [{"inlet": k, "pressure_kpa": p / 1e3, "n_voxels": n} for k, p, n in plan.inlet_pressures()],
        "voxels": plan.rows(),
    }
    return atomic_write(path, json.dumps(document, indent=1))


def _finite_or_none(value: float) -> float | None:
    return value if math.isfinite(value) else None  # JSON has no infinity
