"""The MuJoCo settings' Voxelyze-matching options (MujocoPhysics): self-collision, a penalty-like floor, holding
friction and static / dynamic friction, and floor contact at each voxel's size. The defaults have all but the
friction switch; each is checked for the behaviour it exists for, against mjshift 0.1's (SOFT_FLOOR) without it."""

from dataclasses import replace

import numpy as np
import pytest

from mjshift.structure.springs import COLLISION_DIAMETER, self_collision_pairs
from mjshift.physics import PRETRAIN, SOFT_FLOOR, MujocoPhysics
from mjshift.robot import Robot
from mjshift.simulate.mujoco import compiled, evaluate, simulate
from mjshift.structure import QUADRUPED, Structure
from mjshift.units import CM

STILL = replace(PRETRAIN, actuation=replace(PRETRAIN.actuation, amplitude=0.0))
SOFT_STILL = replace(STILL, mujoco=SOFT_FLOOR)
HOLD = dict(floor_impedance=0.02, cone="elliptic", impratio=1e6, friction_damping=2000.0)  # the default's floor


def lattice(physics, **changes):
    return replace(physics, mujoco=replace(physics.mujoco, **changes))


def final_positions(robot, physics, duration):
    _, trajectory = simulate([robot], physics, nthread=1, record_every=100, duration=duration)
    return trajectory.positions[0, -1]  # (n_voxels, 3), m


def hairpin() -> Structure:
    """A one-voxel-thick hairpin lying on its side: a bottom row of 5, a post, and a top arm of 5 two cells above
    the bottom row. Nothing braces it, so the arm falls; only self-collision can hold it off the bottom row."""
    grid = np.zeros((5, 1, 3), dtype=bool)
    grid[:, 0, 0] = grid[0, 0, 1] = grid[:, 0, 2] = True
    return Structure(grid, name="hairpin")


def index(structure: Structure, cell) -> int:
    return [tuple(c) for c in structure.coords.tolist()].index(tuple(cell))


def test_self_collision_pairs_follow_voxelyzes_rule():
    pairs = self_collision_pairs(hairpin(), reach=3.0)
    structure = hairpin()
    cells = structure.coords[pairs]  # (n_pairs, 2, 3)
    assert len(pairs) > 0
    assert (np.linalg.norm(cells[:, 0] - cells[:, 1], axis=1) <= 3.0).all()
    # the arm's tip and the bottom row's end are 10 bonds apart and 2 cells apart: a candidate
    tip, end = index(structure, (4, 0, 2)), index(structure, (4, 0, 0))
    assert sorted((tip, end)) in pairs.tolist()
    # neighbours and voxels within three bonds never are
    assert not any(abs(structure.coords[i] - structure.coords[j]).sum() == 1 for i, j in pairs)


def test_bodies_of_two_to_four_voxels_have_their_self_collision_candidates():
    for shape in ((2, 1, 1), (2, 2, 1), (1, 1, 1)):
        assert len(self_collision_pairs(Structure(np.ones(shape, dtype=bool), name="tiny"), reach=3.0)) == 0


def test_self_collision_holds_a_falling_arm_off_the_body():
    structure = hairpin()
    robot = Robot(structure)
    arm = [index(structure, (x, 0, 2)) for x in (3, 4)]
    row = [index(structure, (x, 0, 0)) for x in (3, 4)]
    gaps = {}
    for on in (False, True):
        pos = final_positions(robot, lattice(STILL, self_collision=on), duration=1.0)
        gaps[on] = min(np.linalg.norm(pos[a] - pos[r]) for a in arm for r in row)
    assert gaps[False] < 0.8 * CM  # it falls onto (through) the bottom row
    assert gaps[True] > 0.9 * COLLISION_DIAMETER * CM  # held at the hulls' contact distance, 1.5 cm


def test_self_collision_off_is_the_old_model():
    model, _ = compiled(QUADRUPED, lattice(PRETRAIN, self_collision=False))
    assert model.npair == QUADRUPED.n_voxels and model.ngeom == QUADRUPED.n_voxels + 1
    default, _ = compiled(QUADRUPED, PRETRAIN)
    assert default.npair > QUADRUPED.n_voxels and default.ngeom == 2 * QUADRUPED.n_voxels + 1  # hulls and pairs


def test_penalty_floor_sinks_a_voxel_by_its_weight_over_the_floor_stiffness():
    slab = Structure(np.ones((2, 2, 1), dtype=bool), name="slab")
    sink = {}
    for d in (0.0, 0.02):
        pos = final_positions(Robot(slab), lattice(SOFT_STILL, floor_impedance=d), duration=0.5)
        sink[d] = 0.5 * CM - pos[:, 2].mean()
    expected = PRETRAIN.voxel_mass * PRETRAIN.gravity / PRETRAIN.floor_stiffness  # 0.049 mm
    assert sink[0.02] == pytest.approx(expected, rel=0.1)
    assert sink[0.0] < 0.2 * expected  # MuJoCo's default impedance scales the load down


def test_holding_friction_stops_the_feet_creeping_apart_under_the_bodys_weight():
    """Standing still, the quadruped's legs push outwards; Voxelyze's static friction holds the feet, and so does
    the default lattice's; MuJoCo's default soft friction (SOFT_FLOOR's) lets them creep."""
    feet = QUADRUPED.coords[:, 2] == 0
    nominal = (QUADRUPED.coords[feet, :2] + 0.5) * CM
    splay = {}
    for name, physics in (("soft", SOFT_STILL), ("hold", lattice(SOFT_STILL, **HOLD)), ("default", STILL)):
        pos = final_positions(Robot(QUADRUPED), physics, duration=0.5)
        splay[name] = np.abs(pos[feet, :2] - nominal).max()
    assert splay["soft"] > 0.3e-3
    assert splay["hold"] < 0.01e-3 and splay["default"] < 0.01e-3


def test_dynamic_friction_with_equal_coefficients_is_the_fixed_coefficient():
    """The per-step switch writes Material's coefficients; with both equal to `friction` nothing may change."""
    robot = Robot(QUADRUPED, phase=QUADRUPED.coords[:, 0] / 6.0)
    base = replace(PRETRAIN, duration=0.8, material=replace(PRETRAIN.material, friction_static=0.7,
                                                             friction_dynamic=0.7))
    fixed = lattice(base, friction=0.7, **HOLD)
    switching = lattice(base, friction=0.2, friction_dynamic=True, **HOLD)  # `friction` unused when switching
    assert evaluate([robot], fixed, nthread=1) == evaluate([robot], switching, nthread=1)


def test_dynamic_friction_changes_a_sliding_gait():
    robot = Robot(QUADRUPED, phase=QUADRUPED.coords[:, 0] / 6.0)
    physics = replace(PRETRAIN, duration=0.8)
    (static,), (switching,) = (evaluate([robot], lattice(physics, **HOLD), nthread=1),
                               evaluate([robot], lattice(physics, friction_dynamic=True, **HOLD), nthread=1))
    assert static.displacement != switching.displacement


@pytest.mark.parametrize("changes, message", [
    (dict(cone="round"), "cone"),
    (dict(floor_impedance=1.0), "floor_impedance"),
    (dict(friction_damping=100.0, cone="pyramidal"), "friction_damping"),
])
def test_bad_lattice_options_are_refused(changes, message):
    with pytest.raises(ValueError, match=message):
        replace(MujocoPhysics(), **changes)


def test_floor_bounds_give_grown_voxels_their_floor_contact():
    """MuJoCo tests a sphere-plane pair only within the sphere's bounding radius: with the compiled 0.5 cm bound a
    2 cm voxel sinks to 0.5 cm above the floor before it touches; with floor_bounds it rests on its own radius."""
    from mjshift.physics import BIG
    robot = Robot(QUADRUPED, rest_size=np.full(QUADRUPED.n_voxels, 0.02), phase=np.zeros(QUADRUPED.n_voxels))
    heights = {}
    for bounds in (False, True):
        physics = replace(BIG, duration=0.45, actuation=replace(BIG.actuation, amplitude=0.0),  # grown, no drive
                          mujoco=replace(SOFT_FLOOR, floor_bounds=bounds))  # slipping feet: the body stays level
        _, trajectory = simulate([robot], physics, nthread=1, record_every=100)
        heights[bounds] = trajectory.positions[0, -1, :, 2].min()
    assert heights[False] == pytest.approx(0.005, abs=0.5e-3)  # sunk half its radius into the floor
    assert heights[True] == pytest.approx(0.010, abs=0.2e-3)  # on its 1 cm radius (less the spring floor's sink)
    assert BIG.mujoco.floor_bounds
