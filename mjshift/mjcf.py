"""Voxel robot -> MJCF, as an ``MjSpec`` built in one place and compiled once (dm_control's habit).

Mapping from the original simulator (Voxelyze, reference-spec section 3) to MuJoCo, SI units:

| Voxelyze                               | MuJoCo                                                   |
|----------------------------------------|----------------------------------------------------------|
| voxel: particle, mass rho L^3 = 1 kg   | body with 3 slide joints (no rotation), mass 1 kg         |
| beam between face neighbours, E L      | spatial tendon spring, stiffness k = E L = 1e5 N/m        |
| beam shear/bending stiffness           | face-diagonal tendon springs, stiffness diagonal_stiffness x E L |
| bond damping (zeta_b = 0.5)            | tendon damping 2 zeta sqrt(k m/2), zeta = spring_damping_ratio |
| rest length (s_i + s_j)/2              | tendon springlength g (s_i + s_j)/2, rewritten every step |
| global damping 0.01 x 2 sqrt(m E L)    | slide-joint damping 6.32 N s/m                            |
| floor: N = 2 E L p, c = 0.8 x 2 sqrt(m E L) | explicit floor-sphere contact pair, solref = (-k/m, -c/m) |
| floor radius 0.5 x scale               | sphere geom radius 0.5 x scale, rewritten every step      |
| mu_s 1.0 / mu_d 0.5                    | one Coulomb coefficient ``friction``                      |
| voxel-voxel contact (spheres of diameter 1.5 x scale, E L per overlap, no friction) | optional (``self_collision``): a second sphere per voxel, radius 0.75 x scale, frictionless contact pairs |
| symplectic Euler, dt = DtFrac dt_max   | Euler (semi-implicit), ``timestep``                       |

Voxels do not rotate here (slide joints): a voxel's orientation only matters in Voxelyze through its beams'
bending, which the diagonal springs stand in for. Spheres that could roll on the floor would splay the feet.

Exported scenes (``mjshift.export.scene``, ``mjshift export-mjcf``) add what plain MuJoCo needs to pulse a body
without mjshift rewriting the model every step: one actuator per voxel (``add_voxel_drives``) and a view
(``add_view``). The simulation engine never sees these; it compiles ``build_spec`` alone.
"""

from __future__ import annotations

from pathlib import Path

import mujoco
import numpy as np

from mjshift.actuation import drive_damping
from mjshift.structure.springs import AXIAL, COLLISION_DIAMETER, Springs, self_collision_pairs, springs
from mjshift.physics import Physics
from mjshift.records.atomic import atomic_write, output_directory
from mjshift.robot import Robot
from mjshift.structure import Structure

FLOOR = "floor"
CONES = {"pyramidal": mujoco.mjtCone.mjCONE_PYRAMIDAL, "elliptic": mujoco.mjtCone.mjCONE_ELLIPTIC}
INTEGRATORS = {"euler": mujoco.mjtIntegrator.mjINT_EULER, "implicitfast": mujoco.mjtIntegrator.mjINT_IMPLICITFAST}
FLOOR_MATERIAL = "grid"
HIDDEN_GROUP = 3
"""Geom group of the collision hulls (not drawn by default)."""
PENALTY_IMPEDANCE = 0.02
"""Impedance d of contacts meant to act as penalty springs. With a constant impedance (solimp d, d) and a direct
solref (-K/m, -C/m), MuJoCo gives a contact's normal the acceleration (1 - d) a0 - (C v + K r) / m (a0: without
the contact, r: penetration, v: its rate): for small d that is Voxelyze's spring floor, where MuJoCo's default
impedance (0.9-0.95) scales the load a0 by 0.05-0.1 and so sinks a foot 10-20x less (measured: 0.0049 mm instead
of m g / K = 0.049 mm for a 1 kg sphere; 0.048 mm at d = 0.02)."""


def voxel_body_name(i: int) -> str:
    return f"v{i}"


def voxel_geoms(physics: Physics) -> tuple[slice, slice | None]:
    """Where the voxels' geoms are in the model's geom list: (floor spheres, collision hulls or None).

    Geom 0 is the floor; each voxel body holds its floor sphere (radius 0.5 x scale) and, with self-collision on,
    then its collision hull (radius 0.75 x scale), so the two kinds alternate.
    """
    if physics.mujoco.self_collision:
        return slice(1, None, 2), slice(2, None, 2)
    return slice(1, None), None


def spring_stiffness(lattice: Springs, physics: Physics) -> np.ndarray:
    """(n_springs,) stiffness of each tendon, N/m."""
    k = physics.spring_stiffness
    return k * np.where(lattice.kind == AXIAL, physics.mujoco.axial_stiffness, physics.mujoco.diagonal_stiffness)


def spring_damping(lattice: Springs, physics: Physics) -> np.ndarray:
    """(n_springs,) damping of each tendon, N s/m: 2 zeta sqrt(k m / 2) for two masses m."""
    zeta = physics.mujoco.spring_damping_ratio
    return 2.0 * zeta * np.sqrt(spring_stiffness(lattice, physics) * physics.voxel_mass / 2.0)


def contact_solref(physics: Physics) -> tuple[float, float]:
    """Floor contact (stiffness, damping) per unit voxel mass, as MuJoCo's direct solref (negative values)."""
    m = physics.voxel_mass
    return (-physics.floor_stiffness / m, -physics.floor_damping / m)


def friction_solref_damping(physics: Physics) -> float:
    """The solreffriction damping, 1/s, that makes a floor contact's friction rows take slip out at the rate
    ``friction_damping``: with elliptic cones their impedance is d_f = 1 / (1 + (1 - d) / (d impratio)), and MuJoCo
    applies solreffriction's damping scaled by d_f / d (d: the normal impedance)."""
    settings = physics.mujoco
    d = contact_solimp(physics)[1]  # the impedance at depth (solimp's dmax), which scales the damping
    d_f = 1.0 / (1.0 + (1.0 - d) / (d * settings.impratio))
    return settings.friction_damping * d / d_f


def contact_solimp(physics: Physics) -> list[float]:
    """Floor contact impedance (MuJoCo's solimp): the default, or a constant ``floor_impedance``."""
    d = physics.mujoco.floor_impedance
    return [0.9, 0.95, 0.001, 0.5, 2.0] if d == 0 else [d, d, 0.001, 0.5, 2.0]


def _add_relative_dampers(spec: mujoco.MjSpec, lattice: Springs, physics: Physics) -> None:
    """Three fixed tendons per face bond, lengths x_j - x_i, y_j - y_i, z_j - z_i, that only damp.

    Voxelyze damps the axial and the lateral relative velocity of bonded voxels alike; a spring tendon only damps
    its own length. Fixed tendons are linear in the slide joints, so these cost little. They follow the springs
    in the tendon list (simulation rewrites only the springs' rest lengths).
    """
    c = physics.bond_damping
    for n, (i, j) in enumerate(lattice.pairs[lattice.kind == AXIAL]):
        for axis in "xyz":
            damper = spec.add_tendon(name=f"d{n}{axis}", damping=c)
            damper.wrap_joint(f"{voxel_body_name(i)}_{axis}", -1.0)
            damper.wrap_joint(f"{voxel_body_name(j)}_{axis}", 1.0)


def _add_grid_material(spec: mujoco.MjSpec) -> None:
    """A floor of 1 cm checks with darker edges every 2 cm, so distances can be judged in renders."""
    spec.add_texture(name=FLOOR_MATERIAL, type=mujoco.mjtTexture.mjTEXTURE_2D,
                     builtin=mujoco.mjtBuiltin.mjBUILTIN_CHECKER, rgb1=[0.92, 0.92, 0.92], rgb2=[0.8, 0.8, 0.8],
                     width=64, height=64, mark=mujoco.mjtMark.mjMARK_EDGE, markrgb=[0.55, 0.55, 0.55])
    material = spec.add_material(name=FLOOR_MATERIAL)
    textures = list(material.textures)
    textures[mujoco.mjtTextureRole.mjTEXROLE_RGB.value] = FLOOR_MATERIAL
    material.textures = textures
    material.texrepeat = [50, 50]  # texuniform: 50 texture tiles (2 x 2 checks each) per metre
    material.texuniform = True


def build_spec(structure: Structure, physics: Physics, robot: Robot | None = None) -> mujoco.MjSpec:
    """Builds the MJCF of a structure: one particle body per voxel, tendon springs, a floor.

    Args:
      structure: the voxels.
      physics: material, damping and the MuJoCo mapping.
      robot: if given (of this structure), the tendon rest lengths and sphere radii are its fully grown rest
        shape; otherwise every voxel is at the nominal size L. Simulation rewrites both every step.

    Returns:
      An uncompiled MjSpec; ``spec.compile()`` gives the MjModel.
    """
    if robot is not None and robot.structure != structure:
        raise ValueError("robot has a different structure from the one being built")
    L = physics.voxel_size
    settings = physics.mujoco
    rest_size = np.full(structure.n_voxels, L) if robot is None else robot.rest_size
    lattice = springs(structure, settings.bracing, settings.body_diagonals)

    spec = mujoco.MjSpec()
    spec.modelname = structure.name
    spec.memory = 4 * 1024 * 1024  # bytes of arena; the default reserves ~40 MB per MjData
    opt = spec.option
    opt.timestep = settings.timestep
    opt.integrator = INTEGRATORS[settings.integrator]
    opt.gravity = [0.0, 0.0, -physics.gravity]
    opt.solver = mujoco.mjtSolver.mjSOL_NEWTON
    opt.cone = CONES[settings.cone]
    opt.impratio = settings.impratio
    opt.iterations = settings.solver_iterations
    spec.stat.extent = 0.1
    spec.stat.center = [0.03, 0.03, 0.03]

    spec.worldbody.add_light(name="sun", pos=[0.03, 0.03, 0.6], dir=[0, 0, -1],
                             type=mujoco.mjtLightType.mjLIGHT_DIRECTIONAL)
    _add_grid_material(spec)
    floor = spec.worldbody.add_geom(name=FLOOR, type=mujoco.mjtGeom.mjGEOM_PLANE, size=[0.5, 0.5, 0.01],
                                    material=FLOOR_MATERIAL)
    floor.contype = floor.conaffinity = 0

    for i, (cell, size) in enumerate(zip(structure.coords, rest_size)):
        body = spec.worldbody.add_body(name=voxel_body_name(i), pos=(cell + 0.5) * L)
        for axis, name in zip(np.eye(3), "xyz"):
            body.add_joint(name=f"{voxel_body_name(i)}_{name}", type=mujoco.mjtJoint.mjJNT_SLIDE,
                           axis=axis, damping=physics.global_damping)
        geom = body.add_geom(name=f"{voxel_body_name(i)}_sphere", type=mujoco.mjtGeom.mjGEOM_SPHERE,
                             size=[0.5 * size, 0, 0])
        geom.contype = geom.conaffinity = 0
        geom.mass = physics.voxel_mass  # the body's only mass; its inertia is unused (no rotation)
        geom.rgba = [0.2, 0.45, 0.85, 1.0]
        if settings.self_collision:
            hull = body.add_geom(name=f"{voxel_body_name(i)}_hull", type=mujoco.mjtGeom.mjGEOM_SPHERE,
                                 size=[0.5 * COLLISION_DIAMETER * size, 0, 0], group=HIDDEN_GROUP)
            hull.contype = hull.conaffinity = 0
            hull.mass = 0.0
            hull.rgba = [0.2, 0.45, 0.85, 0.0]
        body.add_site(name=f"{voxel_body_name(i)}_centre")

    rest = lattice.rest_lengths(rest_size)
    for n, ((i, j), k, c, length) in enumerate(zip(
            lattice.pairs, spring_stiffness(lattice, physics), spring_damping(lattice, physics), rest)):
        tendon = spec.add_tendon(name=f"s{n}", stiffness=k, damping=c, springlength=[length, length])
        tendon.wrap_site(f"{voxel_body_name(i)}_centre")
        tendon.wrap_site(f"{voxel_body_name(j)}_centre")

    if settings.relative_damping:
        _add_relative_dampers(spec, lattice, physics)

    solref, solimp = contact_solref(physics), contact_solimp(physics)
    solreffriction = [0.0, -friction_solref_damping(physics)] if settings.friction_damping > 0 else [0.0, 0.0]
    mu = physics.material.friction_static if settings.friction_dynamic else settings.friction
    for i in range(structure.n_voxels):
        spec.add_pair(geomname1=FLOOR, geomname2=f"{voxel_body_name(i)}_sphere", condim=3,
                      friction=[mu, mu, 0.005, 0.0001, 0.0001], solref=list(solref), solimp=solimp,
                      solreffriction=solreffriction)
    if settings.self_collision:
        _add_self_collision(spec, structure, physics)
    return spec


def _add_self_collision(spec: mujoco.MjSpec, structure: Structure, physics: Physics) -> None:
    """Frictionless contact pairs between the hulls of voxels that may touch (Voxelyze's rule): stiffness E L per
    metre of overlap, no damping, written as a soft constraint that acts like that spring (PENALTY_IMPEDANCE)."""
    k = physics.spring_stiffness / physics.voxel_mass
    d = PENALTY_IMPEDANCE
    for i, j in self_collision_pairs(structure, physics.mujoco.self_collision_reach):
        spec.add_pair(geomname1=f"{voxel_body_name(i)}_hull", geomname2=f"{voxel_body_name(j)}_hull", condim=1,
                      solref=[-k, 0.0], solimp=[d, d, 0.001, 0.5, 2.0])


def write_model(structure: Structure, physics: Physics, path: str | Path, robot: Robot | None = None) -> Path:
    """Writes a standalone MJCF file that plain ``mujoco.MjModel.from_xml_path`` loads."""
    path = Path(path)
    output_directory(path.parent)
    spec = build_spec(structure, physics, robot)
    spec.compile()
    return atomic_write(path, spec.to_xml())


CAMERA = "track"
"""The exported scene's camera: it follows the centre of mass."""
CAMERA_VIEW = (0.28, -25.0, 135.0)
"""Distance (m), elevation and azimuth (degrees) of the exported camera and of the viewer's free camera, as
``mjshift.render``'s default view."""


def voxel_drive_name(i: int) -> str:
    """Name of voxel i's actuator and of the tendon it pulls, in exported scenes."""
    return f"{voxel_body_name(i)}_size"


def drive_amplitudes(structure: Structure, physics: Physics, robot: Robot | None = None) -> np.ndarray:
    """(n_voxels,) each voxel's peak size change under the drive, xi_i A, m (A: Actuation.amplitude,
    xi_i = min(1, b_i / L)); nominal sizes if robot is None."""
    rest_size = np.full(structure.n_voxels, physics.voxel_size) if robot is None else robot.rest_size
    return drive_damping(rest_size, physics.voxel_size) * physics.actuation.amplitude


def drive_gains(structure: Structure, physics: Physics, robot: Robot | None = None) -> np.ndarray:
    """(n_voxels,) force of each voxel's actuator at control 1, N: k xi_i A / 2, with k the axial spring
    stiffness E L (72.4 N for the paper's 1 cm voxels)."""
    return 0.5 * physics.spring_stiffness * drive_amplitudes(structure, physics, robot)


def driven_voxels(structure: Structure, physics: Physics) -> np.ndarray:
    """(nu,) int: the voxels that get an actuator, in actuator order: those with a spring (all, unless the
    structure is one voxel)."""
    lattice = springs(structure, physics.mujoco.bracing, physics.mujoco.body_diagonals)
    return np.flatnonzero(np.isin(np.arange(structure.n_voxels), lattice.pairs))


def add_voxel_drives(spec: mujoco.MjSpec, structure: Structure, physics: Physics,
                     robot: Robot | None = None) -> np.ndarray:
    """Adds to a spec of ``build_spec`` one actuator per voxel whose control pulses that voxel as mjshift does.

    mjshift drives voxel i by rewriting the rest lengths of its springs: spring n, between voxels i and j, of
    stiffness k_n and length factor g_n, rests at g_n (s_i + s_j) / 2, so a change ds_i of voxel i's size adds the
    tension k_n g_n ds_i / 2 to it. That is linear in the sizes, so the springs at their rest lengths plus one
    force per voxel give the same forces, exactly:

    * tendon ``v<i>_size``: one pulley branch per spring of voxel i, from i's centre to the other voxel's, with
      divisor k / (k_n g_n) (k: the axial stiffness; 1 for axial springs, 1.414 for face diagonals). Its length
      is sum_n l_n k_n g_n / k, so a force F on it pulls each spring n of voxel i with F k_n g_n / k.
    * actuator ``v<i>_size`` on it: force gain_i ctrl_i (``drive_gains``), ctrl_i in [-1, 1]. Control c
      pulls the springs as a size change of c xi_i A would: ctrl_i = sin(2 pi (f t + phi_i)) is the paper's drive.

    Not reproduced: the floor-contact sphere keeps its rest radius (mjshift moves it with the size, half as much),
    and the drive's clamps at min_scale and max_scale (never reached by 1 A around a rest size of 0.25-2 cm).
    The tendons are in group HIDDEN_GROUP (not drawn by default: they run along the springs).

    Returns:
      (nu,) the voxel of each actuator, in order (``driven_voxels``).
    """
    lattice = springs(structure, physics.mujoco.bracing, physics.mujoco.body_diagonals)
    divisor = physics.spring_stiffness / (spring_stiffness(lattice, physics) * lattice.length_factor)
    gains = drive_gains(structure, physics, robot)
    voxels = driven_voxels(structure, physics)
    for i in voxels:
        incident = np.flatnonzero((lattice.pairs == i).any(axis=1))
        tendon = spec.add_tendon(name=voxel_drive_name(i), group=HIDDEN_GROUP)
        for n in incident:
            other = lattice.pairs[n, 1] if lattice.pairs[n, 0] == i else lattice.pairs[n, 0]
            tendon.wrap_pulley(float(divisor[n]))
            tendon.wrap_site(f"{voxel_body_name(i)}_centre")
            tendon.wrap_site(f"{voxel_body_name(int(other))}_centre")
        spec.add_actuator(name=voxel_drive_name(i), target=voxel_drive_name(i), trntype=mujoco.mjtTrn.mjTRN_TENDON,
                          gainprm=[float(gains[i])] + [0.0] * 9, ctrlrange=[-1.0, 1.0],
                          ctrllimited=mujoco.mjtLimited.mjLIMITED_TRUE)
    return voxels


def add_view(spec: mujoco.MjSpec, structure: Structure, physics: Physics) -> None:
    """A camera that follows the centre of mass at CAMERA_VIEW, the viewer's free camera at the same angles, and a
    brighter headlight (the sun lights only the tops)."""
    distance, elevation, azimuth = CAMERA_VIEW
    el, az = np.radians(elevation), np.radians(azimuth)
    forward = np.array([np.cos(el) * np.cos(az), np.cos(el) * np.sin(az), np.sin(el)])
    right = np.cross(forward, [0.0, 0.0, 1.0])
    right /= np.linalg.norm(right)
    up = np.cross(-forward, right)
    quat = np.zeros(4)
    mujoco.mju_mat2Quat(quat, np.column_stack([right, up, -forward]).ravel())
    com = ((structure.coords + 0.5) * physics.voxel_size).mean(axis=0)
    spec.worldbody.add_camera(name=CAMERA, mode=mujoco.mjtCamLight.mjCAMLIGHT_TRACKCOM,
                              pos=list(np.round(com - distance * forward, 4)), quat=list(quat))
    spec.visual.global_.azimuth = azimuth
    spec.visual.global_.elevation = elevation
    spec.visual.headlight.ambient = [0.3, 0.3, 0.3]
    spec.visual.headlight.diffuse = [0.6, 0.6, 0.6]


_MOVED_TO_SCENE = ("REST_KEY", "SCENE_PARTS", "SceneFiles", "is_scene_name", "write_paper_models", "write_scene")


def __getattr__(name: str):
    """Deprecated: scenes, keyframes and the paper's models live in :mod:`mjshift.export.scene`; these names are
    re-exported from there when first asked for (this module never imports mjshift.export itself)."""
    if name in _MOVED_TO_SCENE:
        from mjshift.export import scene

        return getattr(scene, name)
    raise AttributeError(f"module {__name__!r} has no attribute {name!r}")
