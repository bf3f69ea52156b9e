"""Files written by the previous release (0.1.0, commit e285c9b: a transfer-aware quick campaign) still load."""

import shutil
from dataclasses import replace
from pathlib import Path

import pytest

from mjshift.campaign import preset
from mjshift.campaign.runner import CampaignError, open_campaign
from mjshift.physics import MUJOCO_PRESETS
from mjshift.records.campaign_file import read_record, recorded_physics, recorded_runs
from mjshift.records.champion import load_champion
from mjshift.records.compat import LEGACY_PRESETS
from mjshift.simulate import mujoco

DATA = Path(__file__).parent / "data"
OLD_CAMPAIGN = DATA / "campaign_0.1.0_e285c9b.json"
OLD_CHAMPION = DATA / "champion_0.1.0_e285c9b.npz"  # recovery/all_legs/shape/controller_0 of that campaign
QUICK_2026 = preset("quick", seed=2026, n_pretrain=2, n_controllers=1, size_effect_runs=0, transfer_aware=1,
                    transfer_penalty=0.0, transfer_hold=0.0,
                    lattice=MUJOCO_PRESETS["soft_floor"])  # mjshift 0.1's MuJoCo settings, which that campaign ran


def test_the_old_campaign_record_reopens_with_the_same_preset_and_its_physics_read_back(tmp_path):
    shutil.copy(OLD_CAMPAIGN, tmp_path / "campaign.json")
    record = open_campaign(tmp_path, QUICK_2026, "new code")  # floor settings now derived: equal, so dropped
    assert record["code_version"] == "0.1.0+git.e285c9b-dirty"
    assert len(recorded_runs(read_record(tmp_path))) == 20
    for kind in ("pretrain", "control", "shape", "big"):
        assert recorded_physics(record, kind) == QUICK_2026.physics(kind) == LEGACY_PRESETS[kind]
    with pytest.raises(CampaignError, match="resume it with --mujoco soft_floor"):
        open_campaign(tmp_path, replace(QUICK_2026, lattice=None), "new code")


def test_the_old_campaign_record_ran_mujoco_c_and_refuses_another_engine(tmp_path):
    from mjshift.records.campaign_file import recorded_engine

    shutil.copy(OLD_CAMPAIGN, tmp_path / "campaign.json")
    record = read_record(tmp_path)
    assert "engine" not in record["configuration"]["preset"] and recorded_engine(record) == "mujoco"
    with pytest.raises(CampaignError, match="it ran the engine 'mujoco': resume it with --engine mujoco"):
        open_campaign(tmp_path, replace(QUICK_2026, engine="warp"), "new code")


# MuJoCo's own displacement of OLD_CHAMPION and the libraries it was measured under (0.1.0's code_version names
# none): bit for bit under these, to conftest.RELEASE_RTOL under others (mujoco 4.1.0 gives 11.437879475777866).
OLD_CHAMPION_MUJOCO_CM, MEASURED_UNDER = 11.437879475777871, "(mujoco 4.0.1, numpy 2.4.6)"


def test_the_old_champion_loads_with_its_preset_and_re_simulates_to_its_recorded_mujoco_fitness(same_displacement):
    champion = load_champion(OLD_CHAMPION)
    assert not champion.exact_physics and champion.physics == LEGACY_PRESETS["shape"]
    (outcome,) = mujoco.evaluate([champion.robot()], champion.physics, nthread=1)
    # transfer-aware: its fitness is min(MuJoCo, beam) = the beam's 8.018 cm; MuJoCo's own is in its transfer.csv
    assert champion.fitness == 8.017995705357677
    same_displacement(outcome.fitness, OLD_CHAMPION_MUJOCO_CM, MEASURED_UNDER)


def test_a_record_is_compared_bit_for_bit_only_under_the_libraries_it_names(same_displacement):
    import mujoco as mujoco_library
    import numpy as np

    here = f"0.1.0+git.0000000 (mujoco {mujoco_library.__version__}, numpy {np.__version__})"
    last_digit = 1.0 + 2.0 ** -52
    assert same_displacement(1.0, 1.0, here) is True
    with pytest.raises(AssertionError, match="under the recorded"):
        same_displacement(last_digit, 1.0, here)
    assert same_displacement(last_digit, 1.0, "0.1.0+git.e285c9b-dirty") is False  # names none: a release's move
    assert same_displacement(last_digit, 1.0, here.replace(f"mujoco {mujoco_library.__version__}",
                                                           "mujoco 3.0.0")) is False
    with pytest.raises(AssertionError, match="more than a release moves it"):
        same_displacement(1.0 + 1e-8, 1.0, "0.1.0+git.e285c9b-dirty")  # a real change
