"""VoxCAD / Voxelyze interop: write any robot as the .vxa file the original code writes, and read one back.

The writer follows the original ``read_write_voxelyze.py`` (reference-spec sections 3-5): the same sections, tags
and constants (Euler integration, damping ratios, collisions, stop condition 2 at the simulated duration,
InitCmTime, MinTempFact, gravity and floor, the thermal drive TempBase 25 / TempAmp / TempPeriod, the nine-material
palette with the robot in material 9 "Base"), and the structure as one ``<Layer>`` per z (x fastest, then y):
``<Data>`` as a comma-free string of material ids (0 for empty), ``<PhaseOffset>`` and ``<InitialVoxelSize>`` as
``value, `` lists. Numbers are written as Python 2's ``str(float)`` (12 significant digits), as the original did.

Mapping between a :class:`~mjshift.robot.Robot` with its :class:`~mjshift.physics.Physics` and the file:

- phase phi_i (cycles) is PhaseOffset directly.
- rest size b_i: Voxelyze sets b = max(MinTempFact, 1 + GrowthAmplitude * s) * L from the InitialVoxelSize s.
  A robot whose voxels are all nominal (b = L) is written as the pretraining scripts wrote it: GrowthAmplitude 0
  and no InitialVoxelSize; any other robot as the shapeshifting scripts did: GrowthAmplitude 1 and s = b / L - 1.
  (With GrowthAmplitude 1 Voxelyze damps the drive by min(1, b / L), which is mjshift's drive damping.)
- drive amplitude A = CTE * (TempAmp - TempBase) * L with CTE 0.01; frequency = 1 / TempPeriod.
- shape growth: Voxelyze grows shapes over InitCmTime / 2 and starts the drive at InitCmTime.

Reading starts from a base Physics (default PRETRAIN) and replaces every field the file carries: voxel_size,
gravity, duration, the material (E, density, Poisson ratio, friction of the robot's material), the damping ratios,
the actuation (frequency, amplitude, growth_time, start_time, min_scale) and beam.dt_frac. The MuJoCo lattice
settings are not in the file and stay those of the base. Files that mjshift cannot represent (another integrator or
stop condition, no floor, a sloped floor, several materials, GrowthAmplitude other than 0 or 1, compressed
structure data) are refused with a VxaError that names the tag.

The one reader and writer of .vxa files: `mjshift export` writes designs with it and reads designs from it.
"""

from __future__ import annotations

from dataclasses import dataclass, replace
import math
from pathlib import Path
from typing import Callable
from xml.etree import ElementTree
from xml.sax.saxutils import escape

import numpy as np

from mjshift.errors import ConfigurationError
from mjshift.physics import PRETRAIN, Damping, Physics, check_runnable
from mjshift.records.atomic import atomic_write, read_file
from mjshift.robot import Robot
from mjshift.structure import Structure
from mjshift.errors import MjshiftError

CTE = 0.01
"""Coefficient of thermal expansion written for the active materials, 1/degree C (the original's value)."""
TEMP_BASE = 25.0
"""Base temperature of the thermal drive, degrees C; TempAmp is written as TEMP_BASE + drive amplitude in degrees."""
ROBOT_MATERIAL = 9
"""Palette id of the robot's material ("Base")."""
VOXELYZE_MAX_SCALE = 3.0
"""Voxelyze's hard-coded upper bound on a voxel's scale, in units of L."""


class VxaError(MjshiftError, ValueError):
    """A .vxa file that cannot be read into a robot, or a robot or physics that a .vxa file cannot carry."""


@dataclass(frozen=True)
class VxaDesign:
    """What a .vxa file holds: the robot and the physics it is simulated with."""

    robot: Robot
    physics: Physics


def py2_str(value: float) -> str:
    """Python 2's ``str(float)``: 12 significant digits, and a trailing ".0" on integral values (10000000.0)."""
    text = format(float(value), ".12g")
    return text + ".0" if text.lstrip("-").isdigit() else text


# ----------------------------------------------------------------------------------------------------- writing

class _Cdata(str):
    """Text written verbatim inside <![CDATA[...]]>."""


def _render(node: tuple, depth: int, out: list[str]) -> None:
    """Appends the lines of one (tag, content) node; content is text, _Cdata, a list of nodes, or None (empty)."""
    tag, content = node
    name = tag.split()[0]
    pad = "  " * depth
    if content is None:
        out.append(f"{pad}<{tag}/>")
    elif isinstance(content, list):
        out.append(f"{pad}<{tag}>")
        for child in content:
            _render(child, depth + 1, out)
        out.append(f"{pad}</{name}>")
    elif isinstance(content, _Cdata):
        out.append(f"{pad}<{tag}><![CDATA[{content}]]></{name}>")
    else:
        out.append(f"{pad}<{tag}>{escape(content)}</{name}>")


def _palette(physics: Physics) -> list[tuple]:
    """The original's nine materials; only material 9 (the robot's) takes its values from physics."""
    material = physics.material
    muscle = py2_str(material.youngs_modulus)
    soft, hard = py2_str(5e6), py2_str(5e8)
    cte = py2_str(CTE)
    table = [  # id, name, (r, g, b), Elastic_Mod, CTE
        (1, "Passive_Soft", ("0", "1", "1"), soft, "0"),
        (2, "Passive_Hard", ("0", "0", "1"), hard, "0"),
        (3, "Active_+", ("1", "0", "0"), muscle, cte),
        (4, "Active_-", ("0", "1", "0"), muscle, py2_str(-CTE)),
        (5, "Obstacle", ("1", "0.784", "0"), "5e+007", "0"),
        (6, "Head_Active_+", ("1", "1", "0"), soft, cte),
        (7, "TouchSensor", ("0", "1", "0"), muscle, cte),
        (8, "Filler", ("1", "1", "0"), muscle, cte),
        (ROBOT_MATERIAL, "Base", ("1", "0.078", "0.576"), muscle, cte),
    ]
    nodes = []
    for number, name, (red, green, blue), modulus, expansion in table:
        robot = number == ROBOT_MATERIAL
        nodes.append((f'Material ID="{number}"', [
            ("MatType", "0"),
            ("Name", name),
            ("Display", [("Red", red), ("Green", green), ("Blue", blue), ("Alpha", "1")]),
            ("Mechanical", [
                ("MatModel", "0"),
                ("Elastic_Mod", modulus),
                ("Plastic_Mod", "0"),
                ("Yield_Stress", "0"),
                ("FailModel", "0"),
                ("Fail_Stress", "0"),
                ("Fail_Strain", "0"),
                ("Density", py2_str(material.density)),
                ("Poissons_Ratio", py2_str(material.poisson_ratio) if robot else "0.35"),
                ("CTE", expansion),
                ("uStatic", py2_str(material.friction_static) if robot else "1"),
                ("uDynamic", py2_str(material.friction_dynamic) if robot else "0.5"),
            ]),
        ]))
    return nodes


def _layers(shape: tuple[int, int, int], cell: Callable[[int, int, int], str], separator: str) -> list[tuple]:
    """One <Layer> per z, its cells x fastest then y, each written as cell(x, y, z) + separator."""
    nx, ny, nz = shape
    return [("Layer", _Cdata("".join(cell(x, y, z) + separator for y in range(ny) for x in range(nx))))
            for z in range(nz)]


def _field_layers(structure: Structure, values: np.ndarray) -> list[tuple]:
    """A per-voxel float field: Python 2 str(float) at voxels, the integer 0 at empty cells (as the original)."""
    field = structure.to_grid(values)
    occupied = structure.occupied
    return _layers(structure.shape, lambda x, y, z: py2_str(field[x, y, z]) if occupied[x, y, z] else "0", ", ")


def _check_writable(robot: Robot, physics: Physics) -> None:
    act = physics.actuation
    if not math.isclose(act.growth_time, 0.5 * act.start_time, rel_tol=1e-12):
        raise VxaError(f"Voxelyze grows shapes over InitCmTime / 2, but physics has growth_time {act.growth_time:g} s "
                       f"and start_time (InitCmTime) {act.start_time:g} s")
    if act.max_scale != VOXELYZE_MAX_SCALE:
        raise VxaError(f"Voxelyze caps voxel scales at {VOXELYZE_MAX_SCALE:g} L, but physics has max_scale "
                       f"{act.max_scale:g}")
    floor = act.min_scale * physics.voxel_size
    if np.any(robot.rest_size < floor):
        i = int(np.argmin(robot.rest_size))
        raise VxaError(f"voxel {i} has rest size {robot.rest_size[i]:g} m, below MinTempFact * L = {floor:g} m: "
                       "Voxelyze would clamp it")


def vxa_text(robot: Robot, physics: Physics, fitness_file: str = "softbotsOutput.xml") -> str:
    """The .vxa document for a robot, as the original code writes it.

    Args:
      robot: structure (written as material 9), rest sizes and phase offsets.
      physics: the values written to the Simulator, Environment and palette sections.
      fitness_file: where Voxelyze writes its result (<normAbsoluteDisplacement>).

    Raises:
      VxaError: if the physics or robot use something Voxelyze cannot express (see _check_writable).
    """
    _check_writable(robot, physics)
    L = physics.voxel_size
    act = physics.actuation
    damping = physics.damping
    nominal = bool(np.all(robot.rest_size == L))
    structure = robot.structure
    nx, ny, nz = structure.shape

    simulator = [
        ("Integration", [("Integrator", "0"), ("DtFrac", py2_str(physics.beam.dt_frac))]),
        ("Damping", [("BondDampingZ", py2_str(damping.bond)), ("ColDampingZ", py2_str(damping.collision)),
                     ("SlowDampingZ", py2_str(damping.global_))]),
        ("Collisions", [("SelfColEnabled", "1"), ("ColSystem", "3"), ("CollisionHorizon", "2")]),
        ("Features", [("FluidDampEnabled", "0"), ("PoissonKickBackEnabled", "0"), ("EnforceLatticeEnabled", "0")]),
        ("SurfMesh", [("CMesh", [("DrawSmooth", "1"), ("Vertices", None), ("Facets", None), ("Lines", None)])]),
        ("StopCondition", [("StopConditionType", "2"), ("StopConditionValue", py2_str(physics.duration)),
                           ("InitCmTime", py2_str(act.start_time)), ("ActuationStartTime", "0")]),
        ("EquilibriumMode", [("EquilibriumModeEnabled", "0")]),
        ("GA", [("WriteFitnessFile", "1"), ("FitnessFileName", fitness_file),
                ("QhullTmpFile", "qhullInput.txt"), ("CurvaturesTmpFile", "curvatures.txt")]),
        ("MinTempFact", py2_str(act.min_scale)),
        ("MaxTempFactChange", py2_str(1e-5)),
        ("DampEvolvedStiffness", "1"),
        ("MaxStiffnessChange", "10000"),
        ("MinElasticMod", py2_str(5e6)),
        ("MaxElasticMod", py2_str(5e8)),
        ("ErrorThreshold", "0"),
        ("ThresholdTime", "0"),
        ("MaxKP", "0"),
        ("MaxKI", "0"),
        ("MaxANTIWINDUP", "0"),
    ]
    environment = [
        ("Fixed_Regions", [("NumFixed", "0")]),
        ("Forced_Regions", [("NumForced", "0")]),
        ("Gravity", [("GravEnabled", "1"), ("GravAcc", py2_str(-physics.gravity)), ("FloorEnabled", "1"),
                     ("FloorSlope", "0.0")]),
        ("Thermal", [("TempEnabled", "1"), ("TempAmp", py2_str(TEMP_BASE + act.amplitude / (CTE * L))),
                     ("TempBase", "25"), ("VaryTempEnabled", "1"), ("TempPeriod", py2_str(1.0 / act.frequency))]),
        ("LightSource", [("X", "0"), ("Y", "0"), ("Z", "0")]),
        ("RegenerationModel", [("TiltVectorsUpdatesPerTempCycle", "0"), ("RegenerationModelUpdatesPerTempCycle", "0"),
                               ("NumHiddenRegenerationNeurons", "0"), ("RegenerationModelInputBias", "1")]),
        ("ForwardModel", [("ForwardModelUpdatesPerTempCycle", "0")]),
        ("Controller", [("ControllerUpdatesPerTempCycle", "0")]),
        ("Signaling", [("SignalingUpdatesPerTempCycle", "0"), ("DepolarizationsPerTempCycle", "5"),
                       ("RepolarizationsPerTempCycle", "1")]),
        ("GrowthAmplitude", "0" if nominal else "1"),
        ("GrowthSpeedLimit", "0"),
        ("GreedyGrowth", "0"),
        ("GreedyThreshold", "0"),
        ("TimeBetweenTraces", "0"),
        ("SavePassiveData", "0"),
        ("StickyFloor", "0"),
        ("NeedleInHaystack", "0"),
        ("KramerFabric", "0"),
        ("FallingProhibited", "0"),
        ("FluidEnvironment", "0"),
        ("AggregateDragCoefficient", "0"),
    ]
    occupied = structure.occupied
    data = _layers(structure.shape, lambda x, y, z: str(ROBOT_MATERIAL) if occupied[x, y, z] else "0", "")
    custom = [("Data", data), ("PhaseOffset", _field_layers(structure, robot.phase))]
    if not nominal:
        custom.append(("InitialVoxelSize", _field_layers(structure, robot.rest_size / L - 1.0)))
    vxc = [
        ("Lattice", [("Lattice_Dim", py2_str(L)), ("X_Dim_Adj", "1"), ("Y_Dim_Adj", "1"), ("Z_Dim_Adj", "1"),
                     ("X_Line_Offset", "0"), ("Y_Line_Offset", "0"), ("X_Layer_Offset", "0"),
                     ("Y_Layer_Offset", "0")]),
        ("Voxel", [("Vox_Name", "BOX"), ("X_Squeeze", "1"), ("Y_Squeeze", "1"), ("Z_Squeeze", "1")]),
        ("Palette", _palette(physics)),
        ('Structure Compression="ASCII_READABLE"', [
            ("X_Voxels", py2_str(nx)), ("Y_Voxels", py2_str(ny)), ("Z_Voxels", py2_str(nz)),
            ("numRegenerationModelSynapses", "0"), ("numForwardModelSynapses", "0"), ("numControllerSynapses", "0"),
            *custom,
        ]),
    ]
    lines = ['<?xml version="1.0" encoding="ISO-8859-1"?>']
    _render(('VXA Version="1.0"', [("Simulator", simulator), ("Environment", environment),
                                   ('VXC Version="0.93"', vxc)]), 0, lines)
    return "\n".join(lines) + "\n"


def write_vxa(robot: Robot, physics: Physics, path: str | Path, fitness_file: str = "softbotsOutput.xml") -> Path:
    """Writes vxa_text(robot, physics) to path atomically (ISO-8859-1, as declared); returns the path."""
    path = Path(path)
    path.parent.mkdir(parents=True, exist_ok=True)
    return atomic_write(path, vxa_text(robot, physics, fitness_file).encode("iso-8859-1"))


# ----------------------------------------------------------------------------------------------------- reading

def _element(root: ElementTree.Element, path: str) -> ElementTree.Element:
    element = root.find(path)
    if element is None:
        raise VxaError(f"missing <{path.split('/')[-1]}> (at {root.tag}/{path})")
    return element


def _number(root: ElementTree.Element, path: str, default: float | None = None) -> float:
    """The float in the element at path; default if the element is absent and a default is given."""
    if default is not None and root.find(path) is None:
        return default
    text = (_element(root, path).text or "").strip()
    try:
        value = float(text)
    except ValueError:
        raise VxaError(f"<{path.split('/')[-1]}> (at {root.tag}/{path}) must be a number, got {text!r}") from None
    if not math.isfinite(value):
        raise VxaError(f"<{path.split('/')[-1]}> (at {root.tag}/{path}) must be finite, got {text!r}")
    return value


def _require(value: float, expected: float, tag: str, meaning: str) -> None:
    if value != expected:
        raise VxaError(f"<{tag}> is {value:g}; mjshift models only {expected:g} ({meaning})")


MAX_CELLS = 64
"""Most cells along one axis of a .vxa structure read (the paper's robots have 6 x 6 x 5)."""


def _count(structure: ElementTree.Element, tag: str) -> int:
    value = _number(structure, tag)
    if not 1 <= value <= MAX_CELLS or value != int(value):
        raise VxaError(f"<{tag}> must be a positive whole number of cells, at most {MAX_CELLS}, got {value:g}")
    return int(value)


def _layer_texts(structure: ElementTree.Element, tag: str, nz: int) -> list[str]:
    layers = _element(structure, tag).findall("Layer")
    if len(layers) != nz:
        raise VxaError(f"<{tag}> has {len(layers)} <Layer> elements, but Z_Voxels is {nz}")
    return [(layer.text or "").strip() for layer in layers]


def _read_materials(structure: ElementTree.Element, shape: tuple[int, int, int]) -> np.ndarray:
    """(nx, ny, nz) int material ids from the <Data> layers (one digit per cell)."""
    nx, ny, nz = shape
    grid = np.zeros(shape, dtype=int)
    for z, text in enumerate(_layer_texts(structure, "Data", nz)):
        if len(text) != nx * ny:
            raise VxaError(f"<Data> layer z={z} has {len(text)} cells, expected X_Voxels * Y_Voxels = {nx * ny}")
        if not (text.isascii() and text.isdigit()):
            bad = next(c for c in text if not (c.isascii() and c.isdigit()))
            raise VxaError(f"<Data> layer z={z} must hold one material digit per cell, found {bad!r}")
        grid[:, :, z] = np.array([int(c) for c in text]).reshape(ny, nx).T
    return grid


def _read_field(structure: ElementTree.Element, tag: str, shape: tuple[int, int, int]) -> np.ndarray:
    """(nx, ny, nz) floats from a comma-separated layered field (a trailing comma is allowed, as written)."""
    nx, ny, nz = shape
    grid = np.zeros(shape)
    for z, text in enumerate(_layer_texts(structure, tag, nz)):
        tokens = [t.strip() for t in text.split(",")]
        if tokens and tokens[-1] == "":
            tokens.pop()
        if len(tokens) != nx * ny:
            raise VxaError(f"<{tag}> layer z={z} has {len(tokens)} values, expected X_Voxels * Y_Voxels = {nx * ny}")
        values = []
        for position, token in enumerate(tokens):
            try:
                values.append(float(token))
            except ValueError:
                raise VxaError(f"<{tag}> layer z={z}, value {position} (x={position % nx}, y={position // nx}) "
                               f"is not a number: {token!r}") from None
        layer = np.array(values)
        if not np.all(np.isfinite(layer)):
            raise VxaError(f"<{tag}> layer z={z} holds a non-finite value")
        grid[:, :, z] = layer.reshape(ny, nx).T
    return grid


def parse_vxa(text: str, base: Physics = PRETRAIN, name: str = "vxa") -> VxaDesign:
    """Reads a .vxa document back into a robot and its physics.

    Args:
      text: the document.
      base: the physics whose fields the file does not carry are kept (the MuJoCo lattice settings).
      name: the structure's name.

    Raises:
      VxaError: for malformed XML, a missing tag, a value that is not a number, layers of the wrong size or
        number, or a setting mjshift cannot represent; the message names the tag (and layer).
    """
    try:
        root = ElementTree.fromstring(text)
    except ElementTree.ParseError as e:
        raise VxaError(f"not well-formed XML: {e}") from None
    if root.tag != "VXA":
        raise VxaError(f"the root element must be <VXA>, got <{root.tag}>")
    sim = _element(root, "Simulator")
    env = _element(root, "Environment")
    vxc = _element(root, "VXC")

    _require(_number(sim, "Integration/Integrator"), 0, "Integrator", "Euler integration")
    _require(_number(sim, "StopCondition/StopConditionType"), 2, "StopConditionType", "stop at a simulated time")
    _require(_number(env, "Gravity/FloorEnabled"), 1, "FloorEnabled", "a floor")
    _require(_number(env, "Gravity/FloorSlope"), 0, "FloorSlope", "a level floor")
    _require(_number(env, "Thermal/TempEnabled"), 1, "TempEnabled", "the thermal drive")
    _require(_number(env, "Thermal/VaryTempEnabled"), 1, "VaryTempEnabled", "a sinusoidal drive")
    growth = _number(env, "GrowthAmplitude", default=0.0)
    if growth not in (0.0, 1.0):
        raise VxaError(f"<GrowthAmplitude> is {growth:g}; mjshift models only 0 (no shape genes) or 1 "
                       "(drive damping min(1, b / L))")
    voxel_size = _number(vxc, "Lattice/Lattice_Dim")
    period = _number(env, "Thermal/TempPeriod")
    for tag, value in (("Lattice_Dim", voxel_size), ("TempPeriod", period)):
        if value <= 0:
            raise VxaError(f"<{tag}> must be positive, got {value:g}")

    structure_element = _element(vxc, "Structure")
    compression = structure_element.get("Compression")
    if compression != "ASCII_READABLE":
        raise VxaError(f'<Structure Compression="{compression}">: only ASCII_READABLE data can be read')
    shape = tuple(_count(structure_element, tag) for tag in ("X_Voxels", "Y_Voxels", "Z_Voxels"))
    materials = _read_materials(structure_element, shape)
    used = sorted(int(m) for m in np.unique(materials) if m != 0)
    if len(used) > 1:
        raise VxaError(f"<Data> uses materials {used}; mjshift models robots of one material")
    palette = {m.get("ID"): m for m in _element(vxc, "Palette").findall("Material")}
    if used and str(used[0]) not in palette:
        raise VxaError(f"<Data> uses material {used[0]}, which the <Palette> does not define")
    try:
        structure = Structure(materials != 0, name=name)
    except ValueError as e:
        raise VxaError(f"<Data>: {e}") from None
    mechanical = _element(palette[str(used[0])], "Mechanical")

    phase = np.zeros(structure.n_voxels)
    if structure_element.find("PhaseOffset") is not None:
        phase = structure.from_grid(_read_field(structure_element, "PhaseOffset", shape))
    min_scale = _number(sim, "MinTempFact")
    rest = np.full(structure.n_voxels, voxel_size)
    if growth == 1.0 and structure_element.find("InitialVoxelSize") is not None:
        s = structure.from_grid(_read_field(structure_element, "InitialVoxelSize", shape))
        rest = np.maximum(min_scale, 1.0 + s) * voxel_size
    try:
        robot = Robot(structure, rest, phase, label=name)
    except ValueError as e:
        raise VxaError(f"{e} (from <PhaseOffset> / <InitialVoxelSize>)") from None

    init_time = _number(sim, "StopCondition/InitCmTime")
    temperature = _number(env, "Thermal/TempAmp") - _number(env, "Thermal/TempBase")
    gravity = -_number(env, "Gravity/GravAcc") if _number(env, "Gravity/GravEnabled") else 0.0
    try:
        return VxaDesign(robot, check_runnable(_physics(base, sim, env, mechanical, voxel_size, gravity, period,
                                                        temperature, init_time, min_scale), name))
    except (ConfigurationError, OverflowError, ZeroDivisionError) as error:
        raise VxaError(f"its physics cannot run: {error}") from None


def _physics(base: Physics, sim, env, mechanical, voxel_size: float, gravity: float, period: float,
             temperature: float, init_time: float, min_scale: float) -> Physics:
    """The Physics a .vxa file's sections give, on ``base`` (parse_vxa)."""
    return replace(
        base,
        voxel_size=voxel_size,
        gravity=gravity,
        duration=_number(sim, "StopCondition/StopConditionValue"),
        material=replace(base.material, youngs_modulus=_number(mechanical, "Elastic_Mod"),
                         density=_number(mechanical, "Density"), poisson_ratio=_number(mechanical, "Poissons_Ratio"),
                         friction_static=_number(mechanical, "uStatic"),
                         friction_dynamic=_number(mechanical, "uDynamic")),
        damping=Damping(bond=_number(sim, "Damping/BondDampingZ"), collision=_number(sim, "Damping/ColDampingZ"),
                        global_=_number(sim, "Damping/SlowDampingZ")),
        actuation=replace(base.actuation, frequency=_significant(1.0 / period),
                          amplitude=_significant(_number(mechanical, "CTE") * temperature * voxel_size),
                          growth_time=0.5 * init_time, start_time=init_time, min_scale=min_scale),
        beam=replace(base.beam, dt_frac=_number(sim, "Integration/DtFrac")),
    )


def _significant(value: float) -> float:
    """A value derived from 12-digit numbers, rounded to the 12 significant digits the file carries."""
    return float(py2_str(value))


def read_vxa(path: str | Path, base: Physics = PRETRAIN) -> VxaDesign:
    """Reads a .vxa file (see parse_vxa); the structure is named after the file."""
    path = Path(path)
    return parse_vxa(read_file(path).decode("iso-8859-1"), base=base, name=path.stem)


def read_vxa_cells(path: str | Path) -> np.ndarray:
    """The cells of the structure of a .vxa file, or of a VoxCAD .vxc file (root ``<VXC>``), alone: (nx, ny, nz)
    bool, True where ``<Data>`` holds a material id other than 0 (of any material: a body read this way is
    simulated with the campaign's physics, not the file's, so its simulator sections may be absent). Whether the
    cells make a body (connected, small enough) is mjshift.structure.bodies' to check.

    Raises:
      VxaError: for malformed XML, a missing <Structure> or size tag, a size outside 1..MAX_CELLS (nan
        included), compressed data, or a layer of the wrong size or with a character that is not a digit.
      FileRefused, OSError: for a file that cannot be read (records.atomic.read_file).
    """
    path = Path(path)
    try:
        root = ElementTree.fromstring(read_file(path).decode("iso-8859-1"))
    except ElementTree.ParseError as e:
        raise VxaError(f"{path} is not well-formed XML: {e}") from None
    if root.tag not in ("VXA", "VXC"):
        raise VxaError(f"{path}: the root element must be <VXA> or <VXC>, got <{root.tag}>")
    vxc = root if root.tag == "VXC" else _element(root, "VXC")
    structure = _element(vxc, "Structure")
    compression = structure.get("Compression")
    if compression != "ASCII_READABLE":
        raise VxaError(f'{path}: <Structure Compression="{compression}">: only ASCII_READABLE data can be read')
    try:
        shape = tuple(_count(structure, tag) for tag in ("X_Voxels", "Y_Voxels", "Z_Voxels"))
        return _read_materials(structure, shape) != 0
    except VxaError as error:
        raise VxaError(f"{path}: {error}") from None
